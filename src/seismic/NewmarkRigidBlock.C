#include "seismic/NewmarkRigidBlock.H"
#include "seismic/AccelerationRecord.H"

#include <cmath>

namespace sgf {

NewmarkResult newmarkRigidBlock(const std::vector<double>& accG, double dt, double ky, double scale) {
    constexpr double g = 100.0 * standardGravity; // cm/s^2
    const double yield = ky * g;
    NewmarkResult r;
    r.history.reserve(accG.size());
    double u = 0, v = 0, y = 0; // displacement, relative velocity and acceleration of the last sample
    for (double sample : accG) {
        const double a = sample * scale * g;
        if (a == 0.0 && scale > 0.0) { // SLAMMER skips a zero sample of the normal direction
            r.history.push_back(u);
            continue;
        }
        // at rest the block starts when a passes the yield acceleration; sliding it keeps a - ky g
        const double yNew = v >= 1e-15 || a > yield ? a - yield : 0.0; // (SLAMMER: at rest below 1e-15 cm/s)
        double vNew = v + 0.5 * dt * (yNew + y);
        double yKept = yNew;
        if (vNew <= 0.0) { // stopped (it slides one way only)
            vNew = 0.0;
            yKept = 0.0;
        }
        u += 0.5 * dt * (vNew + v);
        v = vNew;
        y = yKept;
        r.history.push_back(u);
    }
    r.displacement = u;
    return r;
}

} // namespace sgf
