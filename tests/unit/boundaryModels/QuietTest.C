// The quiet boundary's dashpots (docs/theory.md §8.5): a = -(cp v_n n + cs v_t) / (layers dx),
// the incoming wave's part -(dashpots of 2 v_i), the reach of `layers` rows, and its checks.
#include "core/dictionary/Dictionary.H"
#include "core/error/Error.H"
#include "submodels/boundaryModels/BoundaryModel.H"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

using namespace sgf;

namespace {
std::unique_ptr<BoundaryModel> quiet(const std::string& body, double dx = 0.1) {
    return BoundaryModel::New(Dictionary::fromString(body, "quietDict"), "q", dx);
}
} // namespace

TEST(Quiet, DashpotsNormalAndTangential) {
    const auto q = quiet("type quiet; point (0 -1 0); normal (0 2 0);");
    ASSERT_TRUE(q->loadsSoil());
    EXPECT_FALSE(q->hasParticles());
    SoilParticle s;
    s.v = {0.3, -0.2, 0};
    s.cp = 2000, s.cs = 1000;
    const Vec3 a = q->soilAcceleration(s, 0.0);
    EXPECT_NEAR(a.y, -2000 * -0.2 / 0.1, 1e-9); // normal: cp v_n / dx
    EXPECT_NEAR(a.x, -1000 * 0.3 / 0.1, 1e-9); // tangential: cs v_t / dx
    EXPECT_DOUBLE_EQ(q->soilInputPower(s, 0.0), 0.0); // all it does is absorb
    EXPECT_NEAR(q->soilDistance({0, -0.95, 0}), 0.05, 1e-12);
    EXPECT_NEAR(q->soilReach(), 0.1, 1e-15);
}

TEST(Quiet, GivenSpeedsAndLayers) {
    const auto q = quiet("type quiet; point (0 0 0); normal (-1 0 0); cp 500; cs 300; layers 2;");
    SoilParticle s;
    s.v = {1, 1, 0};
    s.cp = 9999, s.cs = 9999; // the given speeds win
    const Vec3 a = q->soilAcceleration(s, 0.0);
    EXPECT_NEAR(a.x, -500 / 0.2, 1e-9);
    EXPECT_NEAR(a.y, -300 / 0.2, 1e-9);
    EXPECT_NEAR(q->soilReach(), 0.2, 1e-15);
}

