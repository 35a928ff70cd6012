#include "cloud/RunReport.H"

#include <algorithm>
#include <cstdio>
#include <omp.h>
#include <vector>

namespace sgf {

namespace {
std::string hms(double s) {
    char b[32];
    if (s < 0 || s > 1e7) return "--";
    std::snprintf(b, sizeof b, "%dh%02dm%02ds", int(s / 3600), int(s / 60) % 60, int(s) % 60);
    return b;
}
/// "<what> busy per thread: a b ... s (mean/max P %)": a thread that works longer than the
/// others is waited for (imbalance, or a slower core).
void printBusy(const char* what, const std::vector<double>& busy) {
    if (busy.empty()) return;
    double mx = 0, sum = 0;
    std::printf("%s busy per thread:", what);
    for (double b : busy) {
        std::printf(" %.2f", b);
        mx = std::max(mx, b);
        sum += b;
    }
    std::printf(" s (mean/max %.0f %%)\n", mx > 0 ? 100.0 * sum / busy.size() / mx : 100.0);
}
} // namespace

void printProgress(const Time& runTime, double t0, double dt, const std::string& limiter, const SphCloud& cloud,
                   long steps) {
    const double clock = runTime.elapsedClock();
    const std::size_t n = cloud.fields().nSoil;
    const double rate = double(n) * steps / std::max(clock, 1e-9);
    const double frac = (runTime.value() - t0) / std::max(runTime.endTime() - t0, 1e-30);
    std::printf("Time = %-12s deltaT = %.3e (%s)  particles %zu  %.3g M particle-steps/s  ETA %s\n",
                runTime.timeName().c_str(), dt, limiter.c_str(), n, rate * 1e-6,
                hms(clock * (1 - frac) / std::max(frac, 1e-9)).c_str());
    std::fflush(stdout);
}

void printRunSummary(const SphCloud& cloud, long steps, double clock) {
    const auto& pt = cloud.times();
    const std::size_t n = cloud.fields().nSoil;
    const double total = std::max(clock, 1e-9);
    std::printf("\nSteps %ld, particles %zu, wall clock %.2f s, %.3g M particle-steps/s (%.3g M per thread)\n", steps,
                n, clock, n * double(steps) / total * 1e-6, n * double(steps) / total * 1e-6 / omp_get_max_threads());
    std::printf("Time per phase: neighbour search %.2f s (%ld builds), interactions %.2f s, "
                "constitutive %.2f s, integration %.2f s, other (output, function objects) %.2f s\n",
                pt.neighbour, cloud.nNeighbourBuilds(), pt.interactions, pt.constitutive, pt.integration,
                clock - pt.neighbour - pt.interactions - pt.constitutive - pt.integration);
    if (cloud.nWallCorrections() > 0)
        std::printf("Soil particles put back out of a wall: %ld times (PenetrationGuard.H)\n",
                    cloud.nWallCorrections());
    if (cloud.nDensityFloorHits() > 0)
        std::printf("Soil densities held at the floor (densityFloor %g of rho0): %ld particle-steps\n",
                    cloud.densityFloor(), cloud.nDensityFloorHits());
    printBusy("Pair loop", pt.interactionThreads);
    // (every constitutive update of the run; its ranges follow its own measured times)
    printBusy("Constitutive update", pt.constitutiveThreads);
}

} // namespace sgf
