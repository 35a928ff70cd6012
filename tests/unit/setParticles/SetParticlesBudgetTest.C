// setParticles counts the particles before it makes them: a mistyped spacing, a cell count
// beyond 32 bits or past maxParticles is an InputError naming the file, line, keyword, the
// count, the bytes and the limit (instead of filling the memory).
#include "SetParticlesTestUtil.H"

#include "caseSetup/CaseSetupDetail.H"

#include <climits>

using namespace sgf;
using namespace sgf::test::setParticles;

namespace {

std::string withSpacing(const std::string& text, const std::string& spacing) {
    std::string s = text;
    s.replace(s.find("particleSpacing 2;"), 18, "particleSpacing " + spacing + ";");
    return s;
}

/// column2D with the divisions of its block replaced by `divisions`.
std::string withDivisions(const std::string& divisions) {
    return column2D("", "blocks ( hex (0 1 2 3 4 5 6 7) column " + divisions + " );\n");
}

} // namespace

TEST(SetParticlesBudget, MistypedSpacingIsRefusedBeforeAnythingIsMade) {
    // 1e-9 mm: 2e11 x 1e11 lattice points; without the count this allocates until the memory is gone
    const std::string e = errorOf(withSpacing(column2D("", "blocks ( hex (0 1 2 3 4 5 6 7) column );\n"), "1e-9"));
    EXPECT_TRUE(
        mentions(e,
                 {"system/setParticlesDict:5:", "keyword 'blocks'", "2e+22 lattice points",
                  "200000000000 x 100000000000 cells of 1e-12 m", "bytes in setParticles", "the solver needs up to",
                  "more than the limit of", "memory of this machine", "'maxParticles N;'"}));
}

TEST(SetParticlesBudget, CellCountsBeyond32BitsAndBadCounts) {
    // a consistent block of 2^31 cells: more than the solver's 32-bit particle indices on any machine
    const std::string big = "dimension 2; particleSpacing 1;\n"
                            "vertices ( (0 0 0) (2147483648 0 0) (2147483648 1 0) (0 1 0)\n"
                            "           (0 0 1) (2147483648 0 1) (2147483648 1 1) (0 1 1) );\n"
                            "blocks ( hex (0 1 2 3 4 5 6 7) column (2147483648 1 1) );\n"
                            "materials { column sand; } density { sand 2650; }\n";
    EXPECT_TRUE(
        mentions(errorOf(big),
                 {"system/setParticlesDict:4:", "keyword 'blocks'", "2147483648 x 1 cells", "more than the limit of"}));
    EXPECT_TRUE(mentions(errorOf(withDivisions("(-5 50 1)")),
                         {"system/setParticlesDict:5:", "keyword 'blocks'", "divisions must be >= 1, found -5"}));
    EXPECT_TRUE(mentions(errorOf(withDivisions("(1e300 50 1)")),
                         {"system/setParticlesDict:5:", "keyword 'blocks'", "expected an integer", "'1e300'"}));
    EXPECT_TRUE(mentions(errorOf(withDivisions("(nan 50 1)")),
                         {"system/setParticlesDict:5:", "keyword 'blocks'", "expected an integer", "'nan'"}));
    EXPECT_TRUE(mentions(errorOf(withDivisions("(100000000000000000000 50 1)")),
                         {"system/setParticlesDict:5:", "keyword 'blocks'", "below 1e15"}));
    // a spacing so small that the edge has no finite number of spacings
    EXPECT_TRUE(mentions(errorOf(withSpacing(column2D("", "blocks ( hex (0 1 2 3 4 5 6 7) column );\n"), "1e-320")),
                         {"system/setParticlesDict:5:", "keyword 'blocks'"}));
}

TEST(SetParticlesBudget, MaxParticlesCountsLatticeWallsAndFilledRegions) {
    EXPECT_EQ(errorOf(column2D("maxParticles 5000;\n")), "");
    EXPECT_TRUE(mentions(errorOf(column2D("maxParticles 4999;\n")),
                         {"system/setParticlesDict:5:", "5000 lattice points", "limit of 4999 particles",
                          "maxParticles at system/setParticlesDict:8", "raise maxParticles"}));
    // a floor wall of 2 layers adds its particles to the 5000 of the lattice
    EXPECT_TRUE(
        mentions(errorOf(column2D("maxParticles 5000;\n"
                                  "walls { floor { type plane; point (0 0 0); normal (0 1 0); layers 2; } }\n")),
                 {"system/setParticlesDict:9:", "wall 'floor' would have about", "x 2 layers",
                  "with the 5000 particles counted before", "limit of 5000 particles"}));
    // a box of 10 x 10 cells filled at its own spacing: 100 more
    const std::string filled = "regions ( box { min (0 0 0); max (10 10 0); action wall w; spacing 1; } );\n";
    EXPECT_EQ(errorOf(column2D("maxParticles 5100;\n" + filled)), "");
    EXPECT_TRUE(mentions(
        errorOf(column2D("maxParticles 5099;\n" + filled)),
        {"system/setParticlesDict:9:", "keyword 'spacing'", "region 0 (box)", "100 cells", "limit of 5099 particles"}));
}

TEST(SetParticlesBudget, MaxParticlesMustBeACount) {
    for (const char* bad : {"0", "-1", "1e300", "3e9"})
        EXPECT_TRUE(mentions(errorOf(column2D("maxParticles " + std::string(bad) + ";\n")),
                             {"system/setParticlesDict:8:", "keyword 'maxParticles'", "from 1 to 2147483647"}))
            << bad;
}

TEST(SetParticlesBudget, DefaultLimitIsTheMachinesMemory) {
    const caseSetupDetail::ParticleBudget b = caseSetupDetail::particleBudget(Dictionary::fromString(""));
    EXPECT_GT(caseSetupDetail::machineMemoryBytes(), 0.0);
    EXPECT_GE(b.limit, 1.0);
    EXPECT_LE(b.limit, double(INT_MAX));
    // the memory at 500 bytes a particle, or 2^31 - 1 on a machine with more than a terabyte
    EXPECT_TRUE(b.limitText.find("memory of this machine") != std::string::npos ||
                (b.limit == INT_MAX && b.limitText.find("32-bit") != std::string::npos))
        << b.limitText;
}
