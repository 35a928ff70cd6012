#include "cloud/RunGuards.H"

#include <cstdio>

namespace sgf {

namespace {
std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    return b;
}
} // namespace

void RunGuards::stop(const std::string& why, const std::string& detail) const {
    const std::string last = time_.lastWriteName().empty() ? time_.startTimeName() : time_.lastWriteName();
    throw RunError("Time = " + time_.timeName() + " (step " + std::to_string(time_.timeIndex()) + "): " + why +
                   "\n    " + detail + "\n    This state is not written: the latest time folder, " + last +
                   ", is the last good state (startFrom latestTime restarts there).");
}

double RunGuards::stableDeltaT(std::string& limiter) {
    SphCloud::Health health;
    const double stable = cloud_.stableDeltaT(time_.maxCo(), limiter, &health);
    if (!health.finite) stop("the run has diverged (a value is not finite)", cloud_.describeWorstParticle());
    if (health.vMax > speedBound_) {
        const bool set = time_.maxSpeed() > 0;
        speedBound_ = set ? time_.maxSpeed() : cloud_.speedBound();
        if (health.vMax > speedBound_)
            stop("the run has diverged: a particle moves at " + num(health.vMax) + " m/s, faster than maxSpeed " +
                     num(speedBound_) + " m/s (" +
                     (set ? std::string("controlDict") : "the default: 10 sqrt(U0^2 + 2|g|H + Uw^2) of the case") +
                     "; reduce maxCo or deltaT, or set maxSpeed in system/controlDict if the speed is real)",
                 cloud_.describeWorstParticle());
    }
    // the bound of the last measurement first; only past it are the work and the walls measured anew
    const bool set = time_.maxKineticEnergy() > 0;
    if (set ? health.kinetic > time_.maxKineticEnergy()
            : health.kinetic > cloud_.kineticEnergyBound(false) && health.kinetic > cloud_.kineticEnergyBound(true))
        stop("the run has diverged: the kinetic energy " + num(health.kinetic) + " J exceeds " +
                 (set ? "maxKineticEnergy " + num(time_.maxKineticEnergy()) + " J (controlDict)"
                      : num(cloud_.kineticEnergyBound(false)) +
                          " J, twice what the energy balance allows (K0 + E0 + the work of gravity, the surface "
                          "loads and the walls; set maxKineticEnergy in system/controlDict if this is real)") +
                 "; reduce maxCo or deltaT",
             cloud_.describeWorstParticle());
    const bool first = firstStable_ == 0;
    if (first) firstStable_ = stable;
    if (stable < time_.minDeltaT())
        stop("the stable step " + num(stable) + " s (" + limiter + " limit) is below minDeltaT " +
                 num(time_.minDeltaT()) + " s: the run would take more than " +
                 num((time_.endTime() - time_.value()) / stable) + " steps (set minDeltaT in system/controlDict " +
                 "if this is meant; the default is 1e-8 of the run's span)",
             cloud_.describeStableLimit(limiter));
    if (!first && stable < time_.minDeltaTRatio() * firstStable_)
        stop("the run has diverged: the stable step " + num(stable) + " s (" + limiter + " limit) fell below " +
                 num(time_.minDeltaTRatio()) + " of the run's first, " + num(firstStable_) +
                 " s (minDeltaTRatio in system/controlDict)",
             cloud_.describeStableLimit(limiter));
    return stable;
}

void RunGuards::checkBeforeWrite() const {
    const std::string bad = cloud_.findNonFinite();
    if (!bad.empty()) stop("the run has diverged", bad);
}

} // namespace sgf
