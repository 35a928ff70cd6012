// Unit tests of the case-level pieces of io: atomic files and time folders,
// listTimeFolders, the bounding mesh, case.foam and the system stubs.
#include "io/FoamCloudIO.H"

#include "core/error/Error.H"
#include "core/time/TimeFolders.H"
#include "io/FoamFile.H"
#include "CloudIOTestUtil.H"

#include <gtest/gtest.h>

using namespace sgf;
using sgf::test::TempDir;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> entries(const fs::path& dir) {
    std::vector<std::string> v;
    for (const auto& e : fs::directory_iterator(dir)) v.push_back(e.path().filename().string());
    std::sort(v.begin(), v.end());
    return v;
}

} // namespace

TEST(CloudIOAtomic, UncommittedTransactionLeavesNothing) {
    TempDir d("txabort");
    {
        TimeFolderTransaction tx(d.path(), "0.5");
        EXPECT_TRUE(fs::is_directory(tx.dir()));
        EXPECT_EQ(tx.dir().filename().string().rfind(".0.5.tmp-", 0), 0u);
        writeFoamCloud(tx.dir(), test::makeCloud("soil", 5, 0, false), {});
        EXPECT_TRUE(listTimeFolders(d.path()).empty()); // hidden until committed
    }
    EXPECT_TRUE(entries(d.path()).empty());
}

TEST(CloudIOAtomic, ExceptionDuringWriteKeepsOldFolder) {
    TempDir d("txthrow");
    test::writeText(d / "1/old", "old");
    try {
        TimeFolderTransaction tx(d.path(), "1");
        test::writeText(tx.dir() / "new", "new");
        throw std::runtime_error("solver died");
    } catch (const std::runtime_error&) {}
    EXPECT_EQ(entries(d.path()), std::vector<std::string>{"1"});
    EXPECT_EQ(entries(d / "1"), std::vector<std::string>{"old"});
}

TEST(CloudIOAtomic, CommitReplacesOldFolder) {
    TempDir d("txcommit");
    test::writeText(d / "1/lagrangian/soil/stale", "stale");
    TimeFolderTransaction tx(d.path(), "1");
    const CloudData c = test::makeCloud("soil", 5, 0, false);
    writeFoamCloud(tx.dir(), c, {false, 17});
    tx.commit();
    EXPECT_TRUE(tx.committed());
    EXPECT_EQ(tx.dir(), d / "1");
    EXPECT_FALSE(fs::exists(d / "1/lagrangian/soil/stale"));
    test::expectSameCloud(c, readFoamCloud(d / "1", "soil"), 0);
    EXPECT_EQ(entries(d.path()), std::vector<std::string>{"1"}); // no temp or old copies left
    tx.commit(); // second commit: no-op
    EXPECT_TRUE(fs::exists(d / "1/lagrangian/soil/positions"));
}

TEST(CloudIOAtomic, ReplaceDirectoryWhenTargetMissing) {
    TempDir d("replace");
    test::writeText(d / "a/x", "1");
    replaceDirectoryAtomic(d / "a", d / "b");
    EXPECT_EQ(entries(d.path()), std::vector<std::string>{"b"});
    test::writeText(d / "c/y", "2");
    replaceDirectoryAtomic(d / "c", d / "b");
    EXPECT_EQ(entries(d / "b"), std::vector<std::string>{"y"});
    EXPECT_EQ(entries(d.path()), std::vector<std::string>{"b"});
}

TEST(CloudIOAtomic, InvalidTimeName) {
    TempDir d("badname");
    EXPECT_THROW(TimeFolderTransaction(d.path(), ""), InputError);
    EXPECT_THROW(TimeFolderTransaction(d.path(), "a/b"), InputError);
}

TEST(CloudIOAtomic, WriteFileAtomic) {
    TempDir d("atomicfile");
    writeFileAtomic(d / "sub/f.txt", "first");
    writeFileAtomic(d / "sub/f.txt", std::string("sec\0nd", 6));
    EXPECT_EQ(test::readText(d / "sub/f.txt"), std::string("sec\0nd", 6));
    EXPECT_EQ(entries(d / "sub"), std::vector<std::string>{"f.txt"});
    EXPECT_THROW(writeFileAtomic(d / "sub/f.txt/x", "no"), RunError); // parent is a file
}

