// Unit tests of io/FoamCloudIO: OpenFOAM lagrangian clouds, ascii and binary.
#include "io/FoamCloudIO.H"

#include "core/error/Error.H"
#include "io/FoamFile.H"
#include "CloudIOTestUtil.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <cstring>

using namespace sgf;
using sgf::test::TempDir;
namespace fs = std::filesystem;

namespace {

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) { return e.what(); }
    return "<no InputError>";
}

void writeAt(const fs::path& caseDir, const std::string& time, const CloudData& c, WriteFormat f) {
    TimeFolderTransaction tx(caseDir, time);
    writeFoamCloud(tx.dir(), c, f);
    tx.commit();
}

} // namespace

TEST(CloudIO, AsciiRoundTripDefaultPrecision) {
    TempDir d("ascii6");
    const CloudData c = test::makeCloud("soil", 50, 0.5, false);
    writeAt(d.path(), "0.5", c, {false, 6});
    test::expectSameCloud(c, readFoamCloud(d / "0.5", "soil"), 1e-5);
}

TEST(CloudIO, AsciiPrecision17BitExact) {
    TempDir d("ascii17");
    const CloudData c = test::makeCloud("soil", 200, 0.5, true);
    writeAt(d.path(), "0.5", c, {false, 17});
    test::expectSameCloud(c, readFoamCloud(d / "0.5", "soil"), 0);
}

TEST(CloudIO, BinaryBitExact) {
    TempDir d("binary");
    const CloudData c = test::makeCloud("soil", 200, 0.5, true);
    writeAt(d.path(), "0.5", c, {true, 6});
    test::expectSameCloud(c, readFoamCloud(d / "0.5", "soil"), 0);
}

TEST(CloudIO, EmptyCloudRoundTrip) {
    for (bool bin : {false, true}) {
        TempDir d("empty");
        const CloudData c = test::makeCloud("soil", 0, 0, false);
        writeAt(d.path(), "1", c, {bin, 6});
        test::expectSameCloud(c, readFoamCloud(d / "1", "soil"), 0);
    }
}

TEST(CloudIO, HeadersAndCloudProperties) {
    TempDir d("headers");
    const CloudData c = test::makeCloud("soil", 3, 0, false);
    writeAt(d.path(), "0.25", c, {true, 6});
    const fs::path dir = d / "0.25/lagrangian/soil";
    const FoamHeader p = readFoamHeader(dir / "positions");
    EXPECT_EQ(p.className, "Cloud<passiveParticle>");
    EXPECT_EQ(p.object, "positions");
    EXPECT_EQ(p.location, "0.25/lagrangian/soil"); // not the temp folder's name
    EXPECT_EQ(p.format, "binary");
    EXPECT_EQ(p.entries.at("arch"), "LSB;label=32;scalar=64");
    EXPECT_EQ(readFoamHeader(dir / "material").className, "labelField");
    EXPECT_EQ(readFoamHeader(dir / "rho").className, "scalarField");
    EXPECT_EQ(readFoamHeader(dir / "U").className, "vectorField");
    EXPECT_EQ(readFoamHeader(dir / "sigma").className, "symmTensorField");
    EXPECT_EQ(readFoamHeader(dir / "sigma").object, "sigma");
    const std::string props = test::readText(d / "0.25/uniform/lagrangian/soil/cloudProperties");
    EXPECT_NE(props.find("geometry        positions;"), std::string::npos);
}

