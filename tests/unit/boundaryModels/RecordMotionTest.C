// A wall driven by a record (RecordMotion.H): a constant acceleration a gives v = a t and
// d = a t^2 / 2 exactly; scale and timeScale multiply the velocity by scale * timeScale and the
// displacement by scale * timeScale^2; before startTime and after the end the wall is at rest;
// the velocity is the derivative of the displacement, its slope the mean acceleration of the
// interval; a sine sweep ends at rest where it began; errors name the dictionary's keyword.
#include "core/dictionary/Dictionary.H"
#include "core/error/Error.H"
#include "submodels/boundaryModels/RecordMotion.H"
#include "submodels/boundaryModels/WallMotion.H"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

using namespace sgf;

namespace {

std::filesystem::path writeRecord(const std::string& name, const std::string& text) {
    const auto dir = std::filesystem::temp_directory_path() / ("sgf-recordmotion-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::ofstream(dir / name) << text;
    return dir / name;
}

RecordMotion motion(const std::string& body) { return RecordMotion(Dictionary::fromString(body, "motionDict")); }

std::string errorOf(const std::string& body) {
    try {
        motion(body);
    } catch (const InputError& e) { return e.what(); }
    return "";
}

const double g = 9.80665;

} // namespace

TEST(RecordMotion, ConstantAccelerationIsIntegratedExactly) {
    const auto file = writeRecord("constant.txt", "0 0.1\n0.5 0.1\n1 0.1\n");
    const RecordMotion m = motion("type record; file \"" + file.string() + "\"; direction (2 0 0);");
    const double a = 0.1 * g;
    EXPECT_NEAR(m.velocityAt(0.3).x, a * 0.3, 1e-12);
    EXPECT_NEAR(m.displacementAt(0.3).x, a * 0.3 * 0.3 / 2, 1e-12);
    EXPECT_NEAR(m.displacementAt(0.8).x, a * 0.8 * 0.8 / 2, 1e-12);
    EXPECT_NEAR(m.accelerationAt(0.8).x, a, 1e-12);
    EXPECT_DOUBLE_EQ(m.velocityAt(0.3).y, 0.0);
    // after the end: held where it is, at rest
    EXPECT_NEAR(m.displacementAt(5).x, a / 2, 1e-12);
    EXPECT_DOUBLE_EQ(m.velocityAt(5).x, 0.0);
}

TEST(RecordMotion, ScaleTimeScaleAndStartTime) {
    const auto file = writeRecord("constant2.txt", "0 0.1\n0.5 0.1\n1 0.1\n");
    const RecordMotion m =
        motion("type record; file \"" + file.string() + "\"; direction (0 1 0); scale 2; timeScale 0.5; startTime 1;");
    EXPECT_DOUBLE_EQ(m.endTime(), 1.5);
    EXPECT_DOUBLE_EQ(m.velocityAt(0.9).y, 0.0);
    EXPECT_DOUBLE_EQ(m.displacementAt(0.9).y, 0.0);
    const double a = 2 * 0.1 * g; // in model time, over 0.5 s
    EXPECT_NEAR(m.velocityAt(1.5).y, a * 0.5, 1e-12); // scale * timeScale * v_rec(1 s)
    EXPECT_NEAR(m.displacementAt(1.5).y, a * 0.25 / 2, 1e-12); // scale * timeScale^2 * d_rec(1 s)
}

TEST(RecordMotion, VelocityIsTheDisplacementsDerivative) {
    const auto file = writeRecord("wiggle.txt", "0\n0.2\n-0.1\n0.3\n0.05\n-0.2\n0\n");
    const RecordMotion m = motion("type record; file \"" + file.string() + "\"; deltaT 0.01; direction (1 0 0);");
    const double h = 1e-6;
    for (double t : {0.003, 0.017, 0.025, 0.041, 0.055}) {
        const double dv = (m.displacementAt(t + h).x - m.displacementAt(t - h).x) / (2 * h);
        EXPECT_NEAR(dv, m.velocityAt(t).x, 1e-8) << "at " << t;
        const double da = (m.velocityAt(t + h).x - m.velocityAt(t - h).x) / (2 * h);
        const double k = std::floor(t / 0.01);
        EXPECT_NEAR(da, 0.5 * (m.accelerationAt(k * 0.01).x + m.accelerationAt((k + 1) * 0.01).x), 1e-6) << "at " << t;
    }
}

TEST(RecordMotion, ASineSweepEndsAtRest) {
    const RecordMotion m = motion("type sineSweep; direction (1 0 0); amplitude 0.05; startFrequency 2; "
                                  "endFrequency 10; duration 4;");
    double vmax = 0, dmax = 0;
    for (double t = 0; t < 4; t += 0.001) {
        vmax = std::max(vmax, std::abs(m.velocityAt(t).x));
        dmax = std::max(dmax, std::abs(m.displacementAt(t).x));
    }
    EXPECT_NEAR(vmax, 0.05 * g / (2 * M_PI * 2), 0.5 * vmax); // about A / (2 pi f0)
    EXPECT_LT(std::abs(m.velocityAt(4).x), 1e-12 * vmax);
    EXPECT_LT(std::abs(m.displacementAt(4).x), 1e-12 * dmax);
    EXPECT_NEAR(m.accelerationAt(2).x, 0.05 * g * std::sin(2 * M_PI * (2 * 2 + 8 * 4 / 8.0)), 0.02 * 0.05 * g);
}

TEST(RecordMotion, ErrorsNameTheKeyword) {
    EXPECT_NE(errorOf("type record; file \"/nonexistent/x.txt\"; deltaT 0.01; direction (1 0 0);").find("cannot open"),
              std::string::npos);
    EXPECT_NE(errorOf("type sweep; direction (1 0 0);").find("record"), std::string::npos);
    const auto file = writeRecord("ok.txt", "0\n0.1\n0\n0.1\n0\n0.1\n0\n0.1\n0\n0.1\n0\n0.1\n0\n0.1\n0\n0.1\n0\n0\n");
    EXPECT_NE(errorOf("type record; file \"" + file.string() +
                      "\"; deltaT 0.01; direction (1 0 0); processing { lowpass 60; }")
                  .find("Nyquist"),
              std::string::npos);
    EXPECT_NE(errorOf("type record; file \"" + file.string() + "\"; deltaT 0.01; direction (1 0 0); duration 3;")
                  .find("belongs to a sineSweep"),
              std::string::npos);
    EXPECT_NE(errorOf("type record; file \"" + file.string() + "\"; deltaT 0.01; direction (0 0 0);").find("zero"),
              std::string::npos);
    const std::string bad =
        errorOf("type record; file \"" + file.string() + "\"; deltaT 0.01; direction (1 0 0); scael 2;");
    EXPECT_NE(bad.find("scael"), std::string::npos) << bad;
}

TEST(WallMotion, TableDisplacementAndAcceleration) {
    const WallMotion m(Dictionary::fromString("velocity table ((0 (0 0 0)) (1 (2 0 0)) (2 (2 0 0)));", "wallDict"));
    EXPECT_NEAR(m.displacementAt(1).x, 1.0, 1e-12); // the ramp's area
    EXPECT_NEAR(m.displacementAt(3).x, 1.0 + 2 * 2, 1e-12); // held at 2 m/s beyond the table
    EXPECT_NEAR(m.accelerationAt(0.5).x, 2.0, 1e-12);
    EXPECT_DOUBLE_EQ(m.accelerationAt(1.5).x, 0.0);
    const WallMotion c(Dictionary::fromString("velocity (0 -0.5 0);", "wallDict"));
    EXPECT_NEAR(c.displacementAt(2).y, -1.0, 1e-15);
    EXPECT_THROW(WallMotion(Dictionary::fromString("velocity (1 0 0); motion { type sineSweep; }", "w")), InputError);
}
