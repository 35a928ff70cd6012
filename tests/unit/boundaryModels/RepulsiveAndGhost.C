// Boundary models against their formulas and in a cloud: the repulsive wall (Monaghan 1994)
// stops a particle thrown at it; Zhu's ghost velocity and the free-slip stress mirror; the ghosts'
// stress and velocity-gradient terms exchange no energy with the soil (gradientVelocity mirror).
#include "cloud/SphCloud.H"
#include "submodels/boundaryModels/ghostParticles/GhostParticles.H"
#include "submodels/boundaryModels/repulsive/Repulsive.H"

#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>
#include <utility>
#include <vector>
#include <gtest/gtest.h>

using namespace sgf;

TEST(RepulsiveBoundary, LennardJonesForm) {
    const double D = 10, r0 = 0.01;
    const Vec3 r{0.005, 0, 0};
    const Vec3 a = Repulsive::force(r, 0.005, D, r0, 12, 4);
    EXPECT_NEAR(a.x, D * (std::pow(2.0, 12) - std::pow(2.0, 4)) / 0.005, 1e-9 * std::abs(a.x)); // r/r^2 = 1/r
    EXPECT_GT(a.x, 0); // pushes the soil particle away from the wall
    EXPECT_EQ(Repulsive::force({0.011, 0, 0}, 0.011, D, r0, 12, 4).x, 0.0); // nothing beyond r0
}

namespace {
constexpr double kDx = 0.01;
/// One soil particle at x0 moving at v0 over a line of repulsive wall particles at y = wallY,
/// spaced `pitch` from x = xFrom to xTo, under gravity (0, -g, 0); `floor` is the wall's dictionary.
SphCloud particleOverFloor(const Vec3& x0, const Vec3& v0, double wallY, double pitch, double xFrom, double xTo,
                           double g, const std::string& floor) {
    CloudGeometry geo;
    geo.dim = 2;
    geo.spacing = kDx;
    geo.materialNames = {"m"};
    geo.wallNames = {"floor"};
    CloudData soil;
    soil.name = "soil";
    soil.positions = {x0};
    soil.scalarFields = {{"mass", {0.1}}, {"rho", {1000}}};
    soil.labelFields = {{"material", {0}}, {"origId", {0}}};
    soil.vectorFields = {{"U", {v0}}};
    CloudData walls;
    walls.name = "walls";
    for (double x = xFrom; x <= xTo + 1e-12; x += pitch) walls.positions.push_back({x, wallY, 0});
    const std::size_t nw = walls.positions.size();
    walls.labelFields = {{"wallId", std::vector<long>(nw, 0)}};
    walls.scalarFields = {{"mass", std::vector<double>(nw, 0.1)}, {"wallDistance", std::vector<double>(nw, 0.5 * kDx)}};
    walls.vectorFields = {{"wallNormal", std::vector<Vec3>(nw, {0, 1, 0})}};
    const auto props = Dictionary::fromString(
        "kernel { type cubicSpline; } integrator { type leapFrog; } artificialViscosity { type none; }"
        "materials { m { type linearElastic; rho 1000; E 1e6; nu 0.3; } } gravity (0 " +
        std::to_string(-g) + " 0); boundaries { floor { " + floor + " } }");
    return SphCloud("soil", props, geo, soil, &walls);
}
} // namespace

TEST(RepulsiveBoundary, StopsAParticleThrownAtTheWall) {
    const double dx = kDx;
    SphCloud cloud = particleOverFloor({0, 0.5 * dx, 0}, {0, -1.0, 0}, -0.5 * dx, dx, -5 * dx, 5 * dx, 0,
                                       "type repulsive; D 1.0; r0 0.01;");
    double yMin = 1;
    for (int s = 0; s < 4000; ++s) {
        cloud.evolve(s * 2e-6, 2e-6);
        yMin = std::min(yMin, cloud.fields().x[0].y);
    }
    EXPECT_GT(yMin, -0.5 * dx + 1e-4) << "penetrated the wall line";
    EXPECT_GT(cloud.fields().v[0].y, 0.5) << "should bounce back (no dissipation)";
}

TEST(GhostParticles, ZhuVelocityAndMirroredStress) {
    const Vec3 n{0, 1, 0}, vA{2, -1, 0}, vW{0, 0, 0};
    // dA = dB: beta = 2 capped at 1.5 -> vB = -0.5 vA (no-slip)
    const Vec3 noSlip = GhostParticles::ghostVelocity(vA, vW, n, 0.01, 0.01, 1.5, true, 1e-3);
    EXPECT_NEAR(noSlip.x, -1.0, 1e-15);
    EXPECT_NEAR(noSlip.y, 0.5, 1e-15);
    const Vec3 freeSlip = GhostParticles::ghostVelocity(vA, vW, n, 0.01, 0.01, 1.5, false, 1e-3);
    EXPECT_NEAR(freeSlip.x, 2.0, 1e-15); // tangential kept
    EXPECT_NEAR(freeSlip.y, 0.5, 1e-15);
    // the mirror flips the normal-tangential shear and keeps the normal stresses
    const SymmTensor s(-10, 3, 1, -20, 2, -15), m = mirror(s, n);
    EXPECT_DOUBLE_EQ(m.xx, -10);
    EXPECT_DOUBLE_EQ(m.yy, -20);
    EXPECT_DOUBLE_EQ(m.zz, -15);
    EXPECT_DOUBLE_EQ(m.xy, -3);
    EXPECT_DOUBLE_EQ(m.yz, -2);
    EXPECT_DOUBLE_EQ(m.xz, 1);
}

