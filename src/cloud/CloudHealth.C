/*---------------------------------------------------------------------------*\
Description
    What the run's guards ask of the cloud (SphCloud.H, sphGeoFoam): the speed
    bound of a diverged run, the particle that tripped a guard, the full
    finiteness check of a state before it is written, and the density that
    setParticles gave the particles against cloudProperties' rho.
\*---------------------------------------------------------------------------*/
#include "cloud/SphCloud.H"
#include "core/Pstream/Pstream.H"

#include <cmath>
#include <cstdio>

namespace sgf {

namespace {
std::string vecText(const Vec3& v) {
    char b[96];
    std::snprintf(b, sizeof b, "(%.6g %.6g %.6g)", v.x, v.y, v.z);
    return b;
}
std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    return b;
}
bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const SymmTensor& t) {
    return std::isfinite(t.xx) && std::isfinite(t.xy) && std::isfinite(t.xz) && std::isfinite(t.yy) &&
        std::isfinite(t.yz) && std::isfinite(t.zz);
}
} // namespace

void SphCloud::measureStartScales() {
    if (speedScale2_ >= 0) return;
    // the height a particle can fall: the span of soil and walls along gravity
    const double g = mag(gravity_);
    const Vec3 down = g > 0 ? (1.0 / g) * gravity_ : Vec3{};
    double lo = 1e300, hi = -1e300, v2 = 0, kinetic = 0;
    soilMass_ = 0;
    for (std::size_t i = 0; i < f_.nSoil + f_.nWall; ++i) {
        lo = std::min(lo, dot(f_.x[i], down));
        hi = std::max(hi, dot(f_.x[i], down));
        if (i >= f_.nSoil) continue;
        v2 = std::max(v2, mag2(f_.v[i]));
        kinetic += 0.5 * f_.m[i] * mag2(f_.v[i]);
        soilMass_ += f_.m[i];
    }
    if (Pstream::parallel()) {
        lo = Pstream::min(lo);
        hi = Pstream::max(hi);
        v2 = Pstream::max(v2);
        kinetic = Pstream::sum(kinetic);
        soilMass_ = Pstream::sum(soilMass_);
    }
    const double fall = (hi > lo ? hi - lo : 0.0) + geom_.spacing;
    speedScale2_ = v2 + 2 * g * fall;
    double mc2 = 0;
    for (std::size_t i = 0; i < f_.nSoil; ++i)
        mc2 += f_.m[i] * soundSpeed_[f_.material[i]] * soundSpeed_[f_.material[i]];
    energyFloor_ = 1e-12 * Pstream::sum(mc2); // the kinetic energy of waves of strain 1e-6: round-off at rest
    loadWork_ = loadWork();
    energyScale_ = kinetic + Pstream::sum(elasticEnergy()) - loadWork_;
}

double SphCloud::fastestWall() {
    // the walls' particles so far, and what an incoming wave gives the soil (a quiet base's)
    for (std::size_t k = 0; k < f_.nWall; ++k) wallSpeedMax_ = std::max(wallSpeedMax_, mag(f_.v[f_.nSoil + k]));
    wallSpeedMax_ = std::max(wallSpeedMax_, tractions_.incomingSpeed());
    return wallSpeedMax_;
}

double SphCloud::speedBound() {
    measureStartScales();
    const double uw = fastestWall(), bound = 10 * std::sqrt(speedScale2_ + uw * uw);
    return bound > 0 ? bound : 1e300; // at rest and weightless, with walls at rest: no bound
}

double SphCloud::loadWork() const {
    double w = 0;
    const long n = static_cast<long>(f_.nSoil);
#pragma omp parallel for reduction(+ : w) schedule(static)
    for (long i = 0; i < n; ++i) w += f_.m[i] * dot(gravity_, f_.x[i] - f_.x0[i]);
    return Pstream::sum(w + surfaceLoads_.work(f_)); // (every process's soil in a parallel run)
}

double SphCloud::kineticEnergyBound(bool update) {
    measureStartScales();
    if (update) {
        fastestWall();
        loadWork_ = loadWork();
    }
    const double uw = wallSpeedMax_;
    return 2 * std::max(energyScale_ + loadWork_, 0.0) + 50 * soilMass_ * uw * uw + energyFloor_;
}

