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
    EXPECT_DOUBLE_EQ(q->soilInputAcceleration(s, 0.0).x, 0.0);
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
    EXPECT_NEAR(q->soilInputAcceleration(s, 1.5).x, 100 * 2 * vi / 0.1, 1e-9);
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
