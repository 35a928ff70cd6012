// Wall loads (docs/theory.md Eq. 9.1; the study's Eq. 3-62...3-64): a soil block under a uniform
// pressure p on a ghost floor puts the force -p L (per unit length) on it, with the torque
// -p L^2/2 about the block's left end, for a no-slip and a free-slip floor; a repulsive floor
// takes minus its push.
#include "cloud/SphCloud.H"
#include "functionObjects/wallLoads/VaneStrength.H"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

using namespace sgf;

namespace {

SphCloud block(const std::string& floorModel, double p, int nx, int ny, double dx, const std::string& extra = "") {
    CloudGeometry g;
    g.dim = 2;
    g.spacing = dx;
    g.materialNames = {"m"};
    g.wallNames = {"floor"};
    CloudData soil;
    soil.name = "soil";
    std::vector<double> m, rho;
    std::vector<long> mat, ids;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            soil.positions.push_back({(i + 0.5) * dx, (j + 0.5) * dx, 0});
            m.push_back(1000 * dx * dx);
            rho.push_back(1000);
            mat.push_back(0);
            ids.push_back(j * nx + i);
        }
    soil.scalarFields = {{"mass", m}, {"rho", rho}};
    soil.labelFields = {{"material", mat}, {"origId", ids}};
    soil.symmTensorFields = {{"sigma", std::vector<SymmTensor>(soil.size(), SymmTensor{-p, 0, 0, -p, 0, -p})}};
    CloudData walls;
    walls.name = "walls";
    for (int k = 0; k < 3; ++k)
        for (int i = -3; i < nx + 3; ++i) walls.positions.push_back({(i + 0.5) * dx, -(k + 0.5) * dx, 0});
    const std::size_t nw = walls.positions.size();
    std::vector<double> dist;
    for (std::size_t q = 0; q < nw; ++q) dist.push_back(-walls.positions[q].y);
    walls.labelFields = {{"wallId", std::vector<long>(nw, 0)}};
    walls.scalarFields = {{"mass", std::vector<double>(nw, 1000 * dx * dx)}, {"wallDistance", dist}};
    walls.vectorFields = {{"wallNormal", std::vector<Vec3>(nw, {0, 1, 0})}};
    const auto props = Dictionary::fromString(
        "kernel { type cubicSpline; } integrator { type leapFrog; } artificialViscosity { type none; }\n"
        "materials { m { type linearElastic; rho 1000; E 1e6; nu 0.3; } } gravity (0 0 0);\n"
        "boundaries { floor { " +
        floorModel + " } }\n" + extra);
    return SphCloud("soil", props, g, soil, &walls);
}

} // namespace

TEST(WallLoad, UniformPressureOnAGhostFloor) {
    const double p = 1e4, dx = 0.01;
    const int nx = 40;
    const double L = nx * dx;
    for (const char* slip : {"type ghostParticles; slip noSlip;", "type ghostParticles; slip freeSlip;"}) {
        SphCloud c = block(slip, p, nx, 10, dx);
        c.computeRates(); // builds the neighbour lists
        const auto load = c.wallLoad(c.wallIndex("floor"), {0, 0, 0});
        EXPECT_NEAR(load.force.y, -p * L, 0.03 * p * L) << slip;
        EXPECT_NEAR(load.force.x, 0.0, 1e-9 * p * L) << slip;
        EXPECT_NEAR(load.torque.z, -p * L * L / 2, 0.03 * p * L * L / 2) << slip;
        EXPECT_EQ(load.nParticles, 3 * (nx + 6));
        EXPECT_NEAR(load.centroid.y, -1.5 * dx, 1e-12);
    }
}

TEST(WallLoad, UniformPressureOnAGhostFloorWithTheFullKernelCorrection) {
    // kernelGradientCorrection full: the wall load is the corrected pair force of the momentum
    // equation, and it still carries p L (the block's free edges change B^-1 near them)
    const double p = 1e4, dx = 0.01;
    const int nx = 40;
    const double L = nx * dx;
    for (const char* slip : {"type ghostParticles; slip noSlip;", "type ghostParticles; slip freeSlip;"}) {
        SphCloud c = block(slip, p, nx, 10, dx, "kernelGradientCorrection full;");
        c.computeRates(); // builds the neighbour lists and B^-1
        const auto load = c.wallLoad(c.wallIndex("floor"), {0, 0, 0});
        SphCloud plain = block(slip, p, nx, 10, dx);
        plain.computeRates();
        const double uncorrected = plain.wallLoad(plain.wallIndex("floor"), {0, 0, 0}).force.y;
        std::printf("%s full correction: Fy/(pL) = %.5f (uncorrected %.5f)\n", slip, load.force.y / (-p * L),
                    uncorrected / (-p * L));
        EXPECT_GT(std::abs(load.force.y - uncorrected), 1e-6 * p * L) << "the corrected pair force is not used";
        EXPECT_NEAR(load.force.y, -p * L, 0.03 * p * L) << slip;
        EXPECT_NEAR(load.force.x, 0.0, 1e-9 * p * L) << slip;
        EXPECT_NEAR(load.torque.z, -p * L * L / 2, 0.03 * p * L * L / 2) << slip;
        EXPECT_EQ(load.nParticles, 3 * (nx + 6));
        EXPECT_NEAR(load.centroid.y, -1.5 * dx, 1e-12);
    }
}