TEST(GhostParticles, WarnsOfExtrapolatedNoSlipGhostsBelowBetaMaxOneAndAHalf) {
    // extrapolated ghosts with betaMax 1 make an elastic solid at rest unstable
    // (tests/regression/ghostWallStability.sh); mirror ghosts do not, at any betaMax
    const auto d = Dictionary::fromString(R"(
        low    { type ghostParticles; slip noSlip; betaMax 1; gradientVelocity extrapolated; }
        mirror { type ghostParticles; slip noSlip; betaMax 1; }
        dflt   { type ghostParticles; slip noSlip; gradientVelocity extrapolated; }
        free   { type ghostParticles; slip freeSlip; betaMax 1; gradientVelocity extrapolated; }
    )");
    const GhostParticles low(d.subDict("low"), "low", 0.01), mirror(d.subDict("mirror"), "mirror", 0.01),
        dflt(d.subDict("dflt"), "dflt", 0.01), free(d.subDict("free"), "free", 0.01);
    ASSERT_EQ(low.notes().size(), 1u);
    EXPECT_NE(low.notes()[0].find("wall 'low'"), std::string::npos);
    EXPECT_NE(low.notes()[0].find("betaMax 1 (< 1.5) and gradientVelocity extrapolated"), std::string::npos);
    EXPECT_TRUE(mirror.notes().empty());
    EXPECT_TRUE(dflt.notes().empty());
    EXPECT_TRUE(free.notes().empty());
}

namespace {
/// The power the ghosts' stress term (momentum) and velocity-gradient term (strain power) exchange
/// with soil particle A at x over a floor y = 0 of ghosts at rest, for the wall `spec`: with g_B
/// any vector per ghost (here r_AB, a kernel gradient's direction), the two are
///   m_A m_B vA . (P_A + P_B) g_B   and   V_A sigma_A : vol_B (v_B - vA) (x) g_B.
/// Returns {momentum power, strain power}.
std::pair<double, double> ghostPowers(const char* spec, const Vec3& x, const Vec3& vA) {
    const auto d = Dictionary::fromString(std::string("w { type ghostParticles; ") + spec + " }");
    const GhostParticles wall(d.subDict("w"), "w", 0.01);
    std::vector<Vec3> xs, vs, normals;
    std::vector<double> ms, dists;
    for (int layer = 0; layer < 3; ++layer)
        for (int i = -3; i <= 3; ++i) {
            xs.push_back({0.01 * i, -0.005 - 0.01 * layer, 0});
            vs.push_back({0, 0, 0});
            normals.push_back({0, 1, 0});
            ms.push_back(0.2);
            dists.push_back(0.005 + 0.01 * layer);
        }
    WallParticles w;
    w.x = xs.data();
    w.v = vs.data();
    w.m = ms.data();
    w.normal = normals.data();
    w.distance = dists.data();
    w.dMin = 0.005;
    ContactCentre a;
    a.x = x;
    a.v = vA;
    a.rho = 2000;
    const SymmTensor sigma(-3e3, 700, 0, -5e3, 0, -4e3);
    a.P = (1.0 / (a.rho * a.rho)) * sigma;
    const int n = static_cast<int>(xs.size());
    std::vector<int> j(n);
    for (int k = 0; k < n; ++k) j[k] = k;
    std::vector<WallPartner> out(n);
    wall.partners(a, w, j.data(), n, out.data());
    const double mA = 0.2, VA = mA / a.rho;
    double momentum = 0, strain = 0;
    for (int k = 0; k < n; ++k) {
        const Vec3 g = x - xs[k];
        momentum += mA * ms[k] * dot(vA, dot(a.P + out[k].P, g));
        strain += VA * out[k].vol * dot(out[k].v - vA, dot(sigma, g));
    }
    return {momentum, strain};
}
} // namespace

