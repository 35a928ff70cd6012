// setParticles: polyMesh cells (-mesh) and the written case (files, overwrite policy).
#include "SetParticlesTestUtil.H"

#include "caseSetup/CaseSetupDetail.H"
#include "cloud/CaseState.H"
#include "io/FoamCloudIO.H"

#include <cmath>

using namespace sgf;
using namespace sgf::test::setParticles;

namespace {

std::string header(const std::string& cls, const std::string& obj) {
    return "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class " + cls +
        ";\n    location \"constant/polyMesh\";\n    object " + obj + ";\n}\n// * * //\n\n";
}

/// Unit cube split at x = 0.5 into two hex cells (zones left, right); z scaled by zScale.
void writeTwoCellMesh(const TempCase& c, double zScale) {
    std::string pts = "12\n(\n";
    const double xs[3] = {0, 0.5, 1};
    for (int z = 0; z < 2; ++z)
        for (int y = 0; y < 2; ++y)
            for (double x : xs)
                pts += "(" + std::to_string(x) + " " + std::to_string(double(y)) + " " + std::to_string(z * zScale) +
                    ")\n";
    pts += ")\n";
    c.write("constant/polyMesh/points", header("vectorField", "points") + pts);
    c.write("constant/polyMesh/faces",
            header("faceList", "faces") +
                "11\n(\n4(1 4 10 7)\n4(0 6 9 3)\n4(0 1 7 6)\n4(3 9 10 4)\n4(0 3 4 1)\n4(6 7 10 9)\n"
                "4(2 5 11 8)\n4(1 2 8 7)\n4(4 10 11 5)\n4(1 4 5 2)\n4(7 8 11 10)\n)\n");
    c.write("constant/polyMesh/owner", header("labelList", "owner") + "11\n(\n0\n0\n0\n0\n0\n0\n1\n1\n1\n1\n1\n)\n");
    c.write("constant/polyMesh/neighbour", header("labelList", "neighbour") + "1\n(\n1\n)\n");
    c.write("constant/polyMesh/cellZones",
            header("regIOobject", "cellZones") +
                "2\n(\nleft\n{\n    type cellZone;\ncellLabels      List<label> 1(0);\n}\n\n"
                "right\n{\n    type cellZone;\ncellLabels      List<label> \n1\n(\n1\n)\n;\n}\n)\n");
}

} // namespace

TEST(SetParticlesMesh, CellCentresVolumesAndZones) {
    TempCase c("mesh");
    writeTwoCellMesh(c, 1.0);
    const auto m = caseSetupDetail::readPolyMeshCells(c.path() / "constant" / "polyMesh");
    ASSERT_EQ(m.centre.size(), 2u);
    EXPECT_NEAR(m.volume[0], 0.5, 1e-12);
    EXPECT_NEAR(m.volume[1], 0.5, 1e-12);
    EXPECT_NEAR(m.centre[0].x, 0.25, 1e-12);
    EXPECT_NEAR(m.centre[1].x, 0.75, 1e-12);
    EXPECT_NEAR(m.centre[1].y, 0.5, 1e-12);
    EXPECT_NEAR(m.centre[1].z, 0.5, 1e-12);
    EXPECT_EQ(m.zoneNames, (std::vector<std::string>{"left", "right"}));
    EXPECT_EQ(m.zone, (std::vector<int>{0, 1}));
}

TEST(SetParticlesMesh, TetrahedronAndBoundingBoxMesh) {
    TempCase c("tet");
    c.write("constant/polyMesh/points", header("vectorField", "points") + "4((0 0 0) (1 0 0) (0 1 0) (0 0 1))\n");
    c.write("constant/polyMesh/faces", header("faceList", "faces") + "4(3(0 2 1) 3(0 1 3) 3(0 3 2) 3(1 2 3))\n");
    c.write("constant/polyMesh/owner", header("labelList", "owner") + "4{0}\n");
    c.write("constant/polyMesh/neighbour", header("labelList", "neighbour") + "0()\n");
    const auto m = caseSetupDetail::readPolyMeshCells(c.path() / "constant" / "polyMesh");
    ASSERT_EQ(m.volume.size(), 1u);
    EXPECT_NEAR(m.volume[0], 1.0 / 6.0, 1e-12);
    EXPECT_NEAR(m.centre[0].x, 0.25, 1e-12);
    EXPECT_NEAR(m.centre[0].z, 0.25, 1e-12);
    EXPECT_EQ(m.zone, std::vector<int>{-1});
    // the one-cell mesh the io library writes reads back as its box
    TempCase b("box");
    writeBoundingMesh(b.path(), Vec3(0, 0, 0), Vec3(2, 1, 3));
    const auto bm = caseSetupDetail::readPolyMeshCells(b.path() / "constant" / "polyMesh");
    EXPECT_NEAR(bm.volume[0], 6.0, 1e-12);
    EXPECT_NEAR(bm.centre[0].z, 1.5, 1e-12);
}