TEST(WallLoad, RepulsiveFloorTakesMinusItsPush) {
    const double dx = 0.01;
    SphCloud c = block("type repulsive; D 1.0; r0 0.015;", 0.0, 10, 1, dx);
    c.computeRates();
    const auto load = c.wallLoad(0, {});
    // the block's row at dx/2 above the wall line at -dx/2: inside r0 = 1.5 dx of the top wall row
    double push = 0;
    for (std::size_t i = 0; i < c.fields().nSoil; ++i) push += c.fields().m[i] * c.fields().dvdt[i].y;
    EXPECT_GT(push, 0);
    EXPECT_NEAR(load.force.y, -push, 1e-9 * push);
}

TEST(WallLoad, VaneStrengthFormula) {
    // Eq. 3-62 for the study's blade (d = 2.5 cm, h = 5 cm): Su = T / (pi d^2 (h/2 + d/6))
    const double d = 0.025, h = 0.05, Su = 5.02e3;
    // the torque of a cylinder of diameter d and height h sheared at Su on its side and both
    // ends: side Su (pi d h) d/2, each end Su 2 pi (d/2)^3 / 3
    const double side = Su * M_PI * d * h * d / 2, ends = 2 * Su * 2 * M_PI * std::pow(d / 2, 3) / 3;
    EXPECT_NEAR(vaneStrength(side + ends, d, h), Su, 1e-12 * Su);
}

TEST(SurfaceLoad, PressureOnTheTopRowPushesDownWithPTimesTheWidth) {
    // 10 x 4 particles, no stress: the rates are the load alone
    const double dx = 0.01, p = 2e3;
    CloudGeometry g;
    g.dim = 2;
    g.spacing = dx;
    g.materialNames = {"m"};
    CloudData soil;
    soil.name = "soil";
    std::vector<double> m, rho;
    std::vector<long> mat, ids;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 10; ++i) {
            soil.positions.push_back({(i + 0.5) * dx, (j + 0.5) * dx, 0});
            m.push_back(1000 * dx * dx);
            rho.push_back(1000);
            mat.push_back(0);
            ids.push_back(j * 10 + i);
        }
    soil.scalarFields = {{"mass", m}, {"rho", rho}};
    soil.labelFields = {{"material", mat}, {"origId", ids}};
    const auto props = Dictionary::fromString(
        "kernel { type cubicSpline; } integrator { type leapFrog; } artificialViscosity { type none; }\n"
        "materials { m { type linearElastic; rho 1000; E 1e6; nu 0.3; } } gravity (0 0 0);\n"
        "surfaceLoads { top { type pressure; p 2e3; normal (0 1 0); min (-1 0.03 -1); max (1 1 1); } }");
    SphCloud c("soil", props, g, soil, nullptr);
    c.computeRates();
    double Fy = 0, Fx = 0;
    int loaded = 0;
    for (std::size_t i = 0; i < c.fields().nSoil; ++i) {
        Fy += c.fields().m[i] * c.fields().dvdt[i].y;
        Fx += c.fields().m[i] * c.fields().dvdt[i].x;
        loaded += c.fields().dvdt[i].y < 0;
    }
    EXPECT_EQ(loaded, 10);
    EXPECT_NEAR(Fy, -p * 10 * dx, 1e-9 * p * dx);
    EXPECT_NEAR(Fx, 0.0, 1e-12);
    ASSERT_EQ(c.surfaceLoadNotes().size(), 1u);
    // a box that holds no particle is an error naming the load
    const auto empty = Dictionary::fromString(
        "kernel { type cubicSpline; } integrator { type leapFrog; } artificialViscosity { type none; }\n"
        "materials { m { type linearElastic; rho 1000; E 1e6; nu 0.3; } } gravity (0 0 0);\n"
        "surfaceLoads { top { type pressure; p 2e3; normal (0 1 0); min (5 5 5); max (6 6 6); } }");
    EXPECT_THROW(SphCloud("soil", empty, g, soil, nullptr), InputError);
}
