// Every registered integrator shows second order on a harmonic oscillator a = -w^2 x.
#include "submodels/integrators/Integrator.H"

#include <cmath>
#include <gtest/gtest.h>

using namespace sgf;

namespace {
struct Oscillator : IntegrableSystem {
    double x = 1, v = 0, a = 0, w2 = 4 * M_PI * M_PI, v0 = 0;
    void computeRates() override { a = -w2 * x; }
    void kick(double dt) override { v += a * dt; }
    void kickVelocity(double dt) override { v += a * dt; }
    void advanceDensityStress(double) override {}
    void updateStress(double) override {}
    void drift(double dt) override { x += v * dt; }
    void saveState() override { v0 = v; }
    void restoreState() override { v = v0; }
};
double errorAt(const std::string& type, int nSteps) {
    auto integ = Integrator::New(Dictionary::fromString("type " + type + ";"));
    Oscillator o;
    const double T = 0.37, dt = T / nSteps; // not a whole period (errors cancel there)
    for (int k = 0; k < nSteps; ++k) integ->step(o, dt);
    return std::abs(o.x - std::cos(2 * M_PI * T));
}
} // namespace

TEST(IntegratorOrder, SecondOrderOnOscillator) {
    const auto names = Integrator::Registry::names();
    ASSERT_GE(names.size(), 2u);
    for (const auto& name : names) {
        const double e1 = errorAt(name, 200), e2 = errorAt(name, 400), e3 = errorAt(name, 800);
        const double p1 = std::log2(e1 / e2), p2 = std::log2(e2 / e3);
        EXPECT_NEAR(p1, 2.0, 0.15) << name << " errors " << e1 << " " << e2;
        EXPECT_NEAR(p2, 2.0, 0.15) << name << " errors " << e2 << " " << e3;
        EXPECT_LT(e1, 1e-2) << name;
    }
}

TEST(IntegratorMemory, AnotherSchemesMemoryRestartsAsAFirstStep) {
    // a restart that changes the integrator: the new one reads the old one's memory (a previous dt,
    // or kickDriftKick's -1) as a first step, and the answer stays that of a second-order scheme
    const auto names = Integrator::Registry::names();
    for (const auto& first : names)
        for (const auto& second : names) {
            auto a = Integrator::New(Dictionary::fromString("type " + first + ";"));
            auto b = Integrator::New(Dictionary::fromString("type " + second + ";"));
            Oscillator o;
            const double T = 0.37, dt = T / 400;
            for (int k = 0; k < 200; ++k) a->step(o, dt);
            b->setMemory(a->memory());
            o.computeRates(); // as a restart does: the rates at the state read
            for (int k = 200; k < 400; ++k) b->step(o, dt);
            // (leapFrog's v is of the half step before: a whole-step scheme takes it once as v^n, an
            // error of about w dt / 2 of the amplitude; a dt of 1 s read as a previous step would be far more)
            EXPECT_LT(std::abs(o.x - std::cos(2 * M_PI * T)), M_PI * dt) << first << " then " << second;
        }
}