TEST(CloudIO, BinaryPositionsLayout) {
    // ESI v1912 layout: N \n ( \n then per particle '(' 3 doubles int32 ')' '\n', then ')'.
    TempDir d("layout");
    CloudData c;
    c.name = "soil";
    c.positions = {{1.5, -2, 3}, {4, 5, 6.25}};
    writeAt(d.path(), "0", c, {true, 6});
    const std::string s = test::readText(d / "0/lagrangian/soil/positions");
    const auto b = s.find("\n2\n(\n");
    ASSERT_NE(b, std::string::npos);
    const char* p = s.data() + b + 5;
    for (const Vec3& x : c.positions) {
        ASSERT_EQ(p[0], '(');
        double v[3];
        std::int32_t celli;
        std::memcpy(v, p + 1, 24);
        std::memcpy(&celli, p + 25, 4);
        EXPECT_EQ(v[0], x.x);
        EXPECT_EQ(v[1], x.y);
        EXPECT_EQ(v[2], x.z);
        EXPECT_EQ(celli, 0);
        EXPECT_EQ(p[29], ')');
        EXPECT_EQ(p[30], '\n');
        p += 31;
    }
    EXPECT_EQ(p[0], ')');
}

TEST(CloudIO, AsciiPositionsFormat) {
    TempDir d("asciipos");
    CloudData c;
    c.name = "soil";
    c.positions = {{1.5, -2, 3}};
    writeAt(d.path(), "0", c, {false, 6});
    EXPECT_NE(test::readText(d / "0/lagrangian/soil/positions").find("\n1\n(\n(1.5 -2 3) 0\n)\n"), std::string::npos);
}

TEST(CloudIO, LengthMismatchThrowsNamingFile) {
    for (bool bin : {false, true}) {
        TempDir d("mismatch");
        writeAt(d.path(), "0", test::makeCloud("soil", 10, 0, false), {bin, 6});
        writeAt(d.path(), "1", test::makeCloud("soil", 7, 0, false), {bin, 6});
        fs::copy_file(d / "1/lagrangian/soil/rho", d / "0/lagrangian/soil/rho", fs::copy_options::overwrite_existing);
        const std::string e = errorOf([&] { readFoamCloud(d / "0", "soil"); });
        EXPECT_NE(e.find((d / "0/lagrangian/soil/rho").string()), std::string::npos) << e;
        EXPECT_NE(e.find("7 values"), std::string::npos) << e;
    }
}

TEST(CloudIO, MalformedAsciiNamesFileAndLine) {
    TempDir d("malformed");
    writeAt(d.path(), "0", test::makeCloud("soil", 4, 0, false), {false, 6});
    const fs::path U = d / "0/lagrangian/soil/U";
    std::string s = test::readText(U);
    const auto body = s.find("\n4\n(\n");
    ASSERT_NE(body, std::string::npos);
    // body: "\n4\n(\n(v0)\n(v1)\n(v2)": the third vector is 6 lines below the last header line
    const int line = static_cast<int>(std::count(s.begin(), s.begin() + body, '\n')) + 6;
    const auto third = s.find('(', s.find('(', s.find('(', body + 4) + 1) + 1);
    s.replace(third + 1, 1, "x");
    test::writeText(U, s);
    const std::string e = errorOf([&] { readFoamCloud(d / "0", "soil"); });
    EXPECT_NE(e.find(U.string() + ":" + std::to_string(line) + ":"), std::string::npos) << e;
}

TEST(CloudIO, DeclaredSizeMismatchInFile) {
    const std::string head = foamFileHeader("scalarField", "0", "rho");
    EXPECT_NE(errorOf([&] {
                  FoamFileReader(head + "3\n(\n1\n2\n)\n", "f").readScalarList();
              }).find(": list declares 3 entries, found 2"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { FoamFileReader(head + "1\n(\n1\n2\n)\n", "f").readScalarList(); }).find("longer than"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { FoamFileReader(head + "2(1 2) x", "f").readScalarList(); }).find("unexpected 'x'"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { FoamFileReader("Foam { }", "f").readScalarList(); }).find("f:1:"), std::string::npos);
}

