// Acceleration records in each format and their errors (file and line); the rigid sliding block
// against its closed form: a base acceleration a > ky g held for a time T, then none, drives the
// block at (a - ky) g for T and brakes it at ky g until it stops, so that
//     u = (a - ky) g T^2 / 2 * a / ky
// (the trapezoidal rule is exact for piecewise-constant input up to the steps at the switches).
#include "core/error/Error.H"
#include "seismic/AccelerationRecord.H"
#include "seismic/NewmarkRigidBlock.H"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

using namespace sgf;
namespace fs = std::filesystem;

namespace {
fs::path writeRecord(const std::string& name, const std::string& text) {
    const fs::path p = fs::temp_directory_path() / ("sgf-record-" + name);
    std::ofstream(p) << text;
    return p;
}
std::string errorOf(const fs::path& p, double dt = 0) {
    try {
        AccelerationRecord::read(p, dt);
    } catch (const InputError& e) { return e.what(); }
    return "";
}
} // namespace

TEST(AccelerationRecord, ReadsEachFormat) {
    const auto one = AccelerationRecord::read(writeRecord("one.txt", "0.1\n-0.2\n0.3\n"), 0.01);
    EXPECT_EQ(one.a.size(), 3u);
    EXPECT_DOUBLE_EQ(one.dt, 0.01);
    EXPECT_DOUBLE_EQ(one.pga(), 0.3);
    const auto csv =
        AccelerationRecord::read(writeRecord("two.csv", "# Time (s),Acc (g)\n# x\n0.0,0.1\n0.02,0.2\n0.04,-0.5\n"));
    EXPECT_DOUBLE_EQ(csv.dt, 0.02);
    EXPECT_EQ(csv.a.size(), 3u);
    const auto at2 = AccelerationRecord::read(
        writeRecord("x.AT2",
                    "PEER NGA STRONG MOTION DATABASE RECORD\nKOBE 1/16/1995, PORT ISLAND, 000\n"
                    "ACCELERATION TIME SERIES IN UNITS OF G\nNPTS=    5, DT=   .0050 SEC\n"
                    "  .1E-01  .2E-01 -.3E-01\n  .4E-01  .5E-01\n"));
    EXPECT_DOUBLE_EQ(at2.dt, 0.005);
    ASSERT_EQ(at2.a.size(), 5u);
    EXPECT_DOUBLE_EQ(at2.a[4], 0.05);
    const auto si = AccelerationRecord::read(writeRecord("si.txt", "9.80665\n"), 0.01, "SI");
    EXPECT_DOUBLE_EQ(si.a[0], 1.0);
}

TEST(AccelerationRecord, ErrorsNameTheFileAndLine) {
    const auto bad = writeRecord("bad.txt", "0.1\n0.2x\n");
    EXPECT_NE(errorOf(bad, 0.01).find(bad.string() + ":2: '0.2x' is not a number"), std::string::npos)
        << errorOf(bad, 0.01);
    EXPECT_NE(errorOf(writeRecord("nodt.txt", "0.1\n0.2\n")).find("give the step"), std::string::npos);
    EXPECT_NE(errorOf(writeRecord("uneven.csv", "0,0.1\n0.01,0.2\n0.03,0.1\n")).find("not uniform at sample 3"),
              std::string::npos);
    EXPECT_NE(errorOf(writeRecord("nodt.AT2", "a\nb\nc\nNPTS= 3\n1 2 3\n")).find(":4: an AT2 header without"),
              std::string::npos);
    EXPECT_NE(errorOf(writeRecord("empty.txt", "# nothing\n"), 0.01).find("no acceleration samples"),
              std::string::npos);
}

TEST(NewmarkRigidBlock, ConstantPulseAgainstTheClosedForm) {
    // a = 0.3 g for T = 0.5 s on a block of ky = 0.1 g, then at rest: the block accelerates at
    // 0.2 g for T, then brakes at 0.1 g: u = (a - k) g T^2 / 2 * a / k = 0.2 * 981 * 0.25 / 2 * 3
    const double dt = 1e-4, T = 0.5, a = 0.3, k = 0.1, g = 980.665;
    std::vector<double> rec;
    for (int i = 0; i < 30000; ++i) rec.push_back(i * dt < T ? a : 1e-12); // (a zero sample is skipped)
    const NewmarkResult r = newmarkRigidBlock(rec, dt, k, 1.0);
    const double exact = (a - k) * g * T * T / 2 * a / k;
    EXPECT_NEAR(r.displacement, exact, 2e-3 * exact);
    EXPECT_EQ(r.history.size(), rec.size());
    // the inverse direction slides on the record times -1: nothing here passes -ky
    EXPECT_EQ(newmarkRigidBlock(rec, dt, k, -1.0).displacement, 0.0);
}
