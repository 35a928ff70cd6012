// The cell-linked list gives exactly the brute-force candidate lists, in 2-D and 3-D.
#include "particles/NeighbourList.H"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

using namespace sgf;

namespace {
std::vector<Vec3> randomCloud(int n, int dim, unsigned seed) {
    std::mt19937 g(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Vec3> x(n);
    for (auto& p : x) p = {u(g), u(g) * 0.5, dim == 3 ? u(g) * 0.7 : 0.0};
    return x;
}
} // namespace

TEST(NeighbourSearch, EqualsBruteForce) {
    for (int dim : {2, 3}) {
        const auto x = randomCloud(dim == 2 ? 3000 : 4000, dim, 42 + dim);
        const std::size_t nCentres = x.size() - 300; // the rest act as walls/images
        NeighbourList cell, brute;
        cell.build(x, nCentres, 0.04, 0.01, dim);
        brute.buildBruteForce(x, nCentres, 0.04, 0.01);
        ASSERT_EQ(cell.offsets(), brute.offsets()) << dim << "-D";
        ASSERT_EQ(cell.candidates(), brute.candidates()) << dim << "-D";
        EXPECT_GT(cell.candidates().size(), nCentres); // not trivially empty
    }
}

TEST(NeighbourSearch, RebuildOnlyAfterHalfSkin) {
    auto x = randomCloud(500, 2, 7);
    NeighbourList nl;
    EXPECT_TRUE(nl.needsRebuild(x, x.size()));
    nl.build(x, x.size(), 0.05, 0.02, 2);
    EXPECT_FALSE(nl.needsRebuild(x, x.size()));
    x[10].x += 0.0099; // less than skin/2
    EXPECT_FALSE(nl.needsRebuild(x, x.size()));
    x[10].x += 0.0002; // now beyond skin/2
    EXPECT_TRUE(nl.needsRebuild(x, x.size()));
}

TEST(NeighbourSearch, AnUnstableRunGivesAClearErrorNotAHugeGrid) {
    // a particle thrown 1e9 supports away (or to NaN) by a run gone unstable
    for (double far : {1e9, std::nan("")}) {
        std::vector<sgf::Vec3> x = {{0, 0, 0}, {0.01, 0, 0}, {far, 0.02, 0}};
        sgf::NeighbourList nl;
        try {
            nl.build(x, x.size(), 0.05, 0.02, 2);
            FAIL() << "no error";
        } catch (const std::runtime_error& e) {
            const std::string w = e.what();
            EXPECT_NE(w.find("unstable"), std::string::npos) << w;
            EXPECT_NE(w.find("deltaT"), std::string::npos) << w;
        }
    }
}