TEST(SetParticlesMesh, ParticlesFromCells) {
    TempCase c("meshParticles");
    writeTwoCellMesh(c, 0.1);
    const std::string dict = "dimension 2;\nmaterials { left sand; right clay; }\ndensity { sand 2000; clay 1000; }\n";
    const ParticleSetup s = build(dict, c.path(), true);
    ASSERT_EQ(s.soil.size(), 2u);
    EXPECT_EQ(s.materialNames, (std::vector<std::string>{"sand", "clay"}));
    EXPECT_NEAR(s.soil.mass[0], 2000 * 0.5, 1e-9); // area 0.5 m^2 x 1 m
    EXPECT_NEAR(s.soil.mass[1], 1000 * 0.5, 1e-9);
    EXPECT_EQ(s.soil.x[1].z, 0.0);
    EXPECT_NEAR(s.soil.x[1].x, 0.75, 1e-12);
    const std::string e = errorOf("dimension 2;\nmaterials { left sand; }\ndensity { sand 2000; }\n", c.path(), true);
    EXPECT_NE(e.find("zone 'right'"), std::string::npos) << e;
    EXPECT_NE(e.find("has no material"), std::string::npos) << e;
    TempCase none("noMesh");
    const std::string nm = errorOf(dict, none.path(), true);
    EXPECT_NE(nm.find("run blockMesh first"), std::string::npos) << nm;
}

TEST(SetParticlesCase, WritesTheStartFolder) {
    TempCase c("write");
    const ParticleSetup s =
        build(column2D("initialStress { type geostatic; gravity (0 -9.81 0); K0 0.5; }\n"
                       "walls { floor { type plane; point (0 0 0); normal (0 1 0); layers 3; } }\n"));
    const WriteReport r = writeParticleSetup(s, c.path(), {});
    EXPECT_EQ(r.timeName, "0");
    EXPECT_TRUE(r.wroteMesh);
    const CloudData soil = readFoamCloud(c.path() / "0", "soil");
    ASSERT_EQ(soil.size(), 5000u);
    ASSERT_NE(soil.findScalar("mass"), nullptr);
    ASSERT_NE(soil.findLabel("material"), nullptr);
    ASSERT_NE(soil.findLabel("origId"), nullptr);
    ASSERT_NE(soil.findScalar("rho"), nullptr);
    ASSERT_NE(soil.findSymmTensor("sigma"), nullptr);
    EXPECT_NEAR(soil.findSymmTensor("sigma")->at(0).yy, s.soil.sigma[0].yy, 1e-9);
    const CloudData walls = readFoamCloud(c.path() / "0", "walls");
    EXPECT_EQ(walls.size(), s.walls.size());
    ASSERT_NE(walls.findVector("wallNormal"), nullptr);
    ASSERT_NE(walls.findScalar("wallDistance"), nullptr);
    ASSERT_NE(walls.findLabel("wallId"), nullptr);
    const CloudGeometry g = readCloudGeometry(c.path() / "0", "soil");
    EXPECT_EQ(g.dim, 2);
    EXPECT_NEAR(g.spacing, 0.002, 1e-15);
    EXPECT_EQ(g.materialNames, std::vector<std::string>{"sand"});
    EXPECT_EQ(g.wallNames, std::vector<std::string>{"floor"});
    EXPECT_TRUE(fs::exists(c.path() / "constant" / "polyMesh" / "owner"));
    EXPECT_TRUE(fs::exists(c.path() / "case.foam"));
    EXPECT_TRUE(fs::exists(c.path() / "system" / "fvSchemes"));
}

TEST(SetParticlesCase, StartTimeFromControlDict) {
    TempCase c("startTime");
    c.write("system/controlDict", "startTime 0.5;\nendTime 1;\ndeltaT 1e-4;\nwriteInterval 0.1;\n");
    EXPECT_EQ(startTimeName(c.path()), "0.5");
    writeParticleSetup(build(column2D()), c.path(), {});
    EXPECT_TRUE(fs::exists(c.path() / "0.5" / "lagrangian" / "soil" / "positions"));
    EXPECT_FALSE(fs::exists(c.path() / "0"));
}

TEST(SetParticlesCase, NeverReplacesAStartFolderWithResults) {
    TempCase c("overwrite");
    const ParticleSetup s = build(column2D());
    writeParticleSetup(s, c.path(), {});
    writeParticleSetup(s, c.path(), {}); // no results yet: replaced quietly
    c.write("0/marker", "old");
    c.write("0.1/lagrangian/soil/positions", "results");
    try {
        writeParticleSetup(s, c.path(), {});
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("-overwrite"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("0.1"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::exists(c.path() / "0" / "marker"));
    WriteOptions dry;
    dry.dryRun = true;
    dry.overwrite = true;
    writeParticleSetup(s, c.path(), dry);
    EXPECT_TRUE(fs::exists(c.path() / "0" / "marker")) << "-dry-run wrote something";
    WriteOptions ow;
    ow.overwrite = true;
    writeParticleSetup(s, c.path(), ow);
    EXPECT_FALSE(fs::exists(c.path() / "0" / "marker"));
    EXPECT_TRUE(fs::exists(c.path() / "0.1" / "lagrangian" / "soil" / "positions")) << "results were destroyed";
}

TEST(SetParticlesCase, DryRunWritesNothing) {
    TempCase c("dry");
    WriteOptions dry;
    dry.dryRun = true;
    const WriteReport r = writeParticleSetup(build(column2D()), c.path(), dry);
    EXPECT_EQ(r.timeName, "0");
    EXPECT_FALSE(fs::exists(c.path() / "0"));
    EXPECT_FALSE(fs::exists(c.path() / "constant"));
    EXPECT_FALSE(fs::exists(c.path() / "case.foam"));
}
