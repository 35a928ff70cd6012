// A 1-D (uniaxial-strain) elastic wave travels at sqrt((K + 4G/3)/rho): a bar of particles
// between two symmetry planes (so lateral strain is zero), an initial velocity pulse that
// splits into two; the right-going peak is tracked. Within 2 % (issue: 1-D wave test).
#include "cloud/SphCloud.H"

#include <cmath>
#include <gtest/gtest.h>
#include <iostream>

using namespace sgf;

namespace {
struct Bar {
    CloudData soil;
    CloudGeometry geom;
};
Bar makeBar(double dx, double L, int rows, double x0, double w, double amp) {
    Bar b;
    b.geom.dim = 2;
    b.geom.spacing = dx;
    b.geom.materialNames = {"solid"};
    b.soil.name = "soil";
    const int nx = static_cast<int>(std::round(L / dx));
    std::vector<double> m, rho;
    std::vector<long> mat, id;
    std::vector<Vec3> U;
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < nx; ++i) {
            const double x = (i + 0.5) * dx, y = (j + 0.5) * dx;
            b.soil.positions.push_back({x, y, 0});
            m.push_back(1000 * dx * dx);
            rho.push_back(1000);
            mat.push_back(0);
            id.push_back(static_cast<long>(id.size()));
            U.push_back({amp * std::exp(-std::pow((x - x0) / w, 2)), 0, 0});
        }
    b.soil.scalarFields = {{"mass", m}, {"rho", rho}};
    b.soil.labelFields = {{"material", mat}, {"origId", id}};
    b.soil.vectorFields = {{"U", U}};
    return b;
}
double peakPosition(const SphCloud& c, int rows, double xMin) {
    // the bar's middle row, sub-particle peak by a parabola through the largest value
    const auto& f = c.fields();
    const std::size_t nx = f.nSoil / rows, row = rows / 2;
    std::size_t best = 0;
    double vbest = -1;
    for (std::size_t i = 0; i < nx; ++i) {
        const std::size_t k = row * nx + i;
        if (f.x[k].x > xMin && f.v[k].x > vbest) {
            vbest = f.v[k].x;
            best = k;
        }
    }
    const double a = f.v[best - 1].x, b = f.v[best].x, cc = f.v[best + 1].x;
    const double dx = f.x[best + 1].x - f.x[best].x;
    return f.x[best].x + 0.5 * dx * (a - cc) / (a - 2 * b + cc);
}
} // namespace

TEST(ElasticWave, PWaveSpeedWithinTwoPercent) {
    const double dx = 0.002, L = 0.6, H = 6 * dx;
    const int rows = 6;
    Bar bar = makeBar(dx, L, rows, 0.15, 0.04, 1e-3);
    const std::string props = R"(
        kernel { type cubicSpline; }
        smoothingLengthRatio 1.2;
        integrator { type leapFrog; }
        artificialViscosity { type none; }
        materials { solid { type linearElastic; rho 1000; E 1e6; nu 0.3; } }
        gravity (0 0 0);
        boundaries
        {
            bottom { type symmetryPlane; point (0 0 0); normal (0 1 0); }
            top    { type symmetryPlane; point (0 )" +
        std::to_string(H) + R"( 0); normal (0 -1 0); }
        }
    )";
    SphCloud cloud("soil", Dictionary::fromString(props), bar.geom, bar.soil, nullptr);
    const double K = 1e6 / (3 * (1 - 0.6)), G = 1e6 / 2.6, c = std::sqrt((K + 4 * G / 3) / 1000);
    std::string lim;
    cloud.computeRates();
    const double dt = cloud.stableDeltaT(0.3, lim);
    double t = 0, t1 = 0, x1 = 0;
    const double tA = 0.05 / c, tB = 0.3 / c;
    bool haveA = false;
    while (t < tB) {
        cloud.evolve(t, dt);
        t += dt;
        if (!haveA && t >= tA) {
            x1 = peakPosition(cloud, rows, 0.16);
            t1 = t;
            haveA = true;
        }
    }
    const double x2 = peakPosition(cloud, rows, 0.16);
    const double speed = (x2 - x1) / (t - t1);
    std::cout << "P-wave speed: measured " << speed << " m/s, theory " << c << " m/s\n";
    EXPECT_NEAR(speed / c, 1.0, 0.02) << "measured " << speed << " m/s, theory " << c << " m/s";
    // lateral confinement by the symmetry planes: no transverse velocity
    double vyMax = 0;
    for (std::size_t i = 0; i < cloud.fields().nSoil; ++i) vyMax = std::max(vyMax, std::abs(cloud.fields().v[i].y));
    EXPECT_LT(vyMax, 1e-3 * 1e-3);
}