std::string SphCloud::describeWorstParticle() const {
    auto where = [&](std::size_t i) {
        return "particle " + std::to_string(i) + " (origId " + std::to_string(f_.origId[i]) + ", material '" +
            materials_[f_.material[i]].name + "') at " + vecText(f_.x[i]);
    };
    std::size_t fastest = 0;
    double v2Max = -1;
    for (std::size_t i = 0; i < f_.nSoil; ++i) {
        if (!finite(f_.v[i])) return where(i) + ": U = " + vecText(f_.v[i]) + " is not finite";
        if (!finite(f_.dvdt[i])) return where(i) + ": dU/dt = " + vecText(f_.dvdt[i]) + " is not finite";
        if (!(f_.rho[i] > 0) || !std::isfinite(f_.rho[i]))
            return where(i) + ": rho = " + num(f_.rho[i]) + " kg/m^3 (expected positive and finite)";
        if (mag2(f_.v[i]) > v2Max) {
            v2Max = mag2(f_.v[i]);
            fastest = i;
        }
    }
    if (v2Max < 0) return "no soil particles";
    return where(fastest) + ": U = " + vecText(f_.v[fastest]) + ", |U| = " + num(std::sqrt(v2Max)) +
        " m/s, |dU/dt| = " + num(mag(f_.dvdt[fastest])) + " m/s^2";
}

std::string SphCloud::describeStableLimit(const std::string& limiter) const {
    const bool corrected = kernelCorrection_ == 2 && Binv_.size() >= f_.nSoil;
    std::size_t worst = 0;
    double top = -1;
    for (std::size_t i = 0; i < f_.nSoil; ++i) {
        const double q = limiter == "force" ? mag(f_.dvdt[i]) : signalSpeed(static_cast<long>(i), corrected);
        if (q > top) {
            top = q;
            worst = i;
        }
    }
    if (top < 0) return "no soil particles";
    const std::string who = "particle " + std::to_string(worst) + " (origId " + std::to_string(f_.origId[worst]) +
        ", material '" + materials_[f_.material[worst]].name + "') at " + vecText(f_.x[worst]);
    if (limiter == "force")
        return who + ": |dU/dt| = " + num(top) + " m/s^2 (dt = forceCourant sqrt(h/|dU/dt|), h = " + num(h_) + " m)";
    return who + ": c + |U| = " + num(top) + " m/s, with the wave speed c = " + num(soundSpeed_[f_.material[worst]]) +
        " m/s of its material (from its moduli and rho) and |U| = " + num(mag(f_.v[worst])) +
        " m/s (dt = maxCo h/(c + |U|), h = " + num(h_) + " m)";
}

std::string SphCloud::findNonFinite() const {
    for (std::size_t i = 0; i < f_.nSoil; ++i) {
        const char* field = !finite(f_.x[i])                ? "positions"
            : !finite(f_.v[i])                              ? "U"
            : !finite(f_.sigma[i])                          ? "sigma"
            : !(f_.rho[i] > 0) || !std::isfinite(f_.rho[i]) ? "rho"
                                                            : nullptr;
        if (field)
            return std::string("field '") + field + "' of particle " + std::to_string(i) + " (origId " +
                std::to_string(f_.origId[i]) + ") is not finite (or rho <= 0)";
    }
    for (const auto& [name, values] : f_.scalarState)
        for (std::size_t i = 0; i < f_.nSoil && i < values.size(); ++i)
            if (!std::isfinite(values[i]))
                return "field '" + name + "' of particle " + std::to_string(i) + " is not finite";
    for (const auto& [name, values] : f_.tensorState)
        for (std::size_t i = 0; i < f_.nSoil && i < values.size(); ++i)
            if (!finite(values[i])) return "field '" + name + "' of particle " + std::to_string(i) + " is not finite";
    return "";
}

std::vector<std::string> SphCloud::densityNotes() const {
    std::vector<std::string> notes;
    for (const Material& m : materials_) {
        if (m.members.empty()) continue;
        double sum = 0;
        for (int i : m.members) sum += f_.rho[i];
        const double particles = sum / static_cast<double>(m.members.size()), props = m.model->rho0();
        if (std::abs(particles - props) <= 1e-6 * props) continue;
        notes.push_back("Warning: material '" + m.name + "': the particles carry rho " + num(particles) +
                        " kg/m^3 (setParticles) but cloudProperties says rho " + num(props) +
                        " kg/m^3. The particles' mass and density are used for the motion, cloudProperties' rho "
                        "for the wave speed and the stable step; rerun setParticles to make them agree");
    }
    return notes;
}

} // namespace sgf
