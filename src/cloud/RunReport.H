#pragma once
/*---------------------------------------------------------------------------*\
Description
    What sphGeoFoam prints of a run: the progress line (every few seconds:
    time, step and what limits it, speed, the time left) and the summary at
    the end (steps, speed, the time per phase, the penetration guard's
    corrections, how busy each thread was).
\*---------------------------------------------------------------------------*/
#include "cloud/SphCloud.H"
#include "core/time/Time.H"

#include <string>

namespace sgf {

/// "Time = ...  deltaT = ... (limiter)  particles N  R M particle-steps/s  ETA ...": t0 the start time.
void printProgress(const Time& runTime, double t0, double dt, const std::string& limiter, const SphCloud& cloud,
                   long steps);
/// The summary of a run of `steps` steps that took `clock` seconds.
void printRunSummary(const SphCloud& cloud, long steps, double clock);

} // namespace sgf
