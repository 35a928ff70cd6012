// Butterworth sections against the closed form of a bilinear-transformed Butterworth filter,
//   |H(f)|^2 = 1 / (1 + (tan(pi f dt) / tan(pi fc dt))^(+-2N))   (+ low-pass, - high-pass),
// the padding scipy's sosfiltfilt uses, a zero-phase pass leaving a passband sine where it was,
// and the Nyquist error. (tests/regression/filtersScipy.sh compares the outputs with scipy.)
#include "core/error/Error.H"
#include "seismic/Butterworth.H"

#include <cmath>
#include <complex>
#include <gtest/gtest.h>

using namespace sgf;

namespace {

double gain2(const std::vector<Biquad>& sections, double f, double dt) {
    const std::complex<double> z1 = std::exp(std::complex<double>(0, -2 * M_PI * f * dt)); // z^-1
    std::complex<double> h = 1;
    for (const Biquad& s : sections) h *= (s.b0 + s.b1 * z1 + s.b2 * z1 * z1) / (1.0 + s.a1 * z1 + s.a2 * z1 * z1);
    return std::norm(h);
}

} // namespace

TEST(Butterworth, GainIsTheBilinearButterworthCurve) {
    const double dt = 0.01, fc = 2.0;
    for (FilterBand band : {FilterBand::lowpass, FilterBand::highpass})
        for (int order : {1, 2, 3, 4, 5, 8}) {
            const auto sections = butterworth(band, order, fc, dt);
            ASSERT_EQ(sections.size(), static_cast<std::size_t>((order + 1) / 2));
            for (double f : {0.01, 0.5, 1.0, 2.0, 3.0, 10.0, 30.0, 49.0}) {
                const double r = std::tan(M_PI * f * dt) / std::tan(M_PI * fc * dt);
                const double p = band == FilterBand::lowpass ? 2.0 * order : -2.0 * order;
                const double exact = 1.0 / (1.0 + std::pow(r, p));
                EXPECT_NEAR(gain2(sections, f, dt), exact, 1e-12) << "order " << order << " at " << f << " Hz";
            }
        }
}

TEST(Butterworth, ZeroPhasePaddingIsScipys) {
    // 3 (2 S + 1 - first-order sections): order 4 -> 2 sections, 15; order 5 -> 3 sections, one first order, 18
    EXPECT_EQ(zeroPhasePadding(butterworth(FilterBand::highpass, 4, 0.5, 0.01)), 15u);
    EXPECT_EQ(zeroPhasePadding(butterworth(FilterBand::lowpass, 5, 20, 0.01)), 18u);
    EXPECT_EQ(zeroPhasePadding(butterworth(FilterBand::lowpass, 1, 20, 0.01)), 6u);
}

TEST(Butterworth, ZeroPhaseKeepsAPassbandSineInPlace) {
    const double dt = 0.005, f = 3.0;
    std::vector<double> x;
    for (int k = 0; k < 4000; ++k) x.push_back(std::sin(2 * M_PI * f * k * dt));
    const auto lp = butterworth(FilterBand::lowpass, 4, 20.0, dt);
    const std::vector<double> y = filterZeroPhase(lp, x), c = filterCausal(lp, x);
    const double g = gain2(lp, f, dt); // forward and backward: |H|^2, no phase
    double errZero = 0, errCausal = 0;
    for (int k = 1000; k < 3000; ++k) {
        errZero = std::max(errZero, std::abs(y[k] - g * x[k]));
        errCausal = std::max(errCausal, std::abs(c[k] - std::sqrt(g) * x[k]));
    }
    EXPECT_LT(errZero, 1e-6);
    EXPECT_GT(errCausal, 0.05); // the causal pass lags: its phase is not zero
}

TEST(Butterworth, ACornerAtOrAboveNyquistIsAnError) {
    try {
        butterworth(FilterBand::lowpass, 4, 60.0, 0.01);
        FAIL() << "no error";
    } catch (const InputError& e) { EXPECT_NE(std::string(e.what()).find("Nyquist"), std::string::npos) << e.what(); }
    EXPECT_THROW(butterworth(FilterBand::lowpass, 4, 50.0, 0.01), InputError);
    EXPECT_THROW(butterworth(FilterBand::highpass, 4, 0.0, 0.01), InputError);
    EXPECT_THROW(butterworth(FilterBand::highpass, 0, 1.0, 0.01), InputError);
    EXPECT_THROW(filterZeroPhase(butterworth(FilterBand::highpass, 4, 1.0, 0.01), std::vector<double>(15, 1.0)),
                 InputError);
}
