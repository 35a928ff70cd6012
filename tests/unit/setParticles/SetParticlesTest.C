// setParticles: lattice, masses, initial stress and regions.
#include "SetParticlesTestUtil.H"

#include <algorithm>
#include <cmath>

using namespace sgf;
using namespace sgf::test::setParticles;

namespace {

double total(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s;
}

/// Index of the soil particle nearest to x.
std::size_t nearest(const ParticleSetup& s, const Vec3& x) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < s.soil.size(); ++i)
        if (mag(s.soil.x[i] - x) < mag(s.soil.x[best] - x)) best = i;
    return best;
}

} // namespace

TEST(SetParticlesLattice, CountAndMass2D) {
    const ParticleSetup s = build(column2D());
    EXPECT_EQ(s.dim, 2);
    EXPECT_NEAR(s.dx, 0.002, 1e-15);
    ASSERT_EQ(s.soil.size(), 100u * 50u);
    EXPECT_NEAR(total(s.soil.mass), 2650 * 0.2 * 0.1, 1e-9);
    for (std::size_t i = 0; i < s.soil.size(); ++i) {
        EXPECT_NEAR(s.soil.mass[i], 2650 * 0.002 * 0.002, 1e-12);
        EXPECT_EQ(s.soil.x[i].z, 0.0);
        EXPECT_EQ(s.soil.rho[i], 2650.0);
        EXPECT_EQ(s.soil.material[i], 0);
    }
    ASSERT_EQ(s.materialNames, std::vector<std::string>{"sand"}); // clay is not used: left out
    // cell centres: (i + 0.5) dx
    const std::size_t c = nearest(s, Vec3(0, 0, 0));
    EXPECT_NEAR(s.soil.x[c].x, 0.001, 1e-15);
    EXPECT_NEAR(s.soil.x[c].y, 0.001, 1e-15);
    EXPECT_EQ(s.geometry().materialNames.size(), 1u);
}

TEST(SetParticlesLattice, SpacingFromDivisions) {
    std::string text = column2D();
    text.erase(text.find("particleSpacing 2;"), std::string("particleSpacing 2;").size());
    const ParticleSetup s = build(text);
    EXPECT_NEAR(s.dx, 0.002, 1e-15);
    EXPECT_EQ(s.soil.size(), 5000u);
}

TEST(SetParticlesLattice, SpacingWithoutDivisions) {
    const ParticleSetup s = build(column2D("", "blocks ( hex (0 1 2 3 4 5 6 7) column );\n"));
    EXPECT_EQ(s.soil.size(), 5000u);
}

TEST(SetParticlesLattice, CountAndMass3D) {
    const ParticleSetup s =
        build("dimension 3;\n"
              "vertices ( (0 0 0) (1 0 0) (1 0.5 0) (0 0.5 0) (0 0 0.4) (1 0 0.4) (1 0.5 0.4) (0 0.5 0.4) );\n"
              "blocks ( hex (0 1 2 3 4 5 6 7) box (10 5 4) simpleGrading (1 1 1) );\n"
              "materials { box sand; } density { sand 2000; }\n");
    ASSERT_EQ(s.soil.size(), 200u);
    EXPECT_NEAR(s.dx, 0.1, 1e-15);
    EXPECT_NEAR(total(s.soil.mass), 2000 * 1 * 0.5 * 0.4, 1e-9);
    const std::size_t c = nearest(s, Vec3(1, 1, 1));
    EXPECT_NEAR(s.soil.x[c].z, 0.35, 1e-12);
}

TEST(SetParticlesLattice, SkewedBlockMassIsExact) {
    // a parallelogram: edges of 10 spacings in both directions
    const ParticleSetup s =
        build("dimension 2; particleSpacing 0.1;\n"
              "vertices ( (0 0 0) (1 0 0) (1.6 0.8 0) (0.6 0.8 0) (0 0 1) (1 0 1) (1.6 0.8 1) (0.6 0.8 1) );\n"
              "blocks ( hex (0 1 2 3 4 5 6 7) slope );\n"
              "materials { slope sand; } density { sand 1000; }\n");
    EXPECT_EQ(s.soil.size(), 100u);
    EXPECT_NEAR(total(s.soil.mass), 1000 * 0.8, 1e-9); // base 1 x height 0.8
}

