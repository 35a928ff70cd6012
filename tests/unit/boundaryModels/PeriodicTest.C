// Periodic boundaries (submodels/boundaryModels/periodic): a standing shear wave in a box that is
// periodic in x and y swings at the period P/Vs of the continuum (no free surface anywhere); a
// cloud translating through a periodic box comes back through the other face with a continuous
// displacement; a period shorter than the kernel reach is an input error naming the keyword.
#include "cloud/SphCloud.H"
#include "core/error/Error.H"
#include "LatticeCloud.H"

#include <cmath>
#include <gtest/gtest.h>
#include <iostream>

using namespace sgf;

namespace {
const double kPi = 3.14159265358979323846;

using Box = test::Lattice;
template <class U> Box makeBox(double dx, int nx, int ny, U u) { return test::lattice2D(nx, ny, dx, 1000, u); }
std::string props(const std::string& boundaries) {
    return R"(
        kernel { type cubicSpline; }
        smoothingLengthRatio 1.2;
        integrator { type leapFrog; }
        artificialViscosity { type none; }
        materials { solid { type linearElastic; rho 1000; E 1e6; nu 0.3; } }
        gravity (0 0 0);
        boundaries { )" +
        boundaries + " }\n";
}
} // namespace

TEST(Periodic, StandingShearWaveHasTheContinuumPeriod) {
    // 80 particles a wavelength: SPH's dispersion makes the period +5.0, +2.4 and +1.5 % long at 20, 40
    // and 80 (+4.5, +2.0, +1.1 % with kernelGradientCorrection)
    const double dx = 0.0025, P = 0.2, V = 1e-3;
    const int nx = static_cast<int>(std::lround(P / dx)), ny = 8;
    const double k = 2 * kPi / P;
    Box box = makeBox(dx, nx, ny, [&](const Vec3& x) { return Vec3{0, V * std::sin(k * x.x), 0}; });
    const std::string b = "sx { type periodic; point (0 0 0); normal (1 0 0); period 0.2; }"
                          "sy { type periodic; point (0 0 0); normal (0 1 0); period " +
        std::to_string(8 * dx) + "; }";
    SphCloud cloud("soil", Dictionary::fromString(props(b)), box.geom, box.soil, nullptr);
    const double G = 1e6 / 2.6, Vs = std::sqrt(G / 1000), T = P / Vs;
    auto mode = [&] { // projection of v_y on sin(kx)
        double a = 0, n = 0;
        const auto& f = cloud.fields();
        for (std::size_t i = 0; i < f.nSoil; ++i) {
            const double s = std::sin(k * f.x[i].x);
            a += f.v[i].y * s;
            n += s * s;
        }
        return a / n;
    };
    std::string lim;
    cloud.computeRates();
    const double dt = cloud.stableDeltaT(0.3, lim);
    double t = 0, aPrev = mode(), tCross = -1, aMin = 1;
    while (t < 0.6 * T) {
        cloud.evolve(t, dt);
        t += dt;
        const double a = mode();
        aMin = std::min(aMin, a);
        if (tCross < 0 && a < 0 && aPrev >= 0) tCross = t - dt * a / (a - aPrev); // a quarter period
        aPrev = a;
    }
    std::cout << "standing shear wave: quarter period " << tCross << " s, theory " << T / 4
              << " s; amplitude at the half period " << -aMin / V << " of the initial\n";
    EXPECT_NEAR(4 * tCross / T, 1.0, 0.02);
    EXPECT_GT(-aMin / V, 0.95); // swings back almost fully: the faces neither reflect nor absorb
    Vec3 p{};
    for (std::size_t i = 0; i < cloud.fields().nSoil; ++i) p += cloud.fields().m[i] * cloud.fields().v[i];
    EXPECT_LT(std::abs(p.y), 1e-12);
    EXPECT_EQ(cloud.fields().nSoil, static_cast<std::size_t>(nx * ny));
}

