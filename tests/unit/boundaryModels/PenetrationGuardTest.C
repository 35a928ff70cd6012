// PenetrationGuard: a soil particle inside a plane wall's layer is reflected to the soil side
// and loses its velocity into the wall; particles outside, or beside the wall, are untouched.
#include "cloud/walls/PenetrationGuard.H"

#include <gtest/gtest.h>

using namespace sgf;

namespace {
// a floor y < 0: three layers of wall particles at y = -dx/2, -3dx/2, -5dx/2 over x in [0, 1]
struct Floor {
    std::vector<Vec3> x, n;
    std::vector<double> d;
    std::vector<int> id;
    Floor(double dx, bool bent = false) {
        x.push_back({0.5, 0.5, 0});
        id.push_back(-1); // one soil particle first
        for (int l = 0; l < 3; ++l)
            for (int i = 0; i <= 10; ++i) {
                x.push_back({0.1 * i, -(l + 0.5) * dx, 0});
                n.push_back(bent && i == 10 ? Vec3{0.6, 0.8, 0} : Vec3{0, 1, 0});
                d.push_back((l + 0.5) * dx);
                id.push_back(0);
            }
    }
};
} // namespace

TEST(PenetrationGuard, ReflectsAParticleInsideTheWallAndStopsItsNormalVelocity) {
    Floor fl(0.01);
    PenetrationGuard g;
    g.build(fl.x, 1, fl.n, fl.d, fl.id, 1, {0});
    ASSERT_EQ(g.planes().size(), 1u);
    Vec3 x{0.3, -0.004, 0}, v{1.0, -2.0, 0};
    EXPECT_TRUE(g.apply(x, v));
    EXPECT_NEAR(x.y, 0.004, 1e-15); // mirrored to the soil side
    EXPECT_NEAR(x.x, 0.3, 1e-15);
    EXPECT_DOUBLE_EQ(v.y, 0.0); // no velocity into the wall
    EXPECT_DOUBLE_EQ(v.x, 1.0); // the tangential part is the wall model's business
}

TEST(PenetrationGuard, LeavesParticlesInFrontOfOrBesideTheWallAlone) {
    Floor fl(0.01);
    PenetrationGuard g;
    g.build(fl.x, 1, fl.n, fl.d, fl.id, 1, {0});
    Vec3 x{0.3, 0.001, 0}, v{0, -1, 0};
    EXPECT_FALSE(g.apply(x, v)); // in front: the ghosts act
    EXPECT_DOUBLE_EQ(v.y, -1.0);
    Vec3 xb{1.2, -0.004, 0}; // beyond the wall's end: not this wall's business
    EXPECT_FALSE(g.apply(xb, v));
    Vec3 xd{0.3, -0.2, 0}; // far below the layers (went around): left alone
    EXPECT_FALSE(g.apply(xd, v));
}

TEST(PenetrationGuard, SkipsRemovedAndNonPlanarWalls) {
    Floor fl(0.01);
    PenetrationGuard removed;
    removed.build(fl.x, 1, fl.n, fl.d, fl.id, 1, {1});
    EXPECT_TRUE(removed.planes().empty());
    Floor bent(0.01, true);
    PenetrationGuard g;
    g.build(bent.x, 1, bent.n, bent.d, bent.id, 1, {0});
    EXPECT_TRUE(g.planes().empty());
}