TEST(SetParticlesLattice, TwoBlocksTwoZones) {
    const ParticleSetup s =
        build("dimension 2; convertToMeters 0.01;\n"
              "vertices ( (0 0 0) (4 0 0) (4 1 0) (0 1 0) (0 0 1) (4 0 1) (4 1 1) (0 1 1)\n"
              "           (4 2 0) (0 2 0) (4 2 1) (0 2 1) );\n"
              "blocks ( hex (0 1 2 3 4 5 6 7) lower (20 5 1) hex (3 2 8 9 7 6 10 11) upper (20 5 1) );\n"
              "materials { lower sand; upper clay; } density { sand 2000; clay 1500; }\n");
    ASSERT_EQ(s.soil.size(), 200u);
    EXPECT_EQ(s.zoneNames, (std::vector<std::string>{"lower", "upper"}));
    EXPECT_EQ(s.materialNames, (std::vector<std::string>{"sand", "clay"}));
    for (std::size_t i = 0; i < s.soil.size(); ++i) {
        const bool upper = s.soil.x[i].y > 0.01;
        EXPECT_EQ(s.soil.material[i], upper ? 1 : 0);
        EXPECT_EQ(s.soil.zone[i], upper ? 1 : 0);
    }
    EXPECT_NEAR(total(s.soil.mass), 2000 * 0.04 * 0.01 + 1500 * 0.04 * 0.01, 1e-12);
}

TEST(SetParticlesStress, GeostaticValueAtAParticle) {
    const ParticleSetup s =
        build(column2D("initialStress { type geostatic; gravity (0 -9.81 0); K0 0.5; surface 0.1; }\n"));
    const std::size_t b = nearest(s, Vec3(0.1, 0, 0)); // bottom row, y = 0.001
    ASSERT_NEAR(s.soil.x[b].y, 0.001, 1e-15);
    const double sv = -2650 * 9.81 * (0.1 - 0.001);
    const SymmTensor& t = s.soil.sigma[b];
    EXPECT_NEAR(t.yy, sv, 1e-9 * std::abs(sv));
    EXPECT_NEAR(t.xx, 0.5 * sv, 1e-9 * std::abs(sv));
    EXPECT_NEAR(t.zz, 0.5 * sv, 1e-9 * std::abs(sv));
    EXPECT_EQ(t.xy, 0.0);
    EXPECT_EQ(t.xz, 0.0);
    EXPECT_EQ(t.yz, 0.0);
    const std::size_t m = nearest(s, Vec3(0.05, 0.051, 0));
    EXPECT_NEAR(s.soil.sigma[m].yy, -2650 * 9.81 * (0.1 - 0.051), 1e-6);
}

TEST(SetParticlesStress, DefaultSurfaceIsTheTopOfEachColumn) {
    // a step: the right half is 40 mm lower (deleted), so its columns have their own top
    const ParticleSetup s = build(column2D("initialStress { type geostatic; gravity (0 -9.81 0); K0 0.4; }\n"
                                           "regions ( box { min (100 60 0); max (200 100 0); action delete; } );\n"));
    const std::size_t top = nearest(s, Vec3(0.01, 0.1, 0));
    EXPECT_NEAR(s.soil.sigma[top].yy, -2650 * 9.81 * 0.001, 1e-9);
    const std::size_t low = nearest(s, Vec3(0.15, 0.001, 0));
    EXPECT_NEAR(s.soil.sigma[low].yy, -2650 * 9.81 * (0.06 - 0.001), 1e-9);
    EXPECT_NEAR(s.soil.sigma[low].xx, 0.4 * s.soil.sigma[low].yy, 1e-9);
}

TEST(SetParticlesStress, LayersAddTheirWeights) {
    // clay (1800) above y = 50 mm, sand (2650) below; bottom particle carries both
    const ParticleSetup s =
        build(column2D("initialStress { type geostatic; gravity (0 -10 0); K0 1; }\n"
                       "regions ( box { min (0 50 0); max (200 100 0); action material clay; } );\n"));
    const std::size_t b = nearest(s, Vec3(0.1, 0, 0));
    EXPECT_NEAR(s.soil.sigma[b].yy, -10 * (1800 * 0.05 + 2650 * (0.05 - 0.001)), 1e-9);
    EXPECT_NEAR(s.soil.sigma[b].xx, s.soil.sigma[b].yy, 1e-12);
}

TEST(SetParticlesStress, ZeroByDefault) {
    const ParticleSetup s = build(column2D());
    for (const auto& t : s.soil.sigma) EXPECT_EQ(t.yy, 0.0);
    const ParticleSetup z = build(column2D("initialStress { type zero; }\n"));
    for (const auto& t : z.soil.sigma) EXPECT_EQ(t.xx, 0.0);
}

