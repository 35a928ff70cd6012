// One wave mode of an elastic solid in the velocity-stress form that the SPH sums give,
//   dv/dt = -w s (the force of the stress),  ds/dt = w v (the stress rate of the velocity gradient),
// integrated with a step of w dt. Its exact amplitude sqrt(v^2 + s^2) stays 1. kickDriftKick is the
// staggered (symplectic) scheme for it: bounded for w dt < 2. leapFrog evaluates the rates at states
// predicted with the last rates, which in this system is Adams-Bashforth 2: the amplitude grows by
// about (w dt)^4 / 4 per step without a viscosity to damp it (docs/theory.md §5).
#include "submodels/integrators/Integrator.H"

#include <cmath>
#include <gtest/gtest.h>

using namespace sgf;

namespace {
struct WaveMode : IntegrableSystem {
    double w = 1, v = 1, s = 0, a = 0, sdot = 0, v0 = 0, s0 = 0;
    void computeRates() override {
        a = -w * s;
        sdot = w * v;
    }
    void kick(double dt) override { v += a * dt; }
    void kickVelocity(double dt) override { v += a * dt; }
    void updateStress(double dt) override { s += sdot * dt; }
    void advanceDensityStress(double dt) override { s += sdot * dt; }
    void drift(double) override {}
    void saveState() override { v0 = v, s0 = s; }
    void restoreState() override { v = v0, s = s0; }
    double amplitude() const { return std::hypot(v, s); }
};
double amplitudeAfter(const std::string& type, double wdt, int nSteps) {
    auto integ = Integrator::New(Dictionary::fromString("type " + type + ";"));
    WaveMode m;
    for (int k = 0; k < nSteps; ++k) integ->step(m, wdt);
    return m.amplitude();
}
} // namespace

TEST(WaveModeStability, KickDriftKickKeepsTheAmplitudeUpToTwo) {
    // the amplitude of the staggered scheme's invariant ellipse: within 1 +- w dt / 2 of 1
    for (double wdt : {0.3, 0.6, 1.0, 1.5})
        for (int n : {100, 1000, 10000}) {
            const double amp = amplitudeAfter("kickDriftKick", wdt, n);
            EXPECT_LT(std::abs(amp - 1), 0.5 * wdt + 0.02) << "w dt " << wdt << ", " << n << " steps";
        }
    EXPECT_GT(amplitudeAfter("kickDriftKick", 2.1, 1000), 1e6); // past the limit it grows
}

TEST(WaveModeStability, LeapFrogGrowsWithoutViscosity) {
    // (w dt)^4 / 4 per step: 0.3 -> about 1.2 after 100 steps; the limit of the current default
    const double amp = amplitudeAfter("leapFrog", 0.3, 100);
    EXPECT_GT(amp, 1.15);
    EXPECT_LT(amp, 1.45);
}
