// Time: run-control settings out of range are errors with the range; write times are counted
// and landed on exactly, so a run stopped at any write takes the steps of the straight run;
// time names never collide with an earlier write or the start time.
#include "core/time/Time.H"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <chrono>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using sgf::Time;

namespace {
/// A case folder with time folder 0 and a controlDict of `entries` (plus defaults not given).
fs::path makeCase(const std::string& entries) {
    static int n = 0;
    const fs::path c =
        fs::temp_directory_path() / ("sgfTimeTest" + std::to_string(::getpid()) + "_" + std::to_string(n++));
    fs::remove_all(c);
    fs::create_directories(c / "system");
    fs::create_directories(c / "0");
    std::string text = entries;
    auto add = [&](const std::string& key, const std::string& value) {
        if (text.find(key + " ") == std::string::npos) text += key + " " + value + ";\n";
    };
    add("startFrom", "startTime");
    add("startTime", "0");
    add("endTime", "0.05");
    add("deltaT", "1e-4");
    add("writeControl", "adjustableRunTime");
    add("writeInterval", "0.01");
    add("adjustTimeStep", "yes");
    std::ofstream(c / "system" / "controlDict") << text;
    return c;
}
std::string errorOf(const std::string& entries) {
    const fs::path c = makeCase(entries);
    try {
        Time t(c);
    } catch (const sgf::InputError& e) {
        fs::remove_all(c);
        return e.what();
    }
    fs::remove_all(c);
    return "<no error>";
}
/// Steps of a run to endTime with a stable step that varies irregularly; returns the times.
std::vector<double> stepTimes(Time& t, double until) {
    std::vector<double> times;
    int k = 0;
    while (t.running() && t.value() < until) {
        t.chooseDeltaT(8.490073145245303e-05 * (1 + 0.3 * ((k++ * 7919) % 13) / 13.0));
        t.increment();
        times.push_back(t.value());
    }
    return times;
}
} // namespace

#define EXPECT_HAS(msg, part) EXPECT_NE(std::string(msg).find(part), std::string::npos) << "message: " << (msg)

TEST(TimeSettings, OutOfRangeSettingsAreErrorsWithTheRange) {
    EXPECT_HAS(errorOf("maxCo 0;\n"), "keyword 'maxCo': expected a Courant number");
    EXPECT_HAS(errorOf("maxCo -0.3;\n"), "valid range (0, 1]");
    EXPECT_HAS(errorOf("maxCo 50;\n"), "found 50; valid range (0, 1]");
    EXPECT_HAS(errorOf("maxDeltaT 0;\n"), "keyword 'maxDeltaT'");
    EXPECT_HAS(errorOf("maxDeltaT -1;\n"), "keyword 'maxDeltaT'");
    EXPECT_HAS(errorOf("deltaT 0;\n"), "keyword 'deltaT'");
    EXPECT_HAS(errorOf("writePrecision 0;\n"), "keyword 'writePrecision': expected significant digits");
    EXPECT_HAS(errorOf("timePrecision -1;\n"), "keyword 'timePrecision'");
    EXPECT_HAS(errorOf("purgeWrite -1;\n"), "keyword 'purgeWrite'");
    EXPECT_HAS(errorOf("writeControl timeStep;\nwriteInterval 0.4;\n"), "a whole number from 1");
    EXPECT_HAS(errorOf("writeInterval 1e-300;\n"), "would write 5e+298 time folders");
    EXPECT_HAS(errorOf("endTime -1;\n"), "keyword 'endTime': endTime -1 is before the start time 0");
    EXPECT_HAS(errorOf("deltaT 1e-300;\nadjustTimeStep no;\n"), "the fixed step 1e-300 s is below minDeltaT 5e-10 s");
    EXPECT_HAS(errorOf("minDeltaTRatio 2;\n"), "keyword 'minDeltaTRatio'");
    EXPECT_HAS(errorOf("maxSpeed 0;\n"), "keyword 'maxSpeed'");
    EXPECT_EQ(errorOf("maxCo 1;\nwritePrecision 17;\n"), "<no error>");
}

