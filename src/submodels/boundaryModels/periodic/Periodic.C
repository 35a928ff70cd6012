#include "submodels/boundaryModels/periodic/Periodic.H"

#include <algorithm>
#include <cmath>
#include <string>

namespace sgf {

Periodic::Periodic(const Dictionary& d, const std::string& name, double) : BoundaryModel(d, name) {
    d.checkKeywords({"type", "point", "normal", "period"});
    p_ = d.get<Vec3>("point");
    n_ = unitNormal(d);
    period_ = d.get<double>("period");
    if (!(period_ > 0)) d.error("period", "period must be positive (the distance between the faces)");
}

std::vector<ImageTransform> Periodic::imageTransforms() const {
    ImageTransform lower, upper;
    lower.point = p_;
    lower.normal = n_;
    lower.reflect = false;
    lower.shift = period_ * n_;
    upper.point = p_ + period_ * n_;
    upper.normal = -1.0 * n_;
    upper.reflect = false;
    upper.shift = -period_ * n_;
    upper.openAtPlane = true; // the soil is in [0, period): nothing real lies on the upper face
    return {lower, upper};
}

Vec3 Periodic::wrap(Vec3& x) const {
    const double k = std::floor(distance(x) / period_);
    if (k == 0) return Vec3{};
    const Vec3 s = (-k * period_) * n_;
    x += s;
    return s;
}

void Periodic::checkSoil(const std::vector<Vec3>& x, std::size_t nSoil, double reach, const Dictionary& d) const {
    if (period_ < 2 * reach)
        d.error("period",
                "period " + std::to_string(period_) + " m is shorter than twice the kernel reach (2 x " +
                    std::to_string(reach) + " m): make the box wider");
    // the soil must fill the period: wider, and the wrap puts particles onto others
    double lo = 1e300, hi = -1e300;
    for (std::size_t i = 0; i < nSoil; ++i) {
        lo = std::min(lo, distance(x[i]));
        hi = std::max(hi, distance(x[i]));
    }
    if (nSoil > 0 && hi - lo > period_)
        d.error("period",
                "the soil spans " + std::to_string(hi - lo) + " m along the normal, more than the period " +
                    std::to_string(period_) + " m: the faces must enclose it");
}

SGF_REGISTER(BoundaryModel, Periodic, "periodic", "a pair of periodic planes (point, normal, period)")

} // namespace sgf
