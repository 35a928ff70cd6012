#pragma once
/*---------------------------------------------------------------------------*\
Description
    Wall-clock seconds (a steady clock), and a stopwatch that adds the seconds
    of its scope to an accumulator: the cloud's time per phase.

Usage
    { Stopwatch sw(times.integration); ... }   // times.integration += the seconds of the block
\*---------------------------------------------------------------------------*/
#include <chrono>

namespace sgf {

inline double wallClock() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

struct Stopwatch {
    explicit Stopwatch(double& a) : acc(a), t0(wallClock()) {}
    Stopwatch(const Stopwatch&) = delete;
    Stopwatch& operator=(const Stopwatch&) = delete;
    ~Stopwatch() { acc += wallClock() - t0; }
    double& acc;
    double t0;
};

} // namespace sgf