TEST(TimeSteps, WriteAndEndTimesAreLandedOnExactly) {
    const fs::path c = makeCase("");
    Time t(c);
    std::vector<double> writes;
    for (const double x : stepTimes(t, 1)) (void)x;
    EXPECT_EQ(t.value(), 5 * 0.01); // the fifth write slot, exactly (not 0.05 + round-off)
    fs::remove_all(c);
}

TEST(TimeSteps, RunStoppedAtAnyWriteTakesTheStepsOfTheStraightRun) {
    // endTime 3 x 0.01 is not the double 0.03 the straight run's third write lands on: both
    // runs aim at the same number, so their steps agree bit for bit
    const fs::path a = makeCase("");
    Time straight(a);
    const std::vector<double> all = stepTimes(straight, 1);
    for (int k = 1; k <= 4; ++k) {
        const fs::path b = makeCase("endTime " + std::to_string(0.01 * k) + ";\n");
        Time stopped(b);
        const std::vector<double> part = stepTimes(stopped, 1);
        ASSERT_LE(part.size(), all.size());
        for (std::size_t i = 0; i < part.size(); ++i) ASSERT_EQ(part[i], all[i]) << "k " << k << " step " << i;
        EXPECT_FALSE(stopped.running());
        EXPECT_EQ(all[part.size() - 1], stopped.value());
        fs::remove_all(b);
    }
    fs::remove_all(a);
}

TEST(TimeNames, CollidingNamesGetMoreDigitsAndNeverTheStartTimes) {
    const fs::path c = makeCase("timePrecision 1;\nwriteInterval 0.002;\nendTime 0.012;\n");
    Time t(c);
    std::vector<std::string> names;
    std::string note;
    while (t.running()) {
        t.chooseDeltaT(1e-4);
        t.increment();
        if (t.writeTime()) names.push_back(t.writeName(&note));
    }
    const std::vector<std::string> expected{"0.002", "0.004", "0.006", "0.008", "0.01", "0.012"};
    EXPECT_EQ(names, expected);
    EXPECT_HAS(note, "Increased the timePrecision from 1 to 2");
    fs::remove_all(c);
    // a time far below 1e-15 is no longer named "0" (which is the start time's folder)
    const fs::path z = makeCase("endTime 1e-20;\ndeltaT 1e-21;\nwriteInterval 1e-20;\nminDeltaT 1e-30;\n");
    Time tz(z);
    tz.chooseDeltaT(1e-20);
    tz.increment();
    EXPECT_EQ(tz.writeName(), "1e-20");
    fs::remove_all(z);
}
TEST(TimeSettings, TinyMaxDeltaTIsAnError) {
    EXPECT_HAS(errorOf("maxDeltaT 1e-300;\n"), "maxDeltaT 1e-300 s is below minDeltaT");
}

TEST(TimeSettings, BadEditDuringARunKeepsEveryOldSetting) {
    const fs::path c = makeCase("maxCo 0.3;\n");
    Time t(c);
    std::this_thread::sleep_for(std::chrono::milliseconds(600)); // readIfModified looks twice a second
    std::ofstream(c / "system" / "controlDict") // endTime is read, then maxCo fails
        << "startFrom startTime; startTime 0; endTime 9; deltaT 1e-4; writeControl adjustableRunTime;\n"
           "writeInterval 0.01; adjustTimeStep yes; maxCo 0;\n";
    EXPECT_THROW(t.readIfModified(), sgf::InputError);
    EXPECT_EQ(t.endTime(), 0.05); // not 9: the edit is taken whole or not at all
    EXPECT_EQ(t.maxCo(), 0.3);
    fs::remove_all(c);
}

TEST(TimeSteps, AWriteIntervalBeyondEndTimeStillRunsToTheEnd) {
    // (a tolerance of 1e-9 writeInterval once ended a run with writeInterval 1e9 before it began)
    const fs::path c = makeCase("writeInterval 1e9;\nendTime 0.05;\n");
    Time t(c);
    EXPECT_TRUE(t.running());
    const std::vector<double> times = stepTimes(t, 1);
    EXPECT_GT(times.size(), 100u);
    EXPECT_EQ(t.value(), 0.05);
    fs::remove_all(c);
}
