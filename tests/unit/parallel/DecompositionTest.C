// Unit tests of the decomposition methods (src/parallel/decomposition): balanced cuts, each method's
// shares, owners from the cuts alone, the partition written and read back, and the errors.
#include "parallel/decomposition/DecompositionMethod.H"

#include "core/error/Error.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace sgf;

namespace {

std::vector<Vec3> randomPoints(std::size_t n, bool flat) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<Vec3> p(n);
    for (auto& x : p) x = Vec3(2 * u(rng), u(rng), flat ? 0.0 : 0.5 * u(rng));
    return p;
}

std::vector<Vec3> lattice(int nx, int ny) {
    std::vector<Vec3> p;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) p.push_back(Vec3(0.01 * (i + 0.5), 0.01 * (j + 0.5), 0));
    return p;
}

Dictionary dict(const std::string& text) { return Dictionary::fromString(text, "decomposeParDict"); }

} // namespace

TEST(Decomposition, BalancedCutsSplitDistinctValuesExactly) {
    std::vector<double> c;
    for (int i = 0; i < 10; ++i) c.push_back(9 - i); // unsorted on purpose
    const auto cuts = balancedCuts(c, {3, 3, 4});
    ASSERT_EQ(cuts.size(), 2u);
    EXPECT_DOUBLE_EQ(cuts[0], 2.5);
    EXPECT_DOUBLE_EQ(cuts[1], 5.5);
}

TEST(Decomposition, BalancedCutsNeverSplitEqualCoordinates) {
    // rows of 4 equal values: a target inside a row goes to the nearer row boundary (ties: lower)
    std::vector<double> c;
    for (int r = 0; r < 5; ++r)
        for (int k = 0; k < 4; ++k) c.push_back(r);
    EXPECT_DOUBLE_EQ(balancedCuts(c, {9, 11})[0], 1.5); // 9 -> 8 (nearer than 12)
    EXPECT_DOUBLE_EQ(balancedCuts(c, {10, 10})[0], 1.5); // 10: 8 and 12 equally near -> 8
    EXPECT_DOUBLE_EQ(balancedCuts(c, {11, 9})[0], 2.5); // 11 -> 12
    // no gap at all: the cut lies above every point (the upper part is empty)
    const auto none = balancedCuts(std::vector<double>(6, 1.0), {3, 3});
    EXPECT_GT(none[0], 1.0);
}

TEST(Decomposition, RecursiveBisectionBalancesAnyCount) {
    const auto p = randomPoints(1000, false);
    for (int n = 1; n <= 7; ++n) {
        const auto d = decompose(dict("numberOfSubdomains " + std::to_string(n) + "; method recursiveBisection;"), p);
        const auto [lo, hi] = std::minmax_element(d.counts.begin(), d.counts.end());
        EXPECT_LE(*hi - *lo, 2u) << n << " subdomains"; // distinct coordinates: within rounding of each level
        EXPECT_EQ(d.partition.owners(p), d.owner);
    }
}

TEST(Decomposition, SimpleAndHierarchicalGiveEqualShares) {
    const auto p = randomPoints(1200, false);
    const auto s = decompose(dict("numberOfSubdomains 6; method simple; simpleCoeffs { n (3 2 1); delta 0.001; }"), p);
    // simple cuts each direction on all points: the boxes' counts vary, but each x slab is a third
    std::size_t slab0 = s.counts[0] + s.counts[3];
    EXPECT_EQ(slab0, 400u);
    const auto h = decompose(dict("numberOfSubdomains 6; method hierarchical; hierarchicalCoeffs { n (3 2 1); }"), p);
    for (std::size_t c : h.counts) EXPECT_EQ(c, 200u);
    // processor of part (i, j, k) is i + nx (j + ny k): part (0, 1) holds larger y than part (0, 0)
    double y0 = 0, y3 = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (h.owner[i] == 0) y0 = std::max(y0, p[i].y);
        if (h.owner[i] == 3) y3 = std::max(y3, p[i].y);
    }
    EXPECT_GT(y3, y0);
    const auto zy =
        decompose(dict("numberOfSubdomains 4; method hierarchical; hierarchicalCoeffs { n (1 2 2); order zyx; }"), p);
    for (std::size_t c : zy.counts) EXPECT_EQ(c, 300u);
}

