#pragma once
/*---------------------------------------------------------------------------*\
Description
    The guards of a run (docs/reliability.md): after every step, before
    anything writes the new state, the run stops with a RunError (exit code 1)
    naming the time, the particle and the field when
      - a soil particle's U or dU/dt is not finite or its rho not positive,
      - a soil particle is faster than maxSpeed (controlDict; default
        SphCloud::speedBound, ten times the speed the case's own scales give),
      - the soil's kinetic energy exceeds maxKineticEnergy (controlDict;
        default SphCloud::kineticEnergyBound, twice the energy the start and a
        fall across the domain can release),
      - the stable step falls below minDeltaT (default 1e-8 of the run's span)
        or below minDeltaTRatio (default 1e-3) of the run's first stable step;
    and before a write, when any field of the state is not finite. The state
    that tripped a guard is not written: the latest time folder is the last
    good state, which `startFrom latestTime` restarts from.

Usage
    RunGuards guards(runTime, cloud);
    double stable = guards.stableDeltaT(limiter);   // instead of cloud.stableDeltaT
    ...
    if (runTime.writeTime()) { guards.checkBeforeWrite(); writer.write(...); }
\*---------------------------------------------------------------------------*/
#include "cloud/SphCloud.H"
#include "core/time/Time.H"

#include <string>

namespace sgf {

class RunGuards {
public:
    RunGuards(const Time& runTime, SphCloud& cloud) : time_(runTime), cloud_(cloud) {}
    /// The cloud's stable step for the run's maxCo, after checking the state and the step.
    double stableDeltaT(std::string& limiter);
    /// Every field of the state finite (a full pass; at write times).
    void checkBeforeWrite() const;

private:
    [[noreturn]] void stop(const std::string& why, const std::string& detail) const;
    const Time& time_;
    SphCloud& cloud_;
    double firstStable_ = 0;
    double speedBound_ = 0; ///< the bound last computed (recomputed when a particle passes it)
};

} // namespace sgf
