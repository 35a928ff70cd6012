// Baseline correction removes a polynomial drift exactly and leaves a least-squares residual (trapezoidal integration is exact for a
// linear acceleration, and its error on a quadratic velocity is linear: gone after two
// derivatives); cosine tapers; the Fourier amplitude of a cosine on a bin; reading a probe file.
#include "core/error/Error.H"
#include "seismic/FourierSpectrum.H"
#include "seismic/RecordProcessing.H"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

using namespace sgf;

namespace {
double peak(const std::vector<double>& x) {
    double m = 0;
    for (double v : x) m = std::max(m, std::abs(v));
    return m;
}
} // namespace

TEST(RecordProcessing, BaselineRemovesALinearDrift) {
    const double dt = 0.01;
    std::vector<double> drift;
    for (int k = 0; k < 2001; ++k) drift.push_back(0.03 - 0.002 * k * dt);
    for (auto fit : {BaselineFit::acceleration, BaselineFit::velocity, BaselineFit::displacement}) {
        const int order = static_cast<int>(fit) + 1 + (fit == BaselineFit::displacement);
        EXPECT_LT(peak(baselineCorrect(drift, dt, order, fit)), 1e-12) << "fit " << static_cast<int>(fit);
    }
    EXPECT_THROW(baselineCorrect(drift, dt, 1, BaselineFit::displacement), InputError); // no 2nd derivative
}

TEST(RecordProcessing, BaselineLeavesTheLeastSquaresResidual) {
    // a fit to the acceleration: what is left is orthogonal to every power up to the order
    const double dt = 0.01;
    std::vector<double> x;
    for (int k = 0; k <= 2000; ++k) x.push_back(std::sin(2 * M_PI * k * dt) + 0.05 + 0.01 * k * dt);
    const std::vector<double> y = baselineCorrect(x, dt, 2, BaselineFit::acceleration);
    for (int power = 0; power <= 2; ++power) {
        double dot = 0, norm = 0;
        for (std::size_t k = 0; k < y.size(); ++k) {
            const double s = std::pow(2.0 * k / (y.size() - 1) - 1, power);
            dot += y[k] * s, norm += std::abs(x[k] * s);
        }
        EXPECT_LT(std::abs(dot), 1e-12 * norm) << "power " << power;
    }
}

TEST(RecordProcessing, CosineTapers) {
    const std::vector<double> y = cosineTaper(std::vector<double>(101, 1.0), 0.01, 0.2, 0.1);
    EXPECT_DOUBLE_EQ(y[0], 0.0);
    EXPECT_NEAR(y[10], 0.5, 1e-12); // half-way up the 0.2 s ramp
    EXPECT_DOUBLE_EQ(y[50], 1.0);
    EXPECT_NEAR(y[95], 0.5, 1e-12);
    EXPECT_NEAR(y[100], 0.0, 1e-15);
    EXPECT_THROW(cosineTaper(y, 0.01, 0.6, 0.6), InputError);
}

TEST(RecordProcessing, DescribeNamesEachStep) {
    RecordProcessing p;
    EXPECT_EQ(p.describe(), "none (the record as given)");
    p.baselineOrder = 2, p.highpassHz = 0.5, p.lowpassHz = 25, p.causalHighpass = true;
    EXPECT_EQ(p.describe(),
              "baseline order 2 (fit to velocity), high-pass 0.5 Hz (order 4, causal), low-pass 25 Hz "
              "(order 4, zero phase, forward and backward)");
}

TEST(FourierSpectrum, ACosineOnABinHasAmplitudeHalfItsDuration) {
    const double dt = 0.01;
    const int n = 1000, bin = 37; // f = 3.7 Hz
    std::vector<double> x;
    for (int k = 0; k < n; ++k) x.push_back(2.0 * std::cos(2 * M_PI * bin * k / n));
    const FourierSpectrum s = fourierSpectrum(x, dt);
    ASSERT_EQ(s.frequency.size(), static_cast<std::size_t>(n / 2 + 1));
    EXPECT_NEAR(s.frequency[bin], 3.7, 1e-12);
    EXPECT_NEAR(s.amplitude[bin], 2.0 * n * dt / 2, 1e-9); // A N dt / 2
    EXPECT_LT(s.amplitude[bin + 1], 1e-9);
}

TEST(AccelerationRecordProbe, ReadsAVectorComponentAndResamples) {
    const auto dir = std::filesystem::temp_directory_path() / ("sgf-probe-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    {
        std::ofstream f(dir / "acceleration");
        f << "# Probe 0 (0 0 0)\n# Probe 1 (1 0 0)\n#   Time\n";
        for (int k = 0; k <= 10; ++k) f << 0.1 * k << " (" << k << " 0 0) (0 " << 2 * k << " 0)\n";
    }
    AccelerationRecord r = AccelerationRecord::readProbe(dir / "acceleration", 5);
    EXPECT_NEAR(r.dt, 0.1, 1e-12);
    ASSERT_EQ(r.a.size(), 11u);
    EXPECT_NEAR(r.a[3], 6.0 / standardGravity, 1e-12); // SI by default
    r = AccelerationRecord::readProbe(dir / "acceleration", 1, 0.05, "g");
    ASSERT_EQ(r.a.size(), 21u);
    EXPECT_NEAR(r.a[3], 1.5, 1e-12); // linear between samples
    EXPECT_THROW(AccelerationRecord::readProbe(dir / "acceleration", 7), InputError);
    std::filesystem::remove_all(dir);
}
