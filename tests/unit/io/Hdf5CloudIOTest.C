// Unit tests of io/Hdf5CloudIO: the per-run HDF5 file and its XDMF3 companion.
#include "io/Hdf5CloudIO.H"

#include "core/error/Error.H"
#include "CloudIOTestUtil.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>

using namespace sgf;
using sgf::test::TempDir;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> timeNames(const fs::path& f) {
    std::vector<std::string> v;
    for (const auto& t : hdf5ListTimes(f)) v.push_back(t.second);
    return v;
}

std::size_t count(const std::string& s, const std::string& what) {
    std::size_t n = 0;
    for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
    return n;
}

void writeTimes(Hdf5CloudWriter& w, std::initializer_list<double> times) {
    for (double t : times) {
        const CloudData c = test::makeCloud("soil", 10 + static_cast<std::size_t>(t * 2), t, true);
        char name[32];
        std::snprintf(name, sizeof name, "%g", t);
        w.write(t, name, {&c});
    }
}

} // namespace

TEST(Hdf5, RoundTripBitExactTwoClouds) {
    TempDir d("h5rt");
    const fs::path f = d / "run.h5";
    Hdf5CloudWriter w(f, false);
    const CloudData soil0 = test::makeCloud("soil", 300, 0, true);
    const CloudData soil1 = test::makeCloud("soil", 301, 0.5, true);
    CloudData water = test::makeCloud("water", 4, 0.5, false);
    water.labelFields.clear();
    w.write(0, "0", {&soil0});
    w.write(0.5, "0.5", {&water, &soil1}); // clouds keep this order

    EXPECT_EQ(timeNames(f), (std::vector<std::string>{"0", "0.5"}));
    EXPECT_EQ(hdf5ListTimes(f)[1].first, 0.5);
    EXPECT_EQ(hdf5ListClouds(f, "0.5"), (std::vector<std::string>{"water", "soil"}));
    test::expectSameCloud(soil0, hdf5ReadCloud(f, "0", "soil"), 0);
    const CloudData back = hdf5ReadCloud(f, "0.5", "soil");
    test::expectSameCloud(soil1, back, 0);
    test::expectSameCloud(water, hdf5ReadCloud(f, "0.5", "water"), 0);
    // Written order is kept.
    ASSERT_EQ(back.scalarFields.size(), 2u);
    EXPECT_EQ(back.scalarFields[0].first, "epsilonP");
    EXPECT_EQ(back.labelFields[1].first, "origId");
}

TEST(Hdf5, EmptyCloud) {
    TempDir d("h5empty");
    const fs::path f = d / "run.h5";
    Hdf5CloudWriter w(f, false);
    const CloudData c = test::makeCloud("soil", 0, 0, false);
    w.write(1, "1", {&c});
    test::expectSameCloud(c, hdf5ReadCloud(f, "1", "soil"), 0);
}

TEST(Hdf5, TruncateModeStartsOver) {
    TempDir d("h5trunc");
    const fs::path f = d / "run.h5";
    {
        Hdf5CloudWriter w(f, false);
        writeTimes(w, {0, 1, 2});
    }
    Hdf5CloudWriter w(f, false);
    EXPECT_TRUE(hdf5ListTimes(f).empty());
    writeTimes(w, {5});
    EXPECT_EQ(timeNames(f), std::vector<std::string>{"5"});
}

TEST(Hdf5, AppendContinuesExistingFile) {
    TempDir d("h5append");
    const fs::path f = d / "run.h5";
    {
        Hdf5CloudWriter w(f, false);
        writeTimes(w, {0, 1, 2});
    }
    Hdf5CloudWriter w(f, true);
    writeTimes(w, {3});
    EXPECT_EQ(timeNames(f), (std::vector<std::string>{"0", "1", "2", "3"}));
    test::expectSameCloud(test::makeCloud("soil", 10, 0, true), hdf5ReadCloud(f, "0", "soil"), 0);
    test::expectSameCloud(test::makeCloud("soil", 16, 3, true), hdf5ReadCloud(f, "3", "soil"), 0);
}

TEST(Hdf5, AppendRestartDropsLaterTimes) {
    TempDir d("h5restart");
    const fs::path f = d / "run.h5";
    {
        Hdf5CloudWriter w(f, false);
        writeTimes(w, {0, 1, 2, 3, 4});
    }
    Hdf5CloudWriter w(f, true, 2.0); // restart from time 2
    EXPECT_EQ(timeNames(f), (std::vector<std::string>{"0", "1", "2"}));
    writeTimes(w, {2.5, 3});
    EXPECT_EQ(timeNames(f), (std::vector<std::string>{"0", "1", "2", "2.5", "3"}));
    test::expectSameCloud(test::makeCloud("soil", 16, 3, true), hdf5ReadCloud(f, "3", "soil"), 0);
    // The XDMF file follows the HDF5 contents.
    const std::string x = test::readText(d / "run.xmf");
    EXPECT_EQ(count(x, "<Time Value="), 5u);
    EXPECT_EQ(count(x, "<Time Value=\"4\"/>"), 0u);
}

