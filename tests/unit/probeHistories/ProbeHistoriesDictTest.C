// Unit tests of postProcessing/ProbeHistories: dictionary syntax and errors,
// derived fields, the file layout; and the case writer of the CLI test.
#include "ProbeHistoriesTestUtil.H"

#include <cmath>
#include <cstdlib>

using namespace sgf;
using namespace sgf::probeTest;

namespace {

/// Three particles at x = 0, 0.01, 0.02 with U = (1 2 0) (kept in place, so that a
/// point probe keeps seeing them); stress varies with the particle.
CloudData trio(double t) {
    CloudData c = soilCloud(3);
    auto& U = field(c.vectorFields, "U");
    auto& D = field(c.vectorFields, "displacement");
    auto& S = field(c.symmTensorFields, "sigma");
    auto& E = field(c.scalarFields, "epsilonP");
    for (std::size_t i = 0; i < 3; ++i) {
        const Vec3 u{1, 2, 0};
        c.positions[i] = Vec3{0.01 * i, 0, 0};
        U[i] = u;
        D[i] = t * u;
        S[i] = SymmTensor{-100.0 * (i + 1), 30, 0, -200.0 * (i + 1), 0, -300.0 * (i + 1)};
        E[i] = 0.001 * i + t;
    }
    return c;
}

void trioCase(const fs::path& dir, Format f = Format::ascii) { writeCase(dir, {0, 0.1, 0.2}, trio, f); }

} // namespace

TEST(ProbeHistoriesDict, DerivedPQAndComponents) {
    TempCase c("derived");
    trioCase(c.path());
    const auto r = run(c.path(),
                       "fields (p q sigma_xy sigma_zz U_mag sigma);\n"
                       "probes { b { type particle; location (0.011 0 0); } }\n");
    EXPECT_EQ(r.followedIds[0], 1);
    // particle 1: sigma = (-200 30 0 -400 0 -600)
    EXPECT_DOUBLE_EQ(historyOf(r, "p").values[0][0][0], 400.0);
    const double ddev = 200.0 * 200 + 0 + 200.0 * 200 + 2 * 30.0 * 30;
    EXPECT_DOUBLE_EQ(historyOf(r, "q").values[0][0][0], std::sqrt(1.5 * ddev));
    EXPECT_EQ(historyOf(r, "sigma_xy").values[2][0][0], 30.0);
    EXPECT_EQ(historyOf(r, "sigma_zz").values[1][0][0], -600.0);
    EXPECT_DOUBLE_EQ(historyOf(r, "U_mag").values[1][0][0], std::sqrt(5.0));
    EXPECT_EQ(historyOf(r, "sigma").nComponents, 6);
    EXPECT_EQ(historyOf(r, "sigma").values[0][0][3], -400.0);
}

TEST(ProbeHistoriesDict, ProbeLocationsShortcut) {
    TempCase c("shortcut");
    trioCase(c.path(), Format::binary);
    const auto part = run(c.path(), "fields (epsilonP); probeLocations ((0.019 0 0) (0 0 0)); mode particle;");
    ASSERT_EQ(part.probes.size(), 2u);
    EXPECT_EQ(part.probes[0].name, "probe0");
    EXPECT_EQ(part.followedIds, (std::vector<long>{2, 0}));
    EXPECT_DOUBLE_EQ(historyOf(part, "epsilonP").values[2][0][0], 0.202);
    const auto pts = run(c.path(), "fields (U); probeLocations ((0.01 0 0));"); // mode point by default
    EXPECT_EQ(pts.probes[0].type, ProbeSpec::Type::point);
    EXPECT_DOUBLE_EQ(historyOf(pts, "U").values[0][0][1], 2.0);
}

TEST(ProbeHistoriesDict, ErrorsNameFileLineAndKeyword) {
    TempCase c("errors");
    trioCase(c.path());
    const std::string file = (c.path() / "system" / "probeHistoriesDict").string();

    std::string e = errorOf([&] { run(c.path(), "cloud soil;\nfields (U bogus);\nprobeLocations ((0 0 0));\n"); });
    EXPECT_NE(e.find(file + ":2: keyword 'fields'"), std::string::npos) << e;
    EXPECT_NE(e.find("unknown field 'bogus'"), std::string::npos) << e;
    EXPECT_NE(e.find("displacement"), std::string::npos) << e; // lists the fields of the first time
    EXPECT_NE(e.find("epsilonP"), std::string::npos) << e;
    EXPECT_NE(e.find("at time 0"), std::string::npos) << e;

    e = errorOf([&] { run(c.path(), "fields (sigma_qq);\nprobeLocations ((0 0 0));\n"); });
    EXPECT_NE(e.find("unknown field 'sigma_qq'"), std::string::npos) << e;

    e = errorOf([&] {
        run(c.path(),
            "fields (U);\nprobes\n{\n    a { type particle; location (0 0 0); }\n"
            "    b { type sensor; location (0 0 0); }\n}\n");
    });
    EXPECT_NE(e.find(file + ":5: keyword 'type'"), std::string::npos) << e;
    EXPECT_NE(e.find("'sensor'"), std::string::npos) << e;
    EXPECT_NE(e.find("particle"), std::string::npos) << e;

    e = errorOf([&] { run(c.path(), "fields (U);\nprobes { a { type point; locaton (0 0 0); } }\n"); });
    EXPECT_NE(e.find(file + ":2: unknown keyword 'locaton'"), std::string::npos) << e;
    EXPECT_NE(e.find("did you mean 'location'"), std::string::npos) << e;

    e = errorOf([&] { run(c.path(), "fields (U);\n"); });
    EXPECT_NE(e.find("no probes"), std::string::npos) << e;

    e = errorOf([&] { run(c.path(), "fields (U);\nprobes { a { type particle; } }\n"); });
    EXPECT_NE(e.find(file + ":2"), std::string::npos) << e;
    EXPECT_NE(e.find("origId"), std::string::npos) << e;

    e = errorOf([&] {
        run(c.path(), "fields (U);\nprobes { a { type point; location (0 0 0); } }\nprobeLocations ((0 0 0));\n");
    });
    EXPECT_NE(e.find(file + ":3: keyword 'probeLocations'"), std::string::npos) << e;

    e = errorOf([&] { run(c.path(), "fields (U U);\nprobeLocations ((0 0 0));\n"); });
    EXPECT_NE(e.find("listed twice"), std::string::npos) << e;

    e = errorOf([&] { run(c.path(), "fields (U);\nprobeLocations ((0 0 0));\ncloud sand;\n"); });
    EXPECT_NE(e.find("no written times of cloud 'sand'"), std::string::npos) << e;

    e = errorOf([&] { run(c.path(), "fields (U);\nprobeLocations ((0 0 0));\nkernel {type quintic;}\n"); });
    EXPECT_NE(e.find(file + ":3: keyword 'type'"), std::string::npos) << e;
    EXPECT_NE(e.find("cubicSpline"), std::string::npos) << e;
}