TEST(SetParticlesRegions, DeleteAndMaterial) {
    const ParticleSetup s =
        build(column2D("regions\n(\n"
                       "    box { min (150 50 0); max (200 100 0); action delete; }\n" // 25 x 25 particles
                       "    cylinder { p1 (50 50 0); p2 (50 50 1); radius 10; action material clay; }\n"
                       "    sphere { centre (100 20 0); radius 4; action setFields; fields { U (1 0 0); } }\n"
                       ");\n"));
    EXPECT_EQ(s.soil.size(), 5000u - 625u);
    EXPECT_EQ(s.materialNames, (std::vector<std::string>{"sand", "clay"}));
    long clay = 0, moving = 0;
    for (std::size_t i = 0; i < s.soil.size(); ++i) {
        const Vec3& x = s.soil.x[i];
        EXPECT_FALSE(x.x > 0.15 && x.y > 0.05) << "particle in the deleted box";
        const bool inCircle = std::hypot(x.x - 0.05, x.y - 0.05) <= 0.01;
        EXPECT_EQ(s.soil.material[i], inCircle ? 1 : 0);
        clay += inCircle;
        if (s.soil.material[i] == 1) { EXPECT_EQ(s.soil.rho[i], 1800.0); }
        if (s.soil.U[i].x == 1.0) ++moving;
    }
    EXPECT_GT(clay, 70);
    EXPECT_EQ(moving, 12); // particles within 4 mm of (100 20): lattice points at odd mm
}

TEST(SetParticlesRegions, PolygonHalfSpaceInvertAndDictForm) {
    const ParticleSetup a =
        build(column2D("regions ( polygon { points ((0 0) (200 0) (0 100)); action delete; invert yes; } );\n"));
    for (const auto& x : a.soil.x) EXPECT_LE(x.x / 0.2 + x.y / 0.1, 1.0) << "outside the triangle";
    EXPECT_GT(a.soil.size(), 2300u);
    EXPECT_LT(a.soil.size(), 2600u);
    const ParticleSetup b =
        build(column2D("regions { cut { type halfSpace; point (0 40 0); normal (0 1 0); action delete; } }\n"));
    EXPECT_EQ(b.soil.size(), 100u * 20u);
}

TEST(SetParticlesWalls, LayersAndWallDistance) {
    const ParticleSetup s = build(column2D(
        "walls { floor { type plane; point (0 0 0); normal (0 1 0); min (-10 -10 0); max (210 0 0); layers 3; } }\n"));
    ASSERT_EQ(s.wallNames, std::vector<std::string>{"floor"});
    // x in [-16, 216] mm on the soil lattice (odd mm): 116 columns, 3 layers
    ASSERT_EQ(s.walls.size(), 116u * 3u);
    std::vector<double> ds;
    for (std::size_t i = 0; i < s.walls.size(); ++i) {
        const Vec3& x = s.walls.x[i];
        EXPECT_NEAR(-x.y, s.walls.distance[i], 1e-12);
        EXPECT_EQ(s.walls.normal[i].y, 1.0);
        EXPECT_EQ(s.walls.wallId[i], 0);
        EXPECT_NEAR(s.walls.mass[i], 2650 * 0.002 * 0.002, 1e-12);
        const double k = std::fmod(std::abs(x.x) * 1000 + 1e-9, 2.0); // odd mm: on the soil lattice
        EXPECT_NEAR(k, 1.0, 1e-6);
        ds.push_back(s.walls.distance[i]);
    }
    std::sort(ds.begin(), ds.end());
    ds.erase(std::unique(ds.begin(), ds.end(), [](double a, double b) { return std::abs(a - b) < 1e-12; }), ds.end());
    ASSERT_EQ(ds.size(), 3u);
    EXPECT_NEAR(ds[0], 0.001, 1e-12);
    EXPECT_NEAR(ds[1], 0.003, 1e-12);
    EXPECT_NEAR(ds[2], 0.005, 1e-12);
}

TEST(SetParticlesWalls, NoCoincidentCornerParticles) {
    const ParticleSetup s = build(column2D(
        "walls {\n"
        "  floor { type plane; point (0 0 0); normal (0 1 0); min (0 0 0); max (200 0 0); layers 3; density 5000; }\n"
        "  left  { type plane; point (0 0 0); normal (1 0 0); min (0 0 0); max (0 100 0); layers 3; }\n"
        "  right { type plane; point (200 0 0); normal (-1 0 0); layers 2; }\n"
        "}\n"));
    const auto& x = s.walls.x;
    for (std::size_t i = 0; i < x.size(); ++i)
        for (std::size_t j = i + 1; j < x.size(); ++j)
            ASSERT_GT(mag(x[i] - x[j]), 0.5 * s.dx) << "wall particles " << i << " and " << j << " coincide";
    // the corner (-1, -1) mm belongs to the first wall (floor) and has its density
    bool found = false;
    for (std::size_t i = 0; i < x.size(); ++i)
        if (mag(x[i] - Vec3(-0.001, -0.001, 0)) < 1e-9) {
            found = true;
            EXPECT_EQ(s.walls.wallId[i], 0);
            EXPECT_NEAR(s.walls.mass[i], 5000 * 4e-6, 1e-12);
        }
    EXPECT_TRUE(found);
    // soil and wall particles never closer than dx/2 either
    for (const auto& w : x)
        for (const auto& p : s.soil.x) ASSERT_GE(mag(w - p), 0.5 * s.dx);
    long left = 0;
    for (int id : s.walls.wallId) left += id == 1;
    EXPECT_EQ(left, 3 * (50 + 3) + 0); // y from 1 to 105 mm (extended by 3 dx above; below: the floor's)
}