TEST(Hdf5, RewritingATimeReplacesItAndLaterOnes) {
    TempDir d("h5rewrite");
    const fs::path f = d / "run.h5";
    Hdf5CloudWriter w(f, false);
    writeTimes(w, {0, 1, 2});
    writeTimes(w, {1});
    EXPECT_EQ(timeNames(f), (std::vector<std::string>{"0", "1"}));
    w.truncateAfter(0);
    EXPECT_EQ(timeNames(f), std::vector<std::string>{"0"});
}

TEST(Hdf5, XdmfDescribesEveryTime) {
    TempDir d("h5xdmf");
    const fs::path f = d / "run.h5";
    Hdf5CloudWriter w(f, false);
    EXPECT_EQ(w.xdmfFile(), d / "run.xmf");
    writeTimes(w, {0, 0.5});
    const std::string x = test::readText(d / "run.xmf");
    EXPECT_NE(x.find("<Xdmf Version=\"3.0\">"), std::string::npos);
    EXPECT_NE(x.find("CollectionType=\"Temporal\""), std::string::npos);
    EXPECT_EQ(count(x, "TopologyType=\"Polyvertex\""), 2u);
    EXPECT_NE(x.find(">run.h5:/t0/soil/positions<"), std::string::npos); // relative to the .xmf
    EXPECT_NE(x.find(">run.h5:/t1/soil/sigma<"), std::string::npos);
    EXPECT_NE(x.find("AttributeType=\"Tensor6\""), std::string::npos);
    EXPECT_NE(x.find("Name=\"U\" AttributeType=\"Vector\""), std::string::npos);
    EXPECT_NE(x.find("Name=\"material\" AttributeType=\"Scalar\""), std::string::npos);
    EXPECT_NE(x.find("Dimensions=\"11 6\""), std::string::npos);
    EXPECT_NE(x.find("run.h5:/vertexIds"), std::string::npos);
    EXPECT_NE(x.find("ItemType=\"HyperSlab\""), std::string::npos); // one vertex cell per particle
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(d.path())) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"run.h5", "run.xmf"})); // no temp files

    // Elsewhere than beside the .h5: absolute path.
    writeXdmfForHdf5(f, d / "sub/other.xmf");
    EXPECT_NE(test::readText(d / "sub/other.xmf").find(">" + f.string() + ":/t0/soil/positions<"), std::string::npos);
}

TEST(Hdf5, ReadErrorsNameTheFile) {
    TempDir d("h5err");
    const fs::path f = d / "run.h5";
    Hdf5CloudWriter w(f, false);
    writeTimes(w, {0});
    auto msg = [](const std::function<void()>& fn) {
        try {
            fn();
        } catch (const InputError& e) { return std::string(e.what()); }
        return std::string("<no InputError>");
    };
    EXPECT_NE(msg([&] { hdf5ReadCloud(f, "7", "soil"); }).find(f.string() + ": no time '7'"), std::string::npos);
    EXPECT_NE(msg([&] { hdf5ReadCloud(f, "0", "sand"); }).find("no cloud 'sand'"), std::string::npos);
    test::writeText(d / "junk.h5", "not hdf5");
    EXPECT_NE(msg([&] { hdf5ListTimes(d / "junk.h5"); }).find("junk.h5"), std::string::npos);
    EXPECT_THROW(hdf5ListTimes(d / "missing.h5"), InputError);
    EXPECT_THROW(Hdf5CloudWriter(d / "junk.h5", true), RunError);
}

TEST(Hdf5, WriterRejectsBadClouds) {
    TempDir d("h5bad");
    const fs::path f = d / "run.h5";
    Hdf5CloudWriter w(f, false);
    CloudData c = test::makeCloud("soil", 5, 0, false);
    c.vectorFields[0].second.pop_back();
    EXPECT_THROW(w.write(0, "0", {&c}), RunError);
    EXPECT_TRUE(hdf5ListTimes(f).empty()); // the partial group was removed
    const CloudData a = test::makeCloud("soil", 5, 0, false);
    EXPECT_THROW(w.write(0, "0", {&a, &a}), RunError); // duplicate cloud
}
