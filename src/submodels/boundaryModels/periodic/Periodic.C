#include "submodels/boundaryModels/periodic/Periodic.H"

#include <cmath>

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

SGF_REGISTER(BoundaryModel, Periodic, "periodic", "a pair of periodic planes (point, normal, period)")

} // namespace sgf
