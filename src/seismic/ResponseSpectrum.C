#include "seismic/ResponseSpectrum.H"
#include "core/error/Error.H"
#include "core/primitives/FormatNumber.H"

#include <cmath>

namespace sgf {

std::vector<SpectralOrdinate> responseSpectrum(const AccelerationRecord& r, const std::vector<double>& periods,
                                               double zeta) {
    if (!(zeta >= 0 && zeta < 1))
        throw InputError("response spectrum: damping " + formatNumber(zeta) + " outside [0, 1) (5 % is 0.05)");
    const double dt = r.dt, g = standardGravity;
    std::vector<SpectralOrdinate> out;
    for (double T : periods) {
        if (!(T > 0)) throw InputError("response spectrum: period " + formatNumber(T) + " must be > 0");
        // Nigam & Jennings (1969): x_k+1 = A11 x_k + A12 v_k + B11 a_k + B12 a_k+1, likewise v
        const double w = 2 * M_PI / T, root = std::sqrt(1 - zeta * zeta), wd = w * root, q = zeta / root;
        const double e = std::exp(-zeta * w * dt), s = std::sin(wd * dt), c = std::cos(wd * dt);
        const double A11 = e * (q * s + c), A12 = e * s / wd, A21 = -w / root * e * s, A22 = e * (c - q * s);
        const double t1 = (2 * zeta * zeta - 1) / (w * w * dt), t2 = 2 * zeta / (w * w * w * dt);
        const double B11 = e * ((t1 + zeta / w) * s / wd + (t2 + 1 / (w * w)) * c) - t2;
        const double B12 = -e * (t1 * s / wd + t2 * c) - 1 / (w * w) + t2;
        const double B21 =
            e * ((t1 + zeta / w) * (c - q * s) - (t2 + 1 / (w * w)) * (wd * s + zeta * w * c)) + 1 / (w * w * dt);
        const double B22 = -e * (t1 * (c - q * s) - t2 * (wd * s + zeta * w * c)) - 1 / (w * w * dt);
        double x = 0, v = 0, xMax = 0, aMax = 0;
        for (std::size_t k = 0; k + 1 < r.a.size(); ++k) {
            const double a0 = r.a[k] * g, a1 = r.a[k + 1] * g;
            const double x1 = A11 * x + A12 * v + B11 * a0 + B12 * a1;
            const double v1 = A21 * x + A22 * v + B21 * a0 + B22 * a1;
            x = x1;
            v = v1;
            xMax = std::max(xMax, std::abs(x));
            aMax = std::max(aMax, std::abs(2 * zeta * w * v + w * w * x));
        }
        out.push_back({T, xMax, w * xMax, w * w * xMax / g, aMax / g});
    }
    return out;
}

} // namespace sgf
