// Response spectra against closed-form oscillator responses: a harmonic ground acceleration
// A sin(w t) at the oscillator's own frequency builds up to the resonant amplitude A / (2 zeta w^2)
// (after many times 1/(zeta w)); a step a0 held long enough leaves a damped oscillator at the
// static offset a0 / w^2 (its peak, the overshoot, is (1 + exp(-pi zeta / sqrt(1 - zeta^2))) a0 / w^2);
// an impulse I (a pulse much shorter than the period) starts x = (I / wd) exp(-zeta w t) sin(wd t),
// whose peak is at tan(wd t) = wd / (zeta w).
#include "core/error/Error.H"
#include "seismic/ResponseSpectrum.H"

#include <cmath>
#include <gtest/gtest.h>

using namespace sgf;

TEST(ResponseSpectrum, HarmonicInputAtResonance) {
    const double T = 0.5, w = 2 * M_PI / T, zeta = 0.05, A = 0.1, dt = 0.002; // A in g
    AccelerationRecord r;
    r.dt = dt;
    for (int k = 0; k < static_cast<int>(60.0 / (zeta * w) / dt); ++k) r.a.push_back(A * std::sin(w * k * dt));
    const auto s = responseSpectrum(r, {T}, zeta);
    const double sd = A * standardGravity / (2 * zeta * w * w);
    EXPECT_NEAR(s[0].sd, sd, 2e-3 * sd);
    EXPECT_NEAR(s[0].psa, w * w * sd / standardGravity, 2e-3 * s[0].psa);
    EXPECT_NEAR(s[0].psv, w * sd, 2e-3 * s[0].psv);
}

TEST(ResponseSpectrum, StepInputOvershoot) {
    const double T = 0.2, w = 2 * M_PI / T, zeta = 0.02, a0 = 0.3, dt = 0.001;
    AccelerationRecord r;
    r.dt = dt;
    r.a.push_back(0.0);
    for (int k = 0; k < 5000; ++k) r.a.push_back(a0); // a ramp over the first step, then a0
    const auto s = responseSpectrum(r, {T}, zeta);
    const double overshoot = (1 + std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta))) * a0 * standardGravity / (w * w);
    EXPECT_NEAR(s[0].sd, overshoot, 2e-3 * overshoot); // (the one-step ramp rounds the peak a little)
}

TEST(ResponseSpectrum, ImpulseResponsePeak) {
    const double T = 1.0, w = 2 * M_PI / T, zeta = 0.05, dt = 1e-4, peak = 2.0; // a triangle pulse of 2 dt, g
    AccelerationRecord r;
    r.dt = dt;
    r.a = {0.0, peak};
    r.a.resize(20001, 0.0); // 2 s: past the first peak
    const auto s = responseSpectrum(r, {T}, zeta);
    const double I = peak * standardGravity * dt, wd = w * std::sqrt(1 - zeta * zeta);
    const double tPeak = std::atan(wd / (zeta * w)) / wd;
    const double sd = I / wd * std::exp(-zeta * w * tPeak) * std::sin(wd * tPeak);
    EXPECT_NEAR(s[0].sd, sd, 1e-5 * sd); // the pulse's width 2 dt: an error of order (w dt)^2
}

TEST(ResponseSpectrum, RejectsBadDampingAndPeriods) {
    AccelerationRecord r;
    r.dt = 0.01;
    r.a = {0, 0.1, 0};
    EXPECT_THROW(responseSpectrum(r, {0.1}, 1.0), InputError);
    EXPECT_THROW(responseSpectrum(r, {0.0}, 0.05), InputError);
}