TEST(GhostParticles, MirrorGhostsExchangeNoEnergyWithTheSoil) {
    // docs/theory.md §8.1: the velocity gradient takes the mirror 2 vWall - vA, the adjoint of the
    // stress term of ghosts carrying sigma_A, at any betaMax; Zhu's velocity stays in the viscosity
    const Vec3 x{0.003, 0.013, 0}, vA{0.4, -0.3, 0};
    for (const char* spec : {"slip noSlip; betaMax 1;", "slip noSlip; betaMax 1.5;", "slip noSlip; betaMax 4;"}) {
        const auto [momentum, strain] = ghostPowers(spec, x, vA);
        EXPECT_GT(std::abs(momentum), 1e-6) << spec;
        EXPECT_NEAR(momentum + strain, 0.0, 1e-12 * std::abs(momentum)) << spec;
    }
    // Zhu's velocity in the gradient too: the balance is off by (2 - beta)/2 of the stress term's power
    const auto [momentum, strain] = ghostPowers("slip noSlip; betaMax 1; gradientVelocity extrapolated;", x, vA);
    EXPECT_NEAR(momentum + strain, 0.5 * momentum, 1e-12 * std::abs(momentum));
    // the mirror velocity itself
    EXPECT_NEAR(GhostParticles::mirrorVelocity(vA, {0, 0, 0}, {0, 1, 0}, true).x, -0.4, 1e-15);
    const Vec3 free = GhostParticles::mirrorVelocity(vA, {0.1, 0.2, 0}, {0, 1, 0}, false);
    EXPECT_NEAR(free.x, 0.4, 1e-15); // tangential kept
    EXPECT_NEAR(free.y, 2 * 0.2 + 0.3, 1e-15); // normal mirrored about the wall's
}

TEST(RepulsiveBoundary, CoulombFrictionOpposesSlidingAndSticks) {
    const double mu = std::tan(30.0 * M_PI / 180.0);
    const Vec3 F{0, 10, 0}; // net push up
    // sliding: mu |F| against the tangential velocity; the normal component plays no part
    const Vec3 slide = Repulsive::friction(F, {2, -3, 0}, mu, 1e-4);
    EXPECT_NEAR(slide.x, -mu * 10, 1e-12);
    EXPECT_EQ(slide.y, 0.0);
    // slow: capped at |v_t| / dt, so one step stops it without reversing it
    const Vec3 stick = Repulsive::friction(F, {1e-5, 0, 0}, mu, 1e-4);
    EXPECT_NEAR(stick.x, -0.1, 1e-15);
    EXPECT_EQ(Repulsive::friction(F, {0, 1, 0}, mu, 1e-4).x, 0.0); // moving along the push only
    EXPECT_EQ(Repulsive::friction(F, {1, 0, 0}, 0.0, 1e-4).x, 0.0); // frictionless
}

namespace {
/// One particle sliding at vx0 over a smooth repulsive floor (frictionAngle deltaDeg: wall particles
/// a quarter spacing apart) under gravity g, started where the push carries g = 10; returns its
/// final x, its x velocity and its speed after `steps` steps of dt.
std::tuple<double, double, double> slideOnFloor(double deltaDeg, double vx0, double g, double dt, int steps) {
    SphCloud cloud =
        particleOverFloor({0, 0.9888 * kDx, 0}, {vx0, 0, 0}, 0, 0.25 * kDx, -5 * kDx, 15 * kDx, g,
                          "type repulsive; D 1.0; r0 0.01; frictionAngle " + std::to_string(deltaDeg) + ";");
    for (int s = 0; s < steps; ++s) cloud.evolve(s * dt, dt);
    return {cloud.fields().x[0].x, cloud.fields().v[0].x, mag(cloud.fields().v[0])};
}
} // namespace

TEST(RepulsiveBoundary, ABlockSlidesTheCoulombDistanceAndStops) {
    // sliding at v0 under mu g stops after v0^2 / (2 mu g): the mean push over the particle's
    // bounce on the floor carries its weight, so the mean friction is mu g
    const double g = 10, v0 = 0.5, delta = 30, mu = std::tan(delta * M_PI / 180.0);
    const auto [x, vx, speed] = slideOnFloor(delta, v0, g, 1e-5, 20000); // 0.2 s, twice the stop time
    std::printf("Coulomb: x %.5f against %.5f, vx %.3g, speed %.3g\n", x, v0 * v0 / (2 * mu * g), vx, speed);
    EXPECT_NEAR(x, v0 * v0 / (2 * mu * g), 0.01 * v0 * v0 / (2 * mu * g));
    EXPECT_LT(std::abs(vx), 1e-3 * v0) << "should have stopped, not chattered or reversed";
    // frictionless, it keeps its energy (the floor's particles are bumps: they turn some of the
    // sliding into bouncing, which is why a run-out on such a floor still stops)
    const auto [xFree, vxFree, speedFree] = slideOnFloor(0, v0, g, 1e-5, 20000);
    std::printf("frictionless: x %.5f, vx %.3g, speed %.3g\n", xFree, vxFree, speedFree);
    EXPECT_NEAR(speedFree, v0, 0.02 * v0);
}