TEST(CloudIO, TruncatedBinaryThrows) {
    TempDir d("trunc");
    writeAt(d.path(), "0", test::makeCloud("soil", 10, 0, false), {true, 6});
    const fs::path U = d / "0/lagrangian/soil/U";
    std::string s = test::readText(U);
    test::writeText(U, s.substr(0, s.size() - 200));
    const std::string e = errorOf([&] { readFoamCloud(d / "0", "soil"); });
    EXPECT_NE(e.find(U.string() + ": byte"), std::string::npos) << e;
}

TEST(CloudIO, ReadsOpenFOAMStyleVariants) {
    const std::string hb = foamFileHeader("scalarField", "0", "a", true);
    const std::string ha = foamFileHeader("scalarField", "0", "a");
    EXPECT_EQ(FoamFileReader(ha + "3{2.5}\n// c\n", "f").readScalarList(), (std::vector<double>{2.5, 2.5, 2.5}));
    EXPECT_EQ(FoamFileReader(ha + "/* x */ 2(1 /*y*/ -3e2)", "f").readScalarList(), (std::vector<double>{1, -300}));
    EXPECT_TRUE(FoamFileReader(hb + "\n0\n", "f").readScalarList().empty()); // v1912 bare 0
    EXPECT_TRUE(FoamFileReader(hb + "\n0()\n", "f").readScalarList().empty());
    const std::string hl = foamFileHeader("labelField", "0", "a");
    EXPECT_EQ(FoamFileReader(hl + "3(1 -2 3)", "f").readLabelList(), (std::vector<long>{1, -2, 3}));
    // Pre-1706 ascii positions carried more labels after celli.
    const auto p = FoamFileReader(foamFileHeader("Cloud<basicKinematicParcel>", "0", "positions") +
                                      "2\n(\n(1 2 3) 0 4 0.5 1 2\n(4 5 6) -1\n)\n",
                                  "f")
                       .readPositionsList();
    ASSERT_EQ(p.size(), 2u);
    EXPECT_EQ(p[1].z, 6);
    // A label=64 binary file.
    std::string b = "FoamFile{format binary; arch \"LSB;label=64;scalar=64\"; class labelField;}\n2\n(";
    const std::int64_t v[2] = {7, -9};
    b.append(reinterpret_cast<const char*>(v), sizeof v);
    b += ")\n";
    EXPECT_EQ(FoamFileReader(b, "f").readLabelList(), (std::vector<long>{7, -9}));
}

TEST(CloudIO, WriterRejectsBadClouds) {
    TempDir d("bad");
    CloudData c = test::makeCloud("soil", 5, 0, false);
    c.scalarFields[0].second.pop_back();
    EXPECT_THROW(writeFoamCloud(d / "0", c, {}), RunError);
    c = test::makeCloud("soil", 5, 0, false);
    c.labelFields[0].second[2] = 1L << 40;
    EXPECT_THROW(writeFoamCloud(d / "0", c, {true, 6}), RunError);
    c = test::makeCloud("", 5, 0, false);
    EXPECT_THROW(writeFoamCloud(d / "0", c, {}), RunError);
}

TEST(CloudIO, ReadMissingThrows) {
    TempDir d("missing");
    EXPECT_THROW(readFoamCloud(d / "0", "soil"), InputError);
    writeAt(d.path(), "0", test::makeCloud("soil", 5, 0, false), {});
    fs::remove(d / "0/lagrangian/soil/positions");
    EXPECT_NE(errorOf([&] { readFoamCloud(d / "0", "soil"); }).find("positions"), std::string::npos);
}

TEST(CloudIO, ReaderSkipsBackupsAndOtherClasses) {
    TempDir d("skip");
    const CloudData c = test::makeCloud("soil", 5, 0, false);
    writeAt(d.path(), "0", c, {});
    const fs::path dir = d / "0/lagrangian/soil";
    fs::copy_file(dir / "rho", dir / "rho~");
    test::writeText(dir / "T", foamFileHeader("tensorField", "0", "T") + "0()\n");
    test::expectSameCloud(c, readFoamCloud(d / "0", "soil"), 1e-5);
}