TEST(Periodic, TranslatingCloudWrapsWithContinuousDisplacement) {
    // under a uniform pressure, periodic in x and y: no face is free, so no particle feels a force
    // (without the images the faces would be free surfaces under 1 kPa and fly apart)
    const double dx = 0.01, U = 1.0;
    const int nx = 10, ny = 8;
    Box box = makeBox(dx, nx, ny, [&](const Vec3&) { return Vec3{U, 0, 0}; });
    box.soil.symmTensorFields = {
        {"sigma", std::vector<SymmTensor>(box.soil.size(), SymmTensor{-1e3, 0, 0, -1e3, 0, -1e3})}};
    SphCloud cloud("soil",
                   Dictionary::fromString(props("sx { type periodic; point (0 0 0); normal (1 0 0); period 0.1; }"
                                                "sy { type periodic; point (0 0 0); normal (0 1 0); period 0.08; }")),
                   box.geom, box.soil, nullptr);
    std::string lim;
    cloud.computeRates();
    const double dt = 0.5 * cloud.stableDeltaT(0.3, lim);
    double t = 0;
    while (t < 0.25) {
        cloud.evolve(t, dt);
        t += dt;
    } // two and a half periods
    const auto& f = cloud.fields();
    const double reach = 2 * 1.2 * dx * 1.25;
    double dispErr = 0, vErr = 0, xMin = 1, xMax = -1;
    for (std::size_t i = 0; i < f.nSoil; ++i) {
        dispErr = std::max(dispErr, std::abs((f.x[i].x - f.x0[i].x) - U * t));
        vErr = std::max(vErr, std::abs(f.v[i].x - U) + std::abs(f.v[i].y));
        xMin = std::min(xMin, f.x[i].x);
        xMax = std::max(xMax, f.x[i].x);
    }
    EXPECT_LT(dispErr, 1e-9);
    EXPECT_LT(vErr, 1e-6); // no force at the faces: the lattice is seamless
    EXPECT_GT(xMin, -0.5 * reach); // put back into the box (up to half a skin between rebuilds)
    EXPECT_LT(xMax, 0.1 + 0.5 * reach);
}

TEST(Periodic, PeriodShorterThanTheKernelReachIsAnError) {
    Box box = makeBox(0.01, 4, 4, [](const Vec3&) { return Vec3{}; });
    try {
        SphCloud cloud(
            "soil", Dictionary::fromString(props("sx { type periodic; point (0 0 0); normal (1 0 0); period 0.04; }")),
            box.geom, box.soil, nullptr);
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("period"), std::string::npos) << m;
        EXPECT_NE(m.find("kernel reach"), std::string::npos) << m;
    }
}

TEST(Periodic, ParticleOnTheFaceIsNotCopiedBackOntoItself) {
    // a lattice that starts on the lower face (x = 0): its copy at x = P lies on the upper face,
    // and the upper face must not copy it back to x = 0
    const double dx = 0.01;
    Box box = makeBox(dx, 10, 4, [](const Vec3&) { return Vec3{}; });
    for (auto& x : box.soil.positions) x.x -= 0.5 * dx;
    SphCloud cloud("soil",
                   Dictionary::fromString(props("sx { type periodic; point (0 0 0); normal (1 0 0); period 0.1; }")),
                   box.geom, box.soil, nullptr);
    cloud.computeRates();
    const auto& f = cloud.fields();
    ASSERT_GT(f.size(), f.nSoil); // images exist
    double closest = 1;
    for (std::size_t i = 0; i < f.nSoil; ++i)
        for (std::size_t j = 0; j < f.size(); ++j)
            if (j != i) closest = std::min(closest, std::sqrt(mag2(f.x[i] - f.x[j])));
    EXPECT_GT(closest, 0.99 * dx);
}

TEST(Periodic, SoilWiderThanThePeriodIsAnError) {
    Box box = makeBox(0.01, 10, 4, [](const Vec3&) { return Vec3{}; });
    try {
        SphCloud cloud(
            "soil", Dictionary::fromString(props("sx { type periodic; point (0 0 0); normal (1 0 0); period 0.08; }")),
            box.geom, box.soil, nullptr);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("more than the period"), std::string::npos) << e.what();
    }
}
