// probeHistories: a probe farther than maxDistance from every particle is an error naming the
// file, line, probe, the distance and the nearest particle (a particle probe at the first selected
// time; a point probe over all selected times, since the soil may reach it later).
#include "Mentions.H"
#include "ProbeHistoriesTestUtil.H"

#include <cmath>

using namespace sgf;
using namespace sgf::probeTest;

namespace {

const Vec3 V{0.3, -0.2, 0.0};

/// Ten particles 0.01 m apart on the x axis, moving with V.
CloudData line(double t) {
    CloudData c = soilCloud(10);
    auto& U = field(c.vectorFields, "U");
    for (std::size_t i = 0; i < 10; ++i) {
        c.positions[i] = Vec3{0.01 * i, 0, 0} + t * V;
        U[i] = V;
    }
    return c;
}

} // namespace

TEST(ProbeHistoriesDistance, ParticleProbeFarFromTheSoil) {
    TempCase c("farParticle");
    writeCase(c.path(), {0, 0.5}, line, Format::ascii);
    const std::string e = errorOf([&] {
        run(c.path(),
            "fields (U);\nprobes\n{\n    near { type particle; location (0.05 0.01 0); }\n"
            "    far { type particle; location (1000 0 0); }\n}\n");
    });
    EXPECT_TRUE(test::mentions(
        e,
        {"system/probeHistoriesDict:5: keyword 'location' in 'probes/far'",
         "particle probe 'far' at (1000 0 0) is 999.91 m from the nearest particle of cloud soil at time 0",
         "(origId 9 at (0.09 0 0))", "farther than maxDistance 0.03 m (3 particle spacings of 0.01 m",
         "larger maxDistance"}));
    // maxDistance of the probe, or of the dictionary, moves the limit either way
    const auto r = run(c.path(), "fields (U); probes { far { type particle; location (0.2 0 0); maxDistance 0.2; } }");
    EXPECT_EQ(r.followedIds[0], 9);
    EXPECT_TRUE(
        test::mentions(errorOf([&] {
                           run(c.path(),
                               "fields (U); maxDistance 0.001;\n"
                               "probes { a { type particle; location (0.005 0.004 0); } }");
                       }),
                       {"probeHistoriesDict:2: keyword 'location' in 'probes/a'", "farther than maxDistance 0.001 m"}));
    EXPECT_TRUE(test::mentions(errorOf([&] { run(c.path(), "fields (U); maxDistance -1; probeLocations ((0 0 0));"); }),
                               {"probeHistoriesDict:1: keyword 'maxDistance'", "expected a positive number"}));
}

TEST(ProbeHistoriesDistance, PointProbeThatNoParticleReaches) {
    TempCase c("farPoint");
    writeCase(c.path(), {0, 0.5}, line, Format::ascii);
    // the second location of the list, on its own line, is 5 m off
    const std::string e =
        errorOf([&] { run(c.path(), "fields (U);\nprobeLocations ((0.05 0 0)\n    (0.05 5 0));\n"); });
    EXPECT_TRUE(
        test::mentions(e,
                       {"system/probeHistoriesDict:3: keyword 'probeLocations'", "point probe 'probe1' at (0.05 5 0)",
                        "is 5 m outside the domain", "farther than maxDistance 0.03 m",
                        "farther from every particle of cloud soil at every selected time",
                        "the nearest came 5 m (origId 5 at (0.05 0 0), time 0)", "read nan throughout"}));
    // a point the soil reaches later (particle 5 is at (0.2 -0.1) at t = 0.5): nan, then values
    const auto r = run(c.path(), "fields (U); probes { p { type point; location (0.2 -0.1 0); } }");
    EXPECT_TRUE(std::isnan(historyOf(r, "U").values[0][0][0]));
    EXPECT_NEAR(historyOf(r, "U").values[1][0][0], V.x, 1e-12);
    EXPECT_TRUE(r.warnings.empty());
    // only the first time selected: the soil never comes near
    EXPECT_TRUE(test::mentions(
        errorOf([&] { run(c.path(), "fields (U); probes { p { type point; location (0.2 -0.1 0); } }", "0"); }),
        {"keyword 'location' in 'probes/p'", "the nearest came", "time 0)"}));
}