TEST(CloudIOAtomic, TimeNameOfFolder) {
    EXPECT_EQ(timeNameOfFolder("/c/.0.5.tmp-123"), "0.5");
    EXPECT_EQ(timeNameOfFolder("/c/0.5/"), "0.5");
    EXPECT_EQ(timeNameOfFolder("1e-05"), "1e-05");
}

TEST(CloudIOTimes, ListTimeFoldersOrdering) {
    TempDir d("times");
    for (const char* n :
         {"10", "0.5", "2", "1e-05", "0", "-1", "constant", "system", ".0.7.tmp-99", "0.orig", "abc", "1e", "VTK"})
        fs::create_directories(d / n);
    test::writeText(d / "3", "a file, not a folder");
    const auto t = listTimeFolders(d.path());
    std::vector<std::string> names;
    for (const auto& p : t) names.push_back(p.second);
    EXPECT_EQ(names, (std::vector<std::string>{"-1", "0", "1e-05", "0.5", "2", "10"}));
    EXPECT_DOUBLE_EQ(t[2].first, 1e-5);
    EXPECT_THROW(listTimeFolders(d / "nonexistent"), RunError);
}

TEST(CloudIOCase, BoundingMesh) {
    TempDir d("mesh");
    writeBoundingMesh(d.path(), {-1, -2, -3}, {1, 2, 3});
    const fs::path m = d / "constant/polyMesh";
    EXPECT_EQ(entries(m), (std::vector<std::string>{"boundary", "faces", "neighbour", "owner", "points"}));
    const auto pts = FoamFileReader(m / "points").readVectorList();
    ASSERT_EQ(pts.size(), 8u);
    EXPECT_EQ(pts[0].x, -1);
    EXPECT_EQ(pts[7].z, 3);
    EXPECT_EQ(pts[6].x, -1); // bit 0 = x, bit 1 = y, bit 2 = z
    EXPECT_EQ(pts[6].y, 2);
    const std::string owner = test::readText(m / "owner");
    EXPECT_NE(owner.find("note        \"nPoints:8 nCells:1 nFaces:6 nInternalFaces:0\";"), std::string::npos);
    EXPECT_EQ(FoamFileReader(m / "owner").readLabelList(), std::vector<long>(6, 0));
    EXPECT_TRUE(FoamFileReader(m / "neighbour").readLabelList().empty());
    EXPECT_NE(test::readText(m / "boundary").find("startFace       0;"), std::string::npos);

    // Replaced atomically; a zero-thickness direction (2-D run) is padded.
    writeBoundingMesh(d.path(), {0, 0, 0}, {4, 2, 0});
    const auto p2 = FoamFileReader(m / "points").readVectorList();
    EXPECT_EQ(p2[7].x, 4);
    EXPECT_LT(p2[0].z, 0);
    EXPECT_GT(p2[7].z, 0);
    EXPECT_EQ(entries(d / "constant"), std::vector<std::string>{"polyMesh"});
    EXPECT_THROW(writeBoundingMesh(d.path(), {0, 0, 0}, {-1, 1, 1}), InputError);
}

TEST(CloudIOCase, PaddedBoundingBox) {
    CloudData c;
    c.positions = {{0, 0, 0}, {10, 1, 0}};
    const auto [lo, hi] = paddedBoundingBox({&c}, 0.1);
    EXPECT_DOUBLE_EQ(lo.x, -1);
    EXPECT_DOUBLE_EQ(hi.x, 11);
    EXPECT_DOUBLE_EQ(lo.z, -1);
    EXPECT_DOUBLE_EQ(hi.y, 2);
}

TEST(CloudIOCase, CaseFoamAndSystemStubs) {
    TempDir d("casefoam");
    writeCaseFoam(d.path());
    EXPECT_TRUE(fs::is_regular_file(d / "case.foam"));
    EXPECT_EQ(fs::file_size(d / "case.foam"), 0u);
    test::writeText(d / "case.foam", "keep");
    writeCaseFoam(d.path()); // existing file untouched
    EXPECT_EQ(test::readText(d / "case.foam"), "keep");
    writeFoamSystemStubs(d.path());
    EXPECT_NE(test::readText(d / "system/fvSchemes").find("ddtSchemes {}"), std::string::npos);
    EXPECT_TRUE(fs::exists(d / "system/fvSolution"));
}