TEST(Quiet, IncomingWaveEntersThroughTheDashpots) {
    const auto dir = std::filesystem::temp_directory_path() / ("sgf-quiet-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "step.txt") << "0 0.1\n1 0.1\n2 0.1\n"; // a = 0.1 g: v_i = 0.981 t
    const auto q = quiet("type quiet; point (0 0 0); normal (0 1 0); cp 200; cs 100; incoming { type record; file \"" +
                         (dir / "step.txt").string() + "\"; direction (1 0 0); units g; }");
    SoilParticle s; // at rest: the traction is rho cs 2 v_i, forward
    const double vi = 0.1 * 9.80665 * 1.5;
    EXPECT_NEAR(q->soilAcceleration(s, 1.5).x, 100 * 2 * vi / 0.1, 1e-9);
    s.v = {0.5, 0, 0}; // the wave's input: -D(2 v_i) . v
    EXPECT_NEAR(q->soilInputPower(s, 1.5), 100 * 2 * vi / 0.1 * 0.5, 1e-9);
    s.v = {};
    s.v = {2 * vi, 0, 0}; // moving with twice the incident wave (a free surface's motion): no traction
    EXPECT_NEAR(q->soilAcceleration(s, 1.5).x, 0.0, 1e-9);
    std::filesystem::remove_all(dir);
}

TEST(Quiet, ChecksItsSettings) {
    EXPECT_THROW(quiet("type quiet; point (0 0 0); normal (0 0 0);"), InputError);
    EXPECT_THROW(quiet("type quiet; point (0 0 0); normal (0 1 0); cp 100;"), InputError); // cs missing
    EXPECT_THROW(quiet("type quiet; point (0 0 0); normal (0 1 0); layers 0;"), InputError);
    EXPECT_THROW(quiet("type quiet; point (0 0 0); normal (0 1 0); damping 3;"), InputError);
    const auto q = quiet("type quiet; point (0 0 0); normal (0 1 0);");
    const Dictionary d = Dictionary::fromString("type quiet;", "quietDict");
    const std::vector<Vec3> behind = {{0, -0.05, 0}, {0, 0.05, 0}};
    EXPECT_THROW(q->checkSoil(behind, 2, 0.3, d), InputError); // soil behind the plane
    const std::vector<Vec3> far = {{0, 0.5, 0}};
    EXPECT_THROW(q->checkSoil(far, 1, 0.3, d), InputError); // nothing within reach
    const std::vector<Vec3> ok = {{0, 0.05, 0}, {0, 0.15, 0}};
    EXPECT_NO_THROW(q->checkSoil(ok, 2, 0.3, d));
}

TEST(Quiet, MovingFrameDampsOnlyTheMotionRelativeToIt) {
    // a frame at 0.2 m/s: a particle riding with it feels nothing; the frame's push counts as input
    const auto q = quiet("type quiet; point (0 0 0); normal (1 0 0); cp 200; cs 100; velocity (0.2 0 0);");
    EXPECT_TRUE(q->loadsByStartPosition());
    SoilParticle s;
    s.v = {0.2, 0, 0};
    EXPECT_NEAR(q->soilAcceleration(s, 3.0).x, 0.0, 1e-12);
    s.v = {0.2, 0.05, 0}; // sliding along it: the shear dashpot on the relative 0.05 m/s
    EXPECT_NEAR(q->soilAcceleration(s, 3.0).y, -100 * 0.05 / 0.1, 1e-9);
    // the frame's work D(u) . v_w, and the dashpots absorb D(u) . u: the two add up to a . v
    s.v = {0.1, 0, 0};
    const double a = q->soilAcceleration(s, 3.0).x;
    EXPECT_NEAR(a, 200 * 0.1 / 0.1, 1e-9);
    EXPECT_NEAR(q->soilInputPower(s, 3.0), a * 0.2, 1e-9);
    EXPECT_NEAR(a * s.v.x - q->soilInputPower(s, 3.0), -200 * 0.1 * 0.1 / 0.1, 1e-9); // absorbed
    EXPECT_FALSE(quiet("type quiet; point (0 0 0); normal (1 0 0);")->loadsByStartPosition());
    EXPECT_THROW(
        quiet("type quiet; point (0 0 0); normal (1 0 0); rotation { origin (0 0 0); axis (0 0 1); omega 1; }"),
        InputError);
}

TEST(Quiet, FreeFieldCarriesTheGeostaticStress) {
    // a side wall of level ground, surface at 0.35 m, K0 0.8: on the rows of one particle (dx 0.01) the
    // traction K0 rho g depth per unit height, pushing into the soil; the sum over a column of rows is
    // the wall's static thrust K0 rho g H^2 / 2
    const double dx = 0.01, H = 0.35, rho = 1390, g = 9.81, K0 = 0.8;
    const auto q = quiet("type quiet; point (1 0 0); normal (-1 0 0); freeField { gravity (0 -9.81 0); K0 0.8; "
                         "surface 0.35; }",
                         dx);
    SoilParticle s;
    double thrust = 0;
    for (int k = 0; k < 35; ++k) {
        s.x0 = {1 - 0.5 * dx, (k + 0.5) * dx, 0};
        const Vec3 a = q->soilAcceleration(s, 0.0);
        EXPECT_NEAR(a.x, -K0 * g * (H - s.x0.y) / dx, 1e-9);
        EXPECT_NEAR(a.y, 0.0, 1e-12);
        s.v = {0.01, 0.02, 0};
        EXPECT_DOUBLE_EQ(q->soilInputPower(s, 0.0), dot(q->soilAcceleration(s, 0.0), s.v)); // a load: all input
        s.v = {};
        thrust += rho * dx * dx * a.x; // m a, per unit thickness
    }
    EXPECT_NEAR(thrust, -K0 * rho * g * H * H / 2, 1e-9 * rho * g * H * H);
    s.x0 = {0.995, 0.4, 0}; // above the surface: nothing
    EXPECT_DOUBLE_EQ(q->soilAcceleration(s, 0.0).x, 0.0);
    // a floor: the vertical stress itself
    const auto floor = quiet("type quiet; point (0 0 0); normal (0 1 0); freeField { gravity (0 -9.81 0); K0 0.5; "
                             "surface 0.35; }",
                             dx);
    s.x0 = {0, 0.005, 0};
    EXPECT_NEAR(floor->soilAcceleration(s, 0.0).y, g * 0.345 / dx, 1e-9);
    EXPECT_THROW(quiet("type quiet; point (0 0 0); normal (1 0 0); freeField { gravity (0 0 0); K0 1; surface 1; }"),
                 InputError);
    EXPECT_THROW(quiet("type quiet; point (0 0 0); normal (1 0 0); freeField { gravity (0 -9.81 0); surface 1; }"),
                 InputError); // K0 missing
}
