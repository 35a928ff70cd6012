// Contract tests over every registered boundary model (BoundaryModel::Registry), so that a new
// wall type is tested the day it registers (tests/unit/boundaryModels/pluginWall registers one
// from the test tree, and it is tested here too). The scene: an elastic block (10 x 8 particles,
// dx 1 cm, E 1 MPa, nu 0.3, rho 1000) under gravity, in its geostatic stress (sigma_yy =
// -rho g (H - y), sigma_xx = nu/(1-nu) sigma_yy), resting on a floor between two side walls.
// A model with particles is all three walls (three layers each); a model without particles
// (symmetryPlane, periodic, quiet) is the left side (periodic: both sides), with ghost walls
// elsewhere. (A quiet side holds no static load: its dashpots let the block's geostatic
// sigma_xx push it out at sigma_xx / (rho cp), about 1 cm/s, well inside the limits.)
//   MomentumBalanceWithWallLoad  after 0.02 s in contact, sum m a - M g + sum over walls of the
//                                wall load = 0 to round-off: every force a wall puts on the soil
//                                is in its load, and the walls carry the block (walls with
//                                particles only: images carry no load)
//   BlockStaysAtRest             over 0.05 s (about 25 wave transits of the block) the soil
//                                stays slower than 0.3 m/s (a wall that lets the block fall
//                                through half a spacing before it holds it gives 0.22 m/s; ghost
//                                walls keep the geostatic block at about 0.005 m/s), its stress
//                                below rho c v + rho g H = 9.0 kPa (the elastic impact of that
//                                fall on the block's weight; ghosts keep it at about 1.1 kPa), and
//                                no soil particle leaves the box by more than half a spacing
#include "LatticeCloud.H"
#include "RegistryContract.H"
#include "cloud/SphCloud.H"

#include <cmath>
#include <gtest/gtest.h>