TEST(SetParticlesWalls, ThreeDimensionalFloor) {
    const ParticleSetup s =
        build("dimension 3;\n"
              "vertices ( (0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) (1 1 1) (0 1 1) );\n"
              "blocks ( hex (0 1 2 3 4 5 6 7) cube (10 10 10) );\n"
              "materials { cube sand; } density { sand 2000; }\n"
              "walls { floor { type plane; point (0 0 0); normal (0 0 1); min (0 0 0); max (1 1 0); layers 2; } }\n");
    EXPECT_EQ(s.walls.size(), 14u * 14u * 2u); // (10 + 2*2) per side
    for (std::size_t i = 0; i < s.walls.size(); ++i) {
        EXPECT_NEAR(-s.walls.x[i].z, s.walls.distance[i], 1e-12);
        EXPECT_NEAR(s.walls.mass[i], 2000 * 1e-3, 1e-12);
    }
}

TEST(SetParticlesRegions, LinearVelocityFieldAndWallsFromRegions) {
    // column2D: convertToMeters 0.001, 200 x 100 mm at 2 mm
    const ParticleSetup s = build(column2D(
        "regions\n(\n"
        "    box { min (-1 -1 -1); max (300 300 1); action setFields;\n"
        "          fields { U (0.5 0 0); gradU (0 0 0  2 0 0  0 0 0); origin (0 10 0); } }\n" // U_x = 0.5 + 2 (y - 0.01)
        "    box { min (0 0 0); max (10 100 0); action wall post; }\n" // 5 columns become a wall
        ");\n"));
    EXPECT_EQ(s.soil.size(), 5000u - 250u);
    for (std::size_t i = 0; i < s.soil.size(); ++i)
        EXPECT_NEAR(s.soil.U[i].x, 0.5 + 2.0 * (s.soil.x[i].y - 0.01), 1e-12);
    ASSERT_EQ(s.wallNames.back(), "post");
    long post = 0;
    for (std::size_t k = 0; k < s.walls.size(); ++k)
        if (s.wallNames[s.walls.wallId[k]] == "post") {
            ++post;
            EXPECT_LT(s.walls.x[k].x, 0.0100001);
            // the post's only face with soil beyond it is x = 10 mm (the others lie on the domain's edge)
            EXPECT_NEAR(s.walls.normal[k].x, 1.0, 1e-12);
            EXPECT_NEAR(s.walls.distance[k], 0.01 - s.walls.x[k].x, 1e-12);
        }
    EXPECT_EQ(post, 250);
    // a 2-D gradient with out-of-plane components is an error naming gradU
    EXPECT_NE(errorOf(column2D("regions ( box { min (0 0 0); max (9 9 0); action setFields;"
                               " fields { gradU (0 0 1  0 0 0  0 0 0); } } );\n"))
                  .find("gradU"),
              std::string::npos);
}