TEST(Decomposition, LatticeLinesAreNeverCut) {
    // a 40 x 20 lattice into 3: rows are never split, so shares differ by up to a row (20 or 40)
    const auto p = lattice(40, 20);
    const auto d = decompose(dict("numberOfSubdomains 3; method recursiveBisection;"), p);
    std::size_t total = 0;
    for (std::size_t c : d.counts) {
        EXPECT_NEAR(double(c), 800.0 / 3, 20.0);
        total += c;
    }
    EXPECT_EQ(total, 800u);
    // every cut lies between lattice lines, none on one
    int cuts = 0;
    for (const auto& node : d.partition.nodes)
        for (double cut : node.cuts) {
            ++cuts;
            for (const Vec3& x : p) ASSERT_GT(std::abs(x[node.axis] - cut), 0.004);
        }
    EXPECT_EQ(cuts, 2);
}

TEST(Decomposition, PartitionTextRoundTripsExactly) {
    const auto p = randomPoints(500, true);
    for (const char* m : {"method recursiveBisection;", "method simple; simpleCoeffs { n (2 2 1); }",
                          "method hierarchical; coeffs { n (2 2 1); order yxz; }"}) {
        const auto d = decompose(dict(std::string("numberOfSubdomains 4; ") + m), p);
        const Dictionary back = Dictionary::fromString(d.partition.toDictionaryText(), "decomposition");
        const Partition q = Partition::fromDictionary(back.subDict("partition"), 4);
        EXPECT_EQ(q.owners(p), d.owner) << m;
        EXPECT_EQ(q.toDictionaryText(), d.partition.toDictionaryText()) << m;
    }
}

TEST(Decomposition, ErrorsNameTheKeyword) {
    const auto p = randomPoints(100, true);
    auto message = [&](const std::string& text) {
        try {
            decompose(dict(text), p);
        } catch (const InputError& e) { return std::string(e.what()); }
        return std::string("no error");
    };
    EXPECT_NE(message("numberOfSubdomains 2; method simple; simpleCoeffs { n (1 1 2); }").find("without particles"),
              std::string::npos); // 2-D: all z equal
    EXPECT_NE(message("numberOfSubdomains 4; method simple; simpleCoeffs { n (2 1 1); }").find("makes 2 subdomains"),
              std::string::npos);
    EXPECT_NE(message("numberOfSubdomains 2; method scotch;").find("Valid decomposition method types"),
              std::string::npos);
    EXPECT_NE(message("numberOfSubdomains 0; method simple;").find("at least 1"), std::string::npos);
    EXPECT_NE(message("numberOfSubdomains 2; method recursiveBisection; nSubdomains 2;").find("unknown keyword"),
              std::string::npos);
    EXPECT_NE(message("numberOfSubdomains 2; method hierarchical; hierarchicalCoeffs { n (2 1 1); order xxy; }")
                  .find("order"),
              std::string::npos);
    EXPECT_EQ(message("numberOfSubdomains 2; method recursiveBisection; scotchCoeffs { } simpleCoeffs { n (2 1 1); }"),
              "no error"); // other methods' coefficients are OpenFOAM's usual company
    EXPECT_NE(message("numberOfSubdomains 2; method recursiveBisection; maxImbalance 0;").find("positive"),
              std::string::npos);
    EXPECT_NE(message("numberOfSubdomains 200; method recursiveBisection;").find("without particles"),
              std::string::npos); // more subdomains than particles
}

TEST(Decomposition, MalformedPartitionIsAnError) {
    auto read = [](const std::string& text, int n) {
        try {
            Partition::fromDictionary(Dictionary::fromString(text, "decomposition"), n);
        } catch (const InputError& e) { return std::string(e.what()); }
        return std::string("no error");
    };
    EXPECT_EQ(read("nodes 3; node0 { axis 0; cuts (0.5); children (1 2); } node1 { domain 0; } node2 { domain 1; }", 2),
              "no error");
    EXPECT_NE(read("nodes 3; node0 { axis 0; cuts (0.5); children (1 1); } node1 { domain 0; } node2 { domain 1; }", 2)
                  .find("not a tree"),
              std::string::npos);
    EXPECT_NE(read("nodes 3; node0 { axis 0; cuts (0.5); children (1 2); } node1 { domain 0; } node2 { domain 0; }", 2)
                  .find("domain 0 has 2 leaves"),
              std::string::npos);
    EXPECT_NE(
        read("nodes 2; node0 { axis 0; cuts (0.5 0.2); children (1 1 1); } node1 { domain 0; }", 1).find("ascending"),
        std::string::npos);
    EXPECT_NE(read("nodes 2; node0 { axis 3; cuts (); children (1); } node1 { domain 0; }", 1).find("axis"),
              std::string::npos);
}
