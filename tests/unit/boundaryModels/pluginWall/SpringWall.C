// A wall model registered from the test tree, to prove that a new wall type is one folder and
// one registration line: the cloud, the pair sums and the wall loads use it without knowing it.
//
// springWall: each wall particle within `range` of a soil particle pushes it along the wall
// normal with the acceleration k (range - d), d the soil particle's distance to the wall
// particle along that normal (a linear spring, nothing in the SPH sums).
//
// Usage
//     floor { type springWall; k 1e4; range 0.01; }
#include "cloud/SphCloud.H"
#include "submodels/boundaryModels/BoundaryModel.H"

#include <cmath>
#include <gtest/gtest.h>

namespace sgf::test {

class SpringWall : public BoundaryModel {
public:
    SpringWall(const Dictionary& d, const std::string& name, double)
        : BoundaryModel(d, name), k_(d.get<double>("k")), range_(d.get<double>("range")) {
        d.checkKeywords({"type", "k", "range", "removeAt"});
    }
    bool hasParticles() const override { return true; }
    bool pushes(const ContactCentre& a, const WallParticles& w, const int* j, const double*, int n,
                Vec3* out) const override {
        for (int q = 0; q < n; ++q) {
            const Vec3& nw = w.normal[j[q] - w.begin];
            const double d = dot(a.x - w.x[j[q]], nw);
            out[q] = (d < range_ ? k_ * (range_ - d) : 0.0) * nw;
        }
        return true;
    }

private:
    double k_, range_;
};

SGF_REGISTER(BoundaryModel, SpringWall, "springWall", "test: a linear spring along the wall normal")

namespace {

struct Scene {
    CloudGeometry geom;
    CloudData soil, walls;
};

/// One soil particle at height y0 above a line of 11 wall particles at y = 0 (normal +y).
Scene scene(double y0, double v0) {
    const double dx = 0.01;
    Scene s;
    s.geom.dim = 2;
    s.geom.spacing = dx;
    s.geom.materialNames = {"m"};
    s.geom.wallNames = {"floor"};
    s.soil.name = "soil";
    s.soil.positions = {{0, y0, 0}};
    s.soil.scalarFields = {{"mass", {0.1}}, {"rho", {1000}}};
    s.soil.labelFields = {{"material", {0}}, {"origId", {0}}};
    s.soil.vectorFields = {{"U", {{0, v0, 0}}}};
    s.walls.name = "walls";
    for (int k = -5; k <= 5; ++k) s.walls.positions.push_back({k * dx, 0, 0});
    const std::size_t nw = s.walls.positions.size();
    s.walls.labelFields = {{"wallId", std::vector<long>(nw, 0)}};
    s.walls.scalarFields = {{"mass", std::vector<double>(nw, 0.1)},
                            {"wallDistance", std::vector<double>(nw, 0.5 * dx)}};
    s.walls.vectorFields = {{"wallNormal", std::vector<Vec3>(nw, {0, 1, 0})}};
    return s;
}

const char* props = R"(
    kernel { type cubicSpline; } integrator { type leapFrog; } artificialViscosity { type none; }
    materials { m { type linearElastic; rho 1000; E 1e6; nu 0.3; } }
    gravity (0 -9.81 0);
    boundaries { floor { type springWall; k 1e4; range 0.01; } })";

} // namespace

TEST(PluginWall, ItsPushEntersTheRatesAndTheWallLoad) {
    // at y = 0.004 the wall particles within the kernel's reach (2 h = 0.024 m) push with
    // k (range - 0.004) each: 1e4 * 0.006 = 60 m/s^2, along +y
    Scene s = scene(0.004, 0.0);
    SphCloud cloud("soil", Dictionary::fromString(props), s.geom, s.soil, &s.walls);
    cloud.computeRates();
    const double reach2 = std::pow(2 * 1.2 * 0.01, 2);
    int within = 0;
    for (const Vec3& x : s.walls.positions) within += mag2(Vec3{0, 0.004, 0} - x) < reach2;
    ASSERT_GT(within, 0);
    const double expected = within * 1e4 * (0.01 - 0.004) - 9.81;
    EXPECT_NEAR(cloud.fields().dvdt[0].y, expected, 1e-9 * std::abs(expected));
    EXPECT_NEAR(cloud.fields().dvdt[0].x, 0.0, 1e-12); // the line is symmetric about x = 0
    // the wall takes the reaction: minus the mass times the pushes
    const SphCloud::WallLoad load = cloud.wallLoad(0, Vec3{});
    EXPECT_NEAR(load.force.y, -0.1 * (expected + 9.81), 1e-9 * std::abs(expected));
}

TEST(PluginWall, HoldsAParticleDroppedOnIt) {
    // dropped from 1 cm at rest: it falls, is caught by the springs and bounces (no dissipation)
    Scene s = scene(0.01, 0.0);
    SphCloud cloud("soil", Dictionary::fromString(props), s.geom, s.soil, &s.walls);
    double yMin = 1, t = 0;
    const double dt = 1e-5;
    for (int k = 0; k < 20000; ++k, t += dt) {
        for (const auto& removed : cloud.evolve(t, dt)) ADD_FAILURE() << "removed " << removed;
        yMin = std::min(yMin, cloud.fields().x[0].y);
    }
    EXPECT_GT(yMin, 0.0) << "fell through the wall";
    EXPECT_LT(yMin, 0.01) << "never reached the springs";
    EXPECT_GT(cloud.fields().x[0].y, yMin + 1e-4) << "did not come back up";
    EXPECT_NE(cloud.loopVariant().find("walls 1"), std::string::npos) << cloud.loopVariant();
}

} // namespace sgf::test
