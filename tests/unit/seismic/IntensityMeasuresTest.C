// Intensity measures of a record against closed forms: a sine a = A sin(2 pi f t) of whole periods
// over a duration T has (from rest) v = A/w (1 - cos w t), so PGV = 2 A / w; Arias intensity
// pi/(2g) A^2 T / 2; its Husid build-up is nearly linear, so D5-95 is about 0.9 T; and its
// Fourier amplitudes in 0.25-20 Hz sit at f alone (whole periods: no leakage), so Tm = 1/f.
#include "seismic/IntensityMeasures.H"

#include <cmath>
#include <gtest/gtest.h>

using namespace sgf;

TEST(IntensityMeasures, ASineAgainstItsClosedForms) {
    const double A = 0.2, f = 2.0, dt = 0.001, T = 10.0, w = 2 * M_PI * f; // A in g
    AccelerationRecord r;
    r.dt = dt;
    for (int k = 0; k <= static_cast<int>(std::lround(T / dt)) - 1; ++k) r.a.push_back(A * std::sin(w * k * dt));
    const IntensityMeasures m = intensityMeasures(r);
    const double Asi = A * standardGravity;
    EXPECT_NEAR(m.pga, A, 1e-6 * A);
    EXPECT_NEAR(m.pgv, 2 * Asi / w, 1e-4 * 2 * Asi / w);
    EXPECT_NEAR(m.arias, M_PI / (2 * standardGravity) * Asi * Asi * T / 2, 1e-3 * m.arias);
    EXPECT_NEAR(m.d595, 0.9 * T, 0.01 * T);
    EXPECT_NEAR(m.tm, 1.0 / f, 1e-9);
}

TEST(IntensityMeasures, IntegrationIsTrapezoidal) {
    const std::vector<double> x{0, 1, 2, 3};
    const std::vector<double> y = integrateTrapezoidal(x, 0.5);
    EXPECT_DOUBLE_EQ(y[3], 0.5 * (0.5 + 1.5 + 2.5)); // 2.25: exact for a linear x
}
