// Prescribed wall motion: a ghost wall's velocity history (table, linear between points, held
// beyond the ends), its error messages, and the wall's travel in a cloud: the midpoint velocity
// of each step integrates a piecewise-linear history exactly.
#include "cloud/SphCloud.H"
#include "submodels/boundaryModels/ghostParticles/GhostParticles.H"

#include <gtest/gtest.h>

using namespace sgf;

TEST(WallMotion, VelocityTableInterpolatesAndHolds) {
    const auto d = Dictionary::fromString(
        "type ghostParticles; velocity table ((0 (0 0 0)) (0.1 (0 -0.02 0)) (1 (0.01 -0.02 0)));");
    const GhostParticles g(d, "footing", 0.01);
    EXPECT_TRUE(g.motion().timeDependent());
    EXPECT_DOUBLE_EQ(g.motion().velocityAt(-1).y, 0.0);
    EXPECT_DOUBLE_EQ(g.motion().velocityAt(0.05).y, -0.01);
    EXPECT_DOUBLE_EQ(g.motion().velocityAt(0.55).x, 0.005);
    EXPECT_DOUBLE_EQ(g.motion().velocityAt(5).y, -0.02);
    const GhostParticles fixed(Dictionary::fromString("type ghostParticles; velocity (1 2 3);"), "w", 0.01);
    EXPECT_FALSE(fixed.motion().timeDependent());
    EXPECT_DOUBLE_EQ(fixed.motion().velocityAt(7).z, 3.0);
}

TEST(WallMotion, BadTablesNameTheKeyword) {
    for (const char* bad : {"velocity table ((0 (0 0 0)) (0 (1 0 0)));", // times do not rise
                            "velocity table ((0 (0 0)) (1 (1 0 0)));", // a 2-vector
                            "velocity table ();", // empty
                            "velocity table ((0 (0 0 0)) 3);"}) {
        try {
            GhostParticles g(Dictionary::fromString(std::string("type ghostParticles; ") + bad), "w", 0.01);
            ADD_FAILURE() << "accepted: " << bad;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("velocity"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("table ((t0"), std::string::npos) << e.what();
        }
    }
}

TEST(WallMotion, WallTravelsTheIntegralOfItsHistory) {
    const double dx = 0.01;
    CloudGeometry g;
    g.dim = 2;
    g.spacing = dx;
    g.materialNames = {"m"};
    g.wallNames = {"piston"};
    CloudData soil;
    soil.name = "soil";
    soil.positions = {{0, 1.0, 0}}; // far from the wall
    soil.scalarFields = {{"mass", {0.1}}, {"rho", {1000}}};
    soil.labelFields = {{"material", {0}}, {"origId", {0}}};
    CloudData walls;
    walls.name = "walls";
    walls.positions = {{0, 0, 0}, {dx, 0, 0}};
    walls.labelFields = {{"wallId", {0, 0}}};
    walls.scalarFields = {{"mass", {0.1, 0.1}}, {"wallDistance", {0.5 * dx, 0.5 * dx}}};
    walls.vectorFields = {{"wallNormal", {{0, 1, 0}, {0, 1, 0}}}};
    const auto props = Dictionary::fromString(R"(
        kernel { type cubicSpline; } integrator { type leapFrog; } artificialViscosity { type none; }
        materials { m { type linearElastic; rho 1000; E 1e6; nu 0.3; } }
        gravity (0 0 0);
        boundaries { piston { type ghostParticles; velocity table ((0 (0 0 0)) (0.1 (0 0.2 0)) (1 (0 0.2 0))); } })");
    SphCloud cloud("soil", props, g, soil, &walls);
    const double dt = 1e-3;
    for (int s = 0; s < 200; ++s) { // to t = 0.2: ramp (0.01 m) then 0.1 s at 0.2 m/s (0.02 m)
        cloud.evolve(s * dt, dt);
    }
    const auto& f = cloud.fields();
    EXPECT_NEAR(f.x[f.nSoil].y, 0.03, 1e-12);
    EXPECT_NEAR(f.v[f.nSoil].y, 0.2, 1e-12);
}