namespace sgf::test {
namespace {

const char* const kFile = "tests/unit/contracts/BoundaryContracts.C";
constexpr double dx = 0.01, rho = 1000, g = 9.81, nu = 0.3;
constexpr int nx = 10, ny = 8;
constexpr double W = nx * dx, H = ny * dx;

/// The boundary entry of a model, with `%` where a wall's name would make a difference (none yet).
const SampleTable<std::string> samples = {
    {"ghostParticles", {"type ghostParticles; slip noSlip; betaMax 1.5;", "type ghostParticles; slip freeSlip;"}},
    {"repulsive", {"type repulsive; D 0.5; r0 0.01;"}},
    {"symmetryPlane", {"type symmetryPlane; point (0 0 0); normal (1 0 0);"}},
    {"periodic", {"type periodic; point (0 0 0); normal (1 0 0); period 0.1;"}},
    {"springWall", {"type springWall; k 1e4; range 0.01;"}},
    {"quiet",
     {"type quiet; point (0 0 0); normal (1 0 0);",
      "type quiet; point (0 0 0); normal (1 0 0); cp 36; cs 19; layers 2;"}},
};

struct Scene {
    CloudGeometry geom;
    CloudData soil, walls;
    std::string boundaries;
    bool modelWalls = false; ///< the model is the walls (it has particles)
};

bool hasParticles(const std::string& entry) {
    return BoundaryModel::New(Dictionary::fromString(entry), "probe", dx)->hasParticles();
}

Scene scene(const std::string& entry) {
    Scene s;
    s.modelWalls = hasParticles(entry);
    const bool periodic = entry.find("periodic") != std::string::npos;
    const Lattice block = lattice2D(nx, ny, dx, rho, [](const Vec3&) { return Vec3{}; });
    s.geom = block.geom;
    s.soil = block.soil;
    std::vector<SymmTensor> sigma;
    for (const Vec3& x : s.soil.positions) {
        const double syy = -rho * g * (H - x.y);
        sigma.push_back({nu / (1 - nu) * syy, 0, 0, syy, 0, nu / (1 - nu) * syy});
    }
    s.soil.symmTensorFields = {{"sigma", sigma}};
    // walls: floor (overhanging the box by 4 dx), left and right, three layers each
    std::vector<long> wid;
    std::vector<Vec3> wn;
    std::vector<double> wd;
    auto add = [&](int w, const Vec3& x, const Vec3& n, double d) {
        s.walls.positions.push_back(x);
        wid.push_back(w);
        wn.push_back(n);
        wd.push_back(d);
    };
    const bool sides = !periodic, left = s.modelWalls;
    s.geom.wallNames = {"floor"};
    if (left) s.geom.wallNames.push_back("left");
    if (sides) s.geom.wallNames.push_back("right");
    const int iRight = left ? 2 : 1;
    for (int l = 0; l < 3; ++l) {
        const double d = (l + 0.5) * dx;
        for (int i = -4; i < nx + 4; ++i) add(0, {(i + 0.5) * dx, -d, 0}, {0, 1, 0}, d);
        for (int j = 0; j < ny + 2; ++j) {
            if (left) add(1, {-d, (j + 0.5) * dx, 0}, {1, 0, 0}, d);
            if (sides) add(iRight, {W + d, (j + 0.5) * dx, 0}, {-1, 0, 0}, d);
        }
    }
    s.walls.name = "walls";
    s.walls.labelFields = {{"wallId", wid}};
    s.walls.scalarFields = {{"mass", std::vector<double>(wid.size(), rho * dx * dx)}, {"wallDistance", wd}};
    s.walls.vectorFields = {{"wallNormal", wn}};
    const std::string ghost = "type ghostParticles; slip noSlip; betaMax 1.5;";
    const std::string wall = s.modelWalls ? entry : ghost;
    s.boundaries = "boundaries { floor { " + wall + " } ";
    if (left) s.boundaries += "left { " + wall + " } ";
    if (sides) s.boundaries += "right { " + wall + " } ";
    if (!s.modelWalls) s.boundaries += "model { " + entry + " } ";
    s.boundaries += "}";
    return s;
}

SphCloud cloudOf(const Scene& s) {
    const std::string props = "kernel { type cubicSpline; } smoothingLengthRatio 1.2; integrator { type leapFrog; }\n"
                              "artificialViscosity { type none; } gravity (0 -9.81 0);\n"
                              "materials { solid { type linearElastic; rho 1000; E 1e6; nu 0.3; } }\n" +
        s.boundaries;
    return SphCloud("soil", Dictionary::fromString(props, kFile), s.geom, s.soil, &s.walls);
}

class ContractBoundary : public RegistryContract<std::string> {
protected:
    ContractBoundary() : RegistryContract(samples, kFile) {}
};

TEST_P(ContractBoundary, MomentumBalanceWithWallLoad) {
    for (const std::string& entry : all()) {
        SCOPED_TRACE(entry);
        const Scene s = scene(entry);
        if (!s.modelWalls) GTEST_SKIP() << "a boundary without particles carries no wall load";
        SphCloud cloud = cloudOf(s);
        cloud.computeRates();
        std::string limiter;
        const double dt = cloud.stableDeltaT(0.3, limiter);
        for (double t = 0; t < 0.02; t += dt) cloud.evolve(t, dt); // in contact with the walls
        cloud.computeRates();
        const auto& f = cloud.fields();
        Vec3 net, scale;
        for (std::size_t i = 0; i < f.nSoil; ++i) {
            net += f.m[i] * (f.dvdt[i] - cloud.gravity());
            scale += f.m[i] * Vec3{std::abs(f.dvdt[i].x), std::abs(f.dvdt[i].y), 0};
        }
        Vec3 onWalls;
        for (const auto& name : s.geom.wallNames) onWalls += cloud.wallLoad(cloud.wallIndex(name), Vec3{}).force;
        // what the walls do to the soil is minus what the soil does to them
        const double tol = 1e-9 * (mag(scale) + 1e-30);
        EXPECT_NEAR(net.x + onWalls.x, 0.0, tol) << "net force on the soil " << net.x << ", walls " << onWalls.x;
        EXPECT_NEAR(net.y + onWalls.y, 0.0, tol) << "net force on the soil " << net.y << ", walls " << onWalls.y;
        EXPECT_LT(onWalls.y, -0.1 * rho * W * H * g) << "the walls carry no weight";
    }
}

TEST_P(ContractBoundary, BlockStaysAtRest) {
    for (const std::string& entry : all()) {
        SCOPED_TRACE(entry);
        const Scene s = scene(entry);
        SphCloud cloud = cloudOf(s);
        cloud.computeRates();
        std::string limiter;
        const double dt = cloud.stableDeltaT(0.3, limiter);
        double vMax = 0, sMax = 0, out = 0, t = 0;
        while (t < 0.05) {
            cloud.evolve(t, dt);
            t += dt;
            const auto& f = cloud.fields();
            for (std::size_t i = 0; i < f.nSoil; ++i) {
                vMax = std::max(vMax, mag(f.v[i]));
                const SymmTensor& a = f.sigma[i];
                sMax = std::max({sMax, std::abs(a.xx), std::abs(a.yy), std::abs(a.xy)});
                out = std::max({out, -f.x[i].y, -f.x[i].x, f.x[i].x - W});
            }
        }
        RecordProperty("vMax", std::to_string(vMax));
        std::printf("%s: over 0.05 s, |U| max %.3g m/s, |sigma| max %.3g Pa, out of the box %.3g m\n", entry.c_str(),
                    vMax, sMax, out);
        EXPECT_LT(vMax, 0.3);
        const double c =
            std::sqrt(1e6 * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) / rho); // K + 4G/3 = E(1-nu)/((1+nu)(1-2nu))
        EXPECT_LT(sMax, rho * c * std::sqrt(g * dx) + rho * g * H);
        if (entry.find("periodic") == std::string::npos) { EXPECT_LT(out, 0.5 * dx); }
    }
}

INSTANTIATE_TEST_SUITE_P(, ContractBoundary, ::testing::ValuesIn(BoundaryModel::Registry::names()), registryParamName);

TEST(ContractBoundarySamples, EverySampleIsARegisteredModel) {
    expectEverySampleRegistered(samples, BoundaryModel::Registry::names(), kFile);
}

} // namespace
} // namespace sgf::test
