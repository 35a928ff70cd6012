// setParticles: every bad input is an InputError naming the file, line and keyword.
#include "SetParticlesTestUtil.H"

using namespace sgf;
using namespace sgf::test::setParticles;

namespace {

const std::string kVerts2 =
    "vertices ( (0 0 0) (200 0 0) (200 100 0) (0 100 0) (0 0 1) (200 0 1) (200 100 1) (0 100 1) );\n";

} // namespace

TEST(SetParticlesErrors, OverlappingBlocksNameBoth) {
    const std::string e = errorOf("convertToMeters 0.001; dimension 2; particleSpacing 2;\n" + kVerts2 +
                                  "blocks\n(\n    hex (0 1 2 3 4 5 6 7) a (100 50 1)\n"
                                  "    hex (0 1 2 3 4 5 6 7) b (100 50 1)\n);\n"
                                  "materials { a sand; b sand; } density { sand 2650; }\n");
    EXPECT_TRUE(
        mentions(e, {"system/setParticlesDict:6:", "keyword 'blocks'", "blocks 0", "and 1", "line 5", "overlap"}));
}

TEST(SetParticlesErrors, InvertedBlockNamesIndexAndVertexOrder) {
    const std::string e = errorOf("convertToMeters 0.001; dimension 2; particleSpacing 2;\n" + kVerts2 +
                                  "blocks ( hex (0 3 2 1 4 7 6 5) column (50 100 1) );\n"
                                  "materials { column sand; } density { sand 2650; }\n");
    EXPECT_TRUE(mentions(e,
                         {"system/setParticlesDict:3:", "keyword 'blocks'", "block 0", "inverted", "0 3 2 1 4 7 6 5",
                          "counter-clockwise"}));
    const std::string e3 = errorOf("dimension 3;\n"
                                   "vertices ( (0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 1) (1 0 1) (1 1 1) (0 1 1) );\n"
                                   "blocks ( hex (4 5 6 7 0 1 2 3) cube (2 2 2) );\n"
                                   "materials { cube sand; } density { sand 2650; }\n");
    EXPECT_TRUE(mentions(e3, {"system/setParticlesDict:3:", "block 0", "inverted", "volume is negative"}));
}

TEST(SetParticlesErrors, ZoneWithoutMaterial) {
    const std::string e = errorOf("convertToMeters 0.001; dimension 2; particleSpacing 2;\n" + kVerts2 +
                                  "blocks ( hex (0 1 2 3 4 5 6 7) column (100 50 1) );\n"
                                  "materials { }\ndensity { sand 2650; }\n");
    EXPECT_TRUE(mentions(
        e,
        {"system/setParticlesDict:4:", "materials", "zone 'column'", "has no material", "system/setParticlesDict:3"}));
    const std::string typo = errorOf(column2D().replace(column2D().find("column sand"), 11, "colum sand"));
    EXPECT_TRUE(mentions(typo, {"system/setParticlesDict:6:", "keyword 'colum'", "did you mean 'column'"}));
}

TEST(SetParticlesErrors, NoParticlesLeft) {
    const std::string e = errorOf(column2D("regions ( box { min (-1 -1 0); max (300 300 0); action delete; } );\n"));
    EXPECT_TRUE(mentions(e, {"system/setParticlesDict:8:", "keyword 'regions'", "no soil particles are left"}));
}

TEST(SetParticlesErrors, UnknownRegionTypeListsValid) {
    const std::string e = errorOf(column2D("regions\n(\n    boxx { min (0 0 0); max (1 1 0); action delete; }\n);\n"));
    EXPECT_TRUE(mentions(e,
                         {"system/setParticlesDict:10:", "keyword 'regions'", "unknown region type 'boxx'",
                          "did you mean 'box'", "box, cylinder, sphere, polygon, halfSpace"}));
}

TEST(SetParticlesErrors, UnknownActionListsValid) {
    const std::string e = errorOf(column2D("regions ( sphere { centre (0 0 0); radius 5;\n action remove; } );\n"));
    EXPECT_TRUE(mentions(e,
                         {"system/setParticlesDict:9:", "keyword 'action'", "unknown action 'remove'",
                          "delete, material <name>, setFields"}));
    const std::string m = errorOf(column2D("regions ( sphere { centre (0 0 0); radius 5; action material; } );\n"));
    EXPECT_TRUE(mentions(m, {"system/setParticlesDict:8:", "keyword 'action'", "material <name>"}));
    const std::string k =
        errorOf(column2D("regions ( sphere { centre (0 0 0); radius 5; radiuss 2; action delete; } );\n"));
    EXPECT_TRUE(mentions(k, {"system/setParticlesDict:8:", "unknown keyword 'radiuss'", "regions/sphere"}));
}