TEST(WallMotion, RotatingWallStaysOnItsCircle) {
    // a blade of two particles rotating at 2 rad/s about the z axis through (0.1 0 0)
    const double dx = 0.01, omega = 2.0;
    CloudGeometry g;
    g.dim = 3;
    g.spacing = dx;
    g.materialNames = {"m"};
    g.wallNames = {"blade"};
    CloudData soil;
    soil.name = "soil";
    soil.positions = {{1.0, 1.0, 1.0}}; // far away
    soil.scalarFields = {{"mass", {0.1}}, {"rho", {1000}}};
    soil.labelFields = {{"material", {0}}, {"origId", {0}}};
    CloudData walls;
    walls.name = "walls";
    walls.positions = {{0.12, 0, 0}, {0.15, 0, 0.02}};
    walls.labelFields = {{"wallId", {0, 0}}};
    walls.scalarFields = {{"mass", {0.1, 0.1}}, {"wallDistance", {0.0, 0.0}}};
    walls.vectorFields = {{"wallNormal", {{0, 0, 0}, {0, 0, 0}}}}; // made from a region: no plane
    const auto props = Dictionary::fromString(R"(
        kernel { type cubicSpline; } integrator { type leapFrog; } artificialViscosity { type none; }
        materials { m { type linearElastic; rho 1000; E 1e6; nu 0.3; } }
        gravity (0 0 0);
        boundaries { blade { type ghostParticles; slip noSlip; betaMax 1;
                             rotation { origin (0.1 0 0); axis (0 0 2); omega 2; } } })");
    SphCloud cloud("soil", props, g, soil, &walls);
    const auto& f = cloud.fields();
    EXPECT_NEAR(f.v[1].y, omega * 0.02, 1e-12); // omega x r at the start
    const int n = 1000;
    const double dt = 0.5 * M_PI / omega / n; // a quarter turn
    for (int s = 0; s < n; ++s) cloud.evolve(s * dt, dt);
    EXPECT_NEAR(f.x[1].x, 0.1, 1e-12);
    EXPECT_NEAR(f.x[1].y, 0.02, 1e-12);
    EXPECT_NEAR(f.x[2].y, 0.05, 1e-12);
    EXPECT_NEAR(f.x[2].z, 0.02, 1e-12); // along the axis: unchanged
    EXPECT_NEAR(f.v[2].x, -omega * 0.05, 1e-12);
    EXPECT_NEAR(f.v[2].y, 0.0, 1e-12);
}

TEST(WallMotion, RegionWallsNeedNoSlipAndBetaOne) {
    CloudGeometry g;
    g.dim = 2;
    g.spacing = 0.01;
    g.materialNames = {"m"};
    g.wallNames = {"box"};
    CloudData soil;
    soil.name = "soil";
    soil.positions = {{0, 0.5, 0}};
    soil.scalarFields = {{"mass", {0.1}}, {"rho", {1000}}};
    soil.labelFields = {{"material", {0}}, {"origId", {0}}};
    CloudData walls;
    walls.name = "walls";
    walls.positions = {{0, 0, 0}};
    walls.labelFields = {{"wallId", {0}}};
    walls.scalarFields = {{"mass", {0.1}}, {"wallDistance", {0.0}}};
    walls.vectorFields = {{"wallNormal", {{0, 0, 0}}}};
    const auto props = Dictionary::fromString(R"(
        kernel { type cubicSpline; } integrator { type leapFrog; } artificialViscosity { type none; }
        materials { m { type linearElastic; rho 1000; E 1e6; nu 0.3; } }
        gravity (0 0 0);
        boundaries { box { type ghostParticles; slip noSlip; } })");
    try {
        SphCloud cloud("soil", props, g, soil, &walls);
        ADD_FAILURE() << "a region wall with betaMax 1.5 was accepted";
    } catch (const InputError& e) { EXPECT_NE(std::string(e.what()).find("betaMax 1"), std::string::npos) << e.what(); }
}

TEST(WallMotion, RotationRampsUpOverRampTime) {
    const GhostParticles g(
        Dictionary::fromString("type ghostParticles; slip noSlip; betaMax 1; "
                               "rotation { origin (0 0 0); axis (0 0 1); omega 0.4; rampTime 0.5; }"),
        "blade", 0.01);
    EXPECT_TRUE(g.motion().rampsRotation());
    EXPECT_DOUBLE_EQ(g.motion().angularVelocityAt(0.0).z, 0.0);
    EXPECT_DOUBLE_EQ(g.motion().angularVelocityAt(0.25).z, 0.2);
    EXPECT_DOUBLE_EQ(g.motion().angularVelocityAt(3.0).z, 0.4);
}