TEST(ProbeHistoriesDict, PointProbeNeedsSpacing) {
    TempCase c("spacing");
    trioCase(c.path());
    for (const char* t : {"0", "0.1", "0.2"}) fs::remove_all(c / t / "uniform");
    const std::string e = errorOf([&] { run(c.path(), "fields (U);\nprobeLocations ((0 0 0));\n"); });
    EXPECT_NE(e.find("particleSpacing"), std::string::npos) << e;
    const auto r = run(c.path(), "fields (U);\nprobeLocations ((0 0 0));\nparticleSpacing 0.01;\n");
    EXPECT_DOUBLE_EQ(historyOf(r, "U").values[0][0][0], 1.0);
}

TEST(ProbeHistoriesFormat, OpenFoamProbesLayout) {
    TempCase c("layout");
    trioCase(c.path());
    const auto r = run(c.path(),
                       "fields (U epsilonP sigma);\nprobes\n{\n"
                       "    crest { type particle; location (0.0201 0.001 0); }\n"
                       "    toe { type point; location (0.01 0 0); }\n}\n");
    const auto U = lines(readText(r.outputDir / "U"));
    ASSERT_EQ(U.size(), 2u + 2u + 3u);
    EXPECT_EQ(U[0].rfind("# Probe 0 (0.0201 0.001 0)  # crest: particle origId 2 at (0.02 0 0) at time 0", 0), 0u)
        << U[0];
    EXPECT_EQ(U[1].rfind("# Probe 1 (0.01 0 0)  # toe: point", 0), 0u) << U[1];
    EXPECT_EQ(U[2], "#       Probe             0             1");
    EXPECT_EQ(U[3], "#        Time");
    EXPECT_EQ(U[4], "            0       (1 2 0)       (1 2 0)");
    EXPECT_EQ(U[5], "          0.1       (1 2 0)       (1 2 0)");
    const auto E = lines(readText(r.outputDir / "epsilonP"));
    EXPECT_EQ(E[6], "          0.2         0.202         0.201");
    const auto S = lines(readText(r.outputDir / "sigma"));
    EXPECT_EQ(S[4].substr(0, 13), "            0");
    EXPECT_NE(S[4].find(" (-300 30 0 -600 0 -900)"), std::string::npos) << S[4];

    // precision from system/controlDict
    writeText(c / "system" / "controlDict", "writePrecision 3;\n");
    const auto r3 = run(c.path(), "fields (epsilonP); probes { a { type particle; location (0.01 0 0); } }");
    EXPECT_EQ(lines(readText(r3.outputDir / "epsilonP"))[1], "#    Probe          0");
    EXPECT_EQ(lines(readText(r3.outputDir / "epsilonP")).back(), "       0.2      0.201");
    // and the dictionary's writePrecision wins
    const auto r9 = run(c.path(), "fields (epsilonP); writePrecision 9; probeLocations ((0 0 0)); mode particle;");
    EXPECT_EQ(lines(readText(r9.outputDir / "epsilonP"))[1], "#          Probe                0");
}

// Not a test of its own: writes the case of tests/regression/probeHistoriesCli.sh
// into $PROBE_CASE_DIR (skipped when unset).
TEST(ProbeHistoriesWriteCase, CliCase) {
    const char* dir = std::getenv("PROBE_CASE_DIR");
    if (!dir || !*dir) GTEST_SKIP() << "PROBE_CASE_DIR not set";
    const fs::path d(dir);
    fs::create_directories(d / "system");
    writeCase(d, {0, 0.1, 0.2, 0.3, 0.4}, trio, Format::binary);
    writeText(d / "system" / "controlDict", "application sphGeoFoam;\nwriteFormat binary;\nwritePrecision 6;\n");
    writeText(d / "system" / "probeHistoriesDict", R"(// probeHistories test case
fields (U displacement displacement_x sigma_xy p acceleration epsilonP);
cloud  soil;
probes
{
    crest { type particle; location (0.0201 0 0); }
    toe   { type point; location (0.01 0 0); }
    away  { type point; location (0.02 0.027 0); }  // beyond the support, within maxDistance: nan
}
)");
    writeText(d / "system" / "badFieldDict", "fields (U nothing);\nprobeLocations ((0 0 0));\n");
    writeText(d / "system" / "badTypeDict", "fields (U);\nprobes\n{\n    a { type sensor; location (0 0 0); }\n}\n");
    writeText(d / "system" / "farDict", "fields (U);\nprobes\n{\n    far { type particle; location (1000 0 0); }\n}\n");
}
