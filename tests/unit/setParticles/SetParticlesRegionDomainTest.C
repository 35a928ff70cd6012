// setParticles regions against the domain (the bounding box of the blocks): a region entirely
// outside it is an error naming the file, line, region and both boxes; one that meets it but
// selects no particle is a warning in the notes, naming the region and its line.
#include "SetParticlesTestUtil.H"

using namespace sgf;
using namespace sgf::test::setParticles;

namespace {

/// column2D (0..200 x 0..100 mm at 2 mm) with one region on line 10.
std::string oneRegion(const std::string& region) { return column2D("regions\n(\n    " + region + "\n);\n"); }

std::string warningOf(const ParticleSetup& s) {
    for (const auto& n : s.notes)
        if (n.rfind("Warning: region", 0) == 0) return n;
    return "";
}

} // namespace

TEST(SetParticlesRegionDomain, ARegionOutsideTheBlocksIsAnError) {
    EXPECT_TRUE(mentions(errorOf(oneRegion("box { min (300 0 0); max (400 100 0); action delete; }")),
                         {"system/setParticlesDict:10:", "keyword 'regions'", "region 0 (box) (action delete)",
                          "lies entirely outside the domain", "its box (0.3 0 0) (0.4 0.1 0)",
                          "the bounding box of the blocks (0 0 0) (0.2 0.1 0)", "(in x)", "convertToMeters"}));
    EXPECT_TRUE(mentions(errorOf(oneRegion("sphere { centre (-50 50 0); radius 10; action material clay; }")),
                         {"system/setParticlesDict:10:", "region 0 (sphere) (action material clay)",
                          "its bounding box (-0.06 0.04 0) (-0.04 0.06 0)"}));
    EXPECT_TRUE(mentions(errorOf(oneRegion("cylinder { p1 (50 150 0); p2 (50 150 1); radius 5; action delete; }")),
                         {"system/setParticlesDict:10:", "region 0 (cylinder)", "(in y)"}));
    EXPECT_TRUE(mentions(errorOf(oneRegion("polygon { points ((300 0) (400 0) (300 50)); action delete; }")),
                         {"system/setParticlesDict:10:", "region 0 (polygon)", "(0.3 0 0) (0.4 0.05 0)"}));
    EXPECT_TRUE(
        mentions(errorOf(oneRegion("halfSpace { point (0 200 0); normal (0 1 0); action delete; }")),
                 {"system/setParticlesDict:10:", "region 0 (halfSpace)", "misses the bounding box of the blocks",
                  "its nearest corner (0 0.1 0) is 0.1 m behind the plane"}));
    // the dictionary form names the region by its key
    EXPECT_TRUE(mentions(
        errorOf(column2D("regions\n{\n    far { type box; min (300 0 0); max (400 100 0); action delete; }\n}\n")),
        {"system/setParticlesDict:10:", "region far (box)"}));
}

TEST(SetParticlesRegionDomain, WhatMayLieOutside) {
    // 2-D: only x and y count
    EXPECT_EQ(errorOf(oneRegion("box { min (0 0 5); max (10 10 6); action material clay; }")), "");
    // an inverted region outside the blocks acts on every particle
    EXPECT_EQ(errorOf(oneRegion("box { min (300 0 0); max (400 100 0); invert yes; action material clay; }")), "");
    // a wall filled at its own spacing makes its own particles: a lid above the soil
    const ParticleSetup s = build(oneRegion("box { min (0 110 0); max (10 120 0); action wall lid; spacing 2; }"));
    EXPECT_EQ(s.walls.size(), 25u);
    EXPECT_EQ(warningOf(s), "");
}

TEST(SetParticlesRegionDomain, ARegionThatSelectsNothingIsAWarning) {
    // the lattice points lie at odd millimetres: none in [0.2, 0.8] x [0.2, 0.8]
    const ParticleSetup a = build(oneRegion("box { min (0.2 0.2 0); max (0.8 0.8 0); action delete; }"));
    EXPECT_EQ(a.soil.size(), 5000u);
    EXPECT_TRUE(mentions(warningOf(a),
                         {"Warning: region 0 (box) delete (system/setParticlesDict:10) selects no particle",
                          "no lattice point that the regions before it left lies inside it"}));
    // touching the blocks' face from outside meets the domain: a warning, not an error
    const ParticleSetup b = build(oneRegion("box { min (200 0 0); max (300 100 0); action delete; }"));
    EXPECT_TRUE(mentions(warningOf(b), {"region 0 (box) delete (system/setParticlesDict:10) selects no particle"}));
    // a region whose particles an earlier one deleted
    const ParticleSetup c = build(column2D("regions\n(\n"
                                           "    box { min (0 0 0); max (20 20 0); action delete; }\n"
                                           "    box { min (0 0 0); max (10 10 0); action material clay; }\n);\n"));
    EXPECT_TRUE(
        mentions(warningOf(c), {"region 1 (box) material clay (system/setParticlesDict:11) selects no particle"}));
    // regions that select particles are counted as before
    const ParticleSetup d = build(oneRegion("box { min (0 0 0); max (10 10 0); action material clay; }"));
    EXPECT_EQ(warningOf(d), "");
    EXPECT_NE(std::find(d.notes.begin(), d.notes.end(), "region 0 (box) material clay: 25 particles"), d.notes.end());
}