TEST(SetParticlesErrors, WrongListLengths) {
    const std::string hex7 = errorOf(column2D("", "blocks ( hex (0 1 2 3 4 5 6) column (100 50 1) );\n"));
    EXPECT_TRUE(mentions(
        hex7, {"system/setParticlesDict:5:", "keyword 'blocks'", "wrong list length", "8 vertex labels, found 7"}));
    const std::string div2 = errorOf(column2D("", "blocks ( hex (0 1 2 3 4 5 6 7) column (100 50) );\n"));
    EXPECT_TRUE(mentions(div2, {"system/setParticlesDict:5:", "keyword 'blocks'", "wrong list length", "(nx ny nz)"}));
    std::string v = column2D();
    v.replace(v.find("vertices ("), 10, "vertices 7(");
    const std::string verts = errorOf(v);
    EXPECT_TRUE(mentions(verts, {"system/setParticlesDict:4:", "keyword 'vertices'", "wrong list length"}));
    const std::string poly =
        errorOf(column2D("regions ( polygon { points ((0 0) (1 0 0 0) (0 1)); action delete; } );\n"));
    EXPECT_TRUE(mentions(poly, {"system/setParticlesDict:8:", "keyword 'points'", "wrong list length"}));
    const std::string vec = errorOf(column2D("regions ( box { min (0 0); max (1 1 0); action delete; } );\n"));
    EXPECT_TRUE(mentions(vec, {"system/setParticlesDict:8:", "keyword 'min'", "3 numbers"}));
}

TEST(SetParticlesErrors, SpacingMustBeUniform) {
    std::string text = column2D("", "blocks ( hex (0 1 2 3 4 5 6 7) column (100 40 1) );\n");
    text.erase(text.find("particleSpacing 2;"), 18);
    const std::string e = errorOf(text);
    EXPECT_TRUE(mentions(e, {"system/setParticlesDict:5:", "keyword 'blocks'", "block 0", "one spacing"}));
    const std::string g =
        errorOf(column2D("", "blocks ( hex (0 1 2 3 4 5 6 7) column (100 50 1) simpleGrading (2 1 1) );\n"));
    EXPECT_TRUE(mentions(g, {"system/setParticlesDict:5:", "only simpleGrading (1 1 1)"}));
    const std::string m = errorOf(column2D("", "blocks ( hex (0 1 2 3 4 5 6 7) column (100 50 1) );\n")
                                      .replace(column2D().find("particleSpacing 2;"), 18, "particleSpacing 3;"));
    EXPECT_TRUE(mentions(m, {"keyword 'blocks'", "particle spacing is 0.003"}));
    const std::string nz = errorOf(column2D("", "blocks ( hex (0 1 2 3 4 5 6 7) column (100 50 2) );\n"));
    EXPECT_TRUE(mentions(nz, {"keyword 'blocks'", "in 2-D the divisions in z must be 1"}));
}

TEST(SetParticlesErrors, BadValues) {
    EXPECT_TRUE(mentions(errorOf(column2D() + "dimension 4;\n"), {"duplicate keyword 'dimension'"}));
    std::string d4 = column2D();
    d4.replace(d4.find("dimension 2"), 11, "dimension 4");
    EXPECT_TRUE(mentions(errorOf(d4), {"system/setParticlesDict:2:", "keyword 'dimension'", "2 (plane strain"}));
    EXPECT_TRUE(
        mentions(errorOf(column2D("walls { floor { type plane; point (0 0 0); normal (0 -1 0); layers 2; } }\n")),
                 {"system/setParticlesDict:8:", "keyword 'normal'", "wall 'floor'", "point into the soil"}));
    EXPECT_TRUE(mentions(errorOf(column2D("walls { floor { type plain; point (0 0 0); normal (0 1 0); } }\n")),
                         {"system/setParticlesDict:8:", "keyword 'type'", "'plain'", "plane"}));
    EXPECT_TRUE(
        mentions(errorOf(column2D("initialStress { type geostatic; gravity (0 -9.81 0); K0 0.5; surface 0.05; }\n")),
                 {"system/setParticlesDict:8:", "keyword 'surface'", "below the highest particle"}));
    std::string noDens = column2D();
    noDens.replace(noDens.find("density { sand 2650; clay 1800; }"), 33, "density { clay 1800; }");
    EXPECT_TRUE(mentions(errorOf(noDens), {"system/setParticlesDict:7:", "no density for material 'sand'"}));
    EXPECT_TRUE(mentions(errorOf(column2D("regions ( box { min (0 0 0); max (1 1 0); action material silt; } );\n")),
                         {"no density for material 'silt'"}));
    EXPECT_TRUE(mentions(errorOf(column2D("", "blocks ( hex (0 1 2 3 4 5 6 9) column (100 50 1) );\n")),
                         {"system/setParticlesDict:5:", "vertex label 9 is out of range"}));
    std::string unzoned = column2D("", "blocks ( hex (0 1 2 3 4 5 6 7) (100 50 1) );\n");
    unzoned.replace(unzoned.find("materials { column sand; }"), 26, "materials { }");
    EXPECT_TRUE(mentions(errorOf(unzoned), {"system/setParticlesDict:6:", "in no zone", "defaultMaterial"}));
    EXPECT_EQ(errorOf(unzoned + "defaultMaterial sand;\n"), "");
}
