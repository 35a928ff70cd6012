// Unit tests of ListRecords (src/parallel/ListRecords.H): every field class the cloud writer writes,
// ascii and binary, split into elements and put back byte for byte; parts of two files merged.
#include "parallel/ListRecords.H"

#include "core/error/Error.H"
#include "io/FoamCloudIO.H"
#include "../io/CloudIOTestUtil.H"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace sgf;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

TEST(ListRecords, EveryFileSplitsAndReassemblesByteForByte) {
    for (bool binary : {false, true}) {
        test::TempDir d(binary ? "lrbin" : "lrascii");
        const CloudData c = test::makeCloud("soil", 37, 0.5, true);
        writeFoamCloud(d.path() / "0.5", c, {binary, 17});
        int files = 0;
        for (const auto& e : fs::directory_iterator(d.path() / "0.5" / "lagrangian" / "soil")) {
            const ListRecords r = ListRecords::read(e.path());
            ASSERT_EQ(r.size(), 37u) << e.path();
            std::vector<std::size_t> all(37);
            for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
            EXPECT_EQ(r.assemble(all), slurp(e.path())) << e.path();
            // split into evens and odds, merged back in the original order
            std::vector<std::size_t> ev, od;
            for (std::size_t k = 0; k < 37; ++k) (k % 2 ? od : ev).push_back(k);
            const ListRecords a = ListRecords::parse(r.assemble(ev), "evens");
            const ListRecords b = ListRecords::parse(r.assemble(od), "odds");
            std::vector<std::pair<std::size_t, std::size_t>> order;
            for (std::size_t k = 0; k < 37; ++k) order.push_back({k % 2, k / 2});
            EXPECT_EQ(ListRecords::assemble({&a, &b}, order), slurp(e.path())) << e.path();
            // no elements at all is still a list the cloud reader takes
            EXPECT_EQ(ListRecords::parse(r.assemble({}), "empty").size(), 0u);
            ++files;
        }
        EXPECT_GE(files, 5);
        // and the cloud reader reads the parts
        test::TempDir p(binary ? "lrbinpart" : "lrasciipart");
        for (const auto& e : fs::directory_iterator(d.path() / "0.5" / "lagrangian" / "soil")) {
            fs::create_directories(p.path() / "0.5" / "lagrangian" / "soil");
            std::ofstream(p.path() / "0.5" / "lagrangian" / "soil" / e.path().filename(), std::ios::binary)
                << ListRecords::read(e.path()).assemble({3, 1, 4});
        }
        const CloudData back = readFoamCloud(p.path() / "0.5", "soil");
        ASSERT_EQ(back.size(), 3u);
        EXPECT_EQ(back.positions[0].x, c.positions[3].x);
        EXPECT_EQ(back.positions[2].y, c.positions[4].y);
    }
}

TEST(ListRecords, ListsThatCannotBeSplitAreErrors) {
    const std::string head = "FoamFile { version 2.0; format ascii; class scalarField; object p; }\n";
    EXPECT_THROW(ListRecords::parse(head + "3{1.5}\n", "uniform"), InputError);
    EXPECT_THROW(ListRecords::parse(head + "3(1 2 3)\n", "oneLine"), InputError);
    EXPECT_THROW(ListRecords::parse(head + "3\n(\n1\n2\n)\n", "short"), InputError);
    EXPECT_EQ(ListRecords::parse(head + "3\n(\n1\n2\n3\n)\n", "ok").size(), 3u);
    const std::string bin = "FoamFile { version 2.0; format binary; class scalarField; object p; }\n2\n(";
    EXPECT_THROW(ListRecords::parse(bin + std::string(12, 'x') + ")", "truncated"), InputError);
    EXPECT_EQ(ListRecords::parse(bin + std::string(16, 'x') + ")\n", "ok").size(), 2u);
    try {
        ListRecords::parse(head + "3{1.5}\n", "constant/p");
        FAIL();
    } catch (const InputError& e) { EXPECT_NE(std::string(e.what()).find("constant/p"), std::string::npos); }
}