TEST(SetParticlesRegions, WallFilledAtItsOwnSpacing) {
    // column2D: convertToMeters 0.001, 200 x 100 mm at 2 mm. A 3 mm wide post of 0.5 mm particles
    // (thinner than two soil spacings) and a disc of 0.5 mm particles that overlaps it.
    const ParticleSetup s =
        build(column2D("regions\n(\n"
                       "    box { min (10 0 0); max (13 100 0); action wall post; spacing 0.5; }\n"
                       "    cylinder { p1 (50 50 -1); p2 (50 50 1); radius 5; action wall post; spacing 0.5; }\n"
                       ");\n"));
    // the soil's lattice points inside both are deleted: x = 11 and 13 (centres 1, 3, ...) in the
    // post (2 columns of 50), and the points within 5 mm of (50, 50): 16 of them
    EXPECT_EQ(s.soil.size(), 5000u - 100u - 16u);
    long post = 0, disc = 0;
    double mPost = 0, mDisc = 0, xMin = 1, xMax = 0;
    for (std::size_t k = 0; k < s.walls.size(); ++k) {
        if (s.wallNames[s.walls.wallId[k]] != "post") continue;
        const Vec3& x = s.walls.x[k];
        if (x.x < 0.02) {
            ++post;
            mPost += s.walls.mass[k];
            xMin = std::min(xMin, x.x);
            xMax = std::max(xMax, x.x);
        } else {
            ++disc;
            mDisc += s.walls.mass[k];
            EXPECT_LE(mag(x - Vec3{0.05, 0.05, 0}), 0.005 + 1e-12);
        }
    }
    // normals and distances of the filled walls: the post's nearer face, the disc's rim
    for (std::size_t k = 0; k < s.walls.size(); ++k) {
        const Vec3& x = s.walls.x[k];
        if (x.x < 0.02) {
            const bool left = x.x - 0.010 < 0.013 - x.x;
            EXPECT_NEAR(s.walls.normal[k].x, left ? -1.0 : 1.0, 1e-12);
            EXPECT_NEAR(s.walls.distance[k], left ? x.x - 0.010 : 0.013 - x.x, 1e-12);
        } else {
            const Vec3 r = x - Vec3{0.05, 0.05, 0};
            EXPECT_NEAR(s.walls.distance[k], 0.005 - mag(r), 1e-12);
            EXPECT_NEAR(dot(s.walls.normal[k], r), mag(r), 1e-12);
        }
    }
    // the box is filled exactly: 6 x 200 cells of 0.5 mm, its mass is its area times the density
    EXPECT_EQ(post, 1200);
    EXPECT_NEAR(xMin, 0.01025, 1e-12);
    EXPECT_NEAR(xMax, 0.01275, 1e-12);
    EXPECT_NEAR(mPost, 2650 * 0.003 * 0.1, 1e-9);
    // the disc's cells whose centres lie inside it: close to pi r^2 (within a ring of cells)
    EXPECT_NEAR(mDisc, 2650 * M_PI * 0.005 * 0.005, 2650 * 2 * M_PI * 0.005 * 0.00025);
    EXPECT_GT(disc, 300);
    // another shape, another action, an inverted box: errors naming spacing
    EXPECT_NE(errorOf(column2D("regions ( halfSpace { point (0 0 0); normal (1 0 0); action wall w; spacing 1; } );\n"))
                  .find("spacing"),
              std::string::npos);
    EXPECT_NE(errorOf(column2D("regions ( box { min (0 0 0); max (9 9 0); action delete; spacing 1; } );\n"))
                  .find("needs 'action wall"),
              std::string::npos);
    EXPECT_NE(
        errorOf(column2D("regions ( box { min (0 0 0); max (9 9 0); invert yes; action wall w; spacing 1; } );\n"))
            .find("inverted"),
        std::string::npos);
    EXPECT_NE(
        errorOf(column2D("regions ( box { min (0 0 0); max (9 9 0); action wall w; spacing 0; } );\n")).find("spacing"),
        std::string::npos);
    EXPECT_NE(errorOf(column2D("regions ( box { min (0 0 0); max (100 100 0); action wall w; spacing 1e-6; } );\n"))
                  .find("cuts its bounding box into 1e+16 cells"),
              std::string::npos);
}

TEST(SetParticlesRegions, WallNormalsOfAnInvertedBox) {
    // column2D: 200 x 100 mm at 2 mm; everything outside (10..190) x (10..90) mm becomes a frame
    // wall whose normals point back into the box, with the distance to its nearest face
    const ParticleSetup s =
        build(column2D("regions ( box { min (10 10 0); max (190 90 0); invert yes; action wall frame; } );\n"));
    long checked = 0;
    for (std::size_t k = 0; k < s.walls.size(); ++k) {
        const Vec3& x = s.walls.x[k];
        if (std::abs(x.y - 0.051) < 1e-9 && x.x < 0.01) { // left side, mid-height: x = 1 ... 9 mm
            EXPECT_NEAR(s.walls.normal[k].x, 1.0, 1e-12);
            EXPECT_NEAR(s.walls.distance[k], 0.01 - x.x, 1e-12);
            ++checked;
        }
        if (std::abs(x.x - 0.101) < 1e-9 && x.y > 0.09) { // top, mid-length: y = 91 ... 99 mm
            EXPECT_NEAR(s.walls.normal[k].y, -1.0, 1e-12);
            EXPECT_NEAR(s.walls.distance[k], x.y - 0.09, 1e-12);
            ++checked;
        }
    }
    EXPECT_EQ(checked, 10);
}
