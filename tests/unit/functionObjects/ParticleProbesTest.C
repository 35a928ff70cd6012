// particleProbes: each location follows the soil particle that started nearest it (the initial
// configuration x0, so that a restart follows the same particles); a location farther than
// maxDistance (default 3 particle spacings) from every soil particle is an error naming the file,
// line, probe, the distance and the nearest particle.
#include "LatticeCloud.H"
#include "Mentions.H"

#include "functionObjects/FunctionObject.H"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace sgf;
namespace fs = std::filesystem;

namespace {

/// The functions { } of a controlDict built on a 10 x 10 lattice of 0.01 m (centres 0.005 ... 0.095),
/// its particles carried by `carried` from where they started; returns the InputError's message, ""
/// when it builds (its files go below a temp folder).
std::string build(const std::string& functions, const Vec3& carried = Vec3{}) {
    const test::Lattice lat = test::lattice2D(10, 10, 0.01, 1000, [](const Vec3&) { return Vec3{}; });
    SphCloud cloud = test::elasticCloud(lat, "");
    for (std::size_t i = 0; i < cloud.fields().nSoil; ++i) cloud.fields().x[i] += carried; // as a restart finds it
    const fs::path dir = fs::temp_directory_path() / ("sgf-particleProbes-" + std::to_string(::getpid()));
    const Dictionary d = Dictionary::fromString("functions\n{\n" + functions + "}\n", "system/controlDict");
    std::string msg;
    try {
        FunctionObjectList list(d.findDict("functions"), FunctionObjectContext{dir, "0", &cloud});
    } catch (const InputError& e) { msg = e.what(); }
    std::error_code ec;
    fs::remove_all(dir, ec);
    return msg;
}

} // namespace

TEST(ParticleProbes, LocationsNearTheSoil) {
    // inside, on the surface, and 2.5 spacings above it (z does not count in 2-D)
    EXPECT_EQ(
        build(
            "    tip { type particleProbes; fields (U); probeLocations ((0.05 0.05 0) (0.1 0.1 0) (0.05 0.12 1)); }\n"),
        "");
}

TEST(ParticleProbes, LocationFarFromTheSoilIsAnError) {
    // the second location, on its own line, is 5 m above the lattice
    EXPECT_TRUE(test::mentions(
        build("    tip\n    {\n        type particleProbes; fields (U);\n"
              "        probeLocations ((0.05 0.05 0)\n                        (0.05 5 0));\n    }\n"),
        {"system/controlDict:7: keyword 'probeLocations' in 'functions/tip'", "probe 1 at (0.05 5 0)",
         "is 4.905 m from the nearest soil particle (origId 94, which started at (0.045 0.095 0))",
         "farther than maxDistance 0.03 m (3 particle spacings of 0.01 m; the default)", "larger maxDistance"}));
    // maxDistance moves the limit
    EXPECT_EQ(build("    tip { type particleProbes; fields (U); probeLocations ((0.05 5 0)); maxDistance 10; }\n"), "");
    EXPECT_TRUE(test::mentions(
        build("    tip { type particleProbes; fields (U); probeLocations ((0.05 0.05 0)); maxDistance 0; }\n"),
        {"keyword 'maxDistance' in 'functions/tip'", "positive"}));
}

TEST(ParticleProbes, LocationsAreInTheInitialConfiguration) {
    // the soil carried 2 m along x (a shaken box at a restart): a location on the lattice as it was
    // still finds its particle, and one where the soil is now is 2 m from where anything started
    const Vec3 carried(2, 0, 0);
    EXPECT_EQ(build("    tip { type particleProbes; fields (U); probeLocations ((0.05 0.05 0)); }\n", carried), "");
    EXPECT_TRUE(test::mentions(
        build("    tip { type particleProbes; fields (U); probeLocations ((2.05 0.045 0)); }\n", carried),
        {"probe 0 at (2.05 0.045 0)", "is 1.955 m from the nearest soil particle",
         "which started at (0.095 0.045 0)"}));
}
