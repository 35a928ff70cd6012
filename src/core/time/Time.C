#include "core/time/Time.H"
#include "core/Pstream/Pstream.H"
#include "core/time/TimeFolders.H"

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <ctime>

namespace sgf {

namespace fs = std::filesystem;

namespace {
std::string numberText(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}
volatile std::sig_atomic_t gSignal = 0;
void onSignal(int s) { gSignal = s; }
double wallNow() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}
double cpuNow() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }
} // namespace

void Time::installSignalHandlers() {
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
}
bool Time::signalled() { return gSignal != 0; }

Time::Time(const fs::path& caseDir) : Time(caseDir, caseDir) {}

Time::Time(const fs::path& caseDir, const fs::path& timesDir) : caseDir_(caseDir), timesDir_(timesDir) {
    if (!fs::exists(controlDictPath()))
        throw InputError("cannot find " + controlDictPath().string() + " (is '" + caseDir.string() +
                         "' a case folder? use -case DIR)");
    read();
    const Dictionary& d = controlDict_;
    const std::string startFrom =
        d.getWordOrDefault("startFrom", {"startTime", "latestTime", "firstTime"}, "startTime");
    auto times = listTimeFolders(timesDir_);
    if (startFrom == "startTime") {
        startTime_ = d.get<double>("startTime");
        startTimeName_.clear();
        for (const auto& t : times)
            if (std::abs(t.first - startTime_) <= 1e-12 * std::max(1.0, std::abs(startTime_)))
                startTimeName_ = t.second;
        if (startTimeName_.empty())
            d.error("startTime",
                    "no time folder for startTime " + timeName(startTime_) + " in " + timesDir_.string() +
                        " (run setParticles first?)");
    } else {
        if (times.empty())
            d.error("startFrom", "no time folders in " + timesDir_.string() + " (run setParticles first?)");
        const auto& t = startFrom == "latestTime" ? times.back() : times.front();
        startTime_ = t.first;
        startTimeName_ = t.second;
    }
    if (endTime_ < startTime_)
        d.error("endTime",
                "endTime " + timeName(endTime_) + " is before the start time " + startTimeName_ + " (startFrom " +
                    startFrom + "): nothing to run");
    time_ = startTime_;
    checkSteps();
    deltaT_ = deltaTRequested_;
    clock0_ = wallNow();
    cpu0_ = cpuNow();
    lastCheck_ = clock0_;
}

void Time::read() {
    controlDict_ = Dictionary::fromFile(controlDictPath());
    controlDictStamp_ = fs::last_write_time(controlDictPath());
    const Dictionary& d = controlDict_;
    d.checkKeywordsAllowingVariables({"FoamFile",         "application",
                                      "startFrom",        "startTime",
                                      "stopAt",           "endTime",
                                      "deltaT",           "writeControl",
                                      "writeInterval",    "purgeWrite",
                                      "writeFormat",      "writePrecision",
                                      "writeCompression", "timeFormat",
                                      "timePrecision",    "runTimeModifiable",
                                      "adjustTimeStep",   "maxCo",
                                      "maxDeltaT",        "functions",
                                      "outputFormat",     "libs",
                                      "minDeltaT",        "minDeltaTRatio",
                                      "maxSpeed",         "maxKineticEnergy"});
    // a number in (lo, hi] (or [lo, hi] with closedLow); the message gives the range
    auto number = [&](const std::string& key, double v, double lo, double hi, const std::string& what,
                      bool closedLow = false) {
        if (!(closedLow ? v >= lo : v > lo) || !(v <= hi))
            d.error(key,
                    "expected " + what + ", found " + numberText(v) + "; valid range " + (closedLow ? "[" : "(") +
                        numberText(lo) + ", " + numberText(hi) + "]");
        return v;
    };
    auto integer = [&](const std::string& key, long deflt, long lo, long hi, const std::string& what) {
        const double v = d.getOrDefault<double>(key, static_cast<double>(deflt));
        if (!(v >= lo && v <= hi) || std::floor(v) != v)
            d.error(key,
                    "expected " + what + " (a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
                        "), found " + numberText(v));
        return static_cast<long>(v);
    };
    endTime_ = number("endTime", d.get<double>("endTime"), -1e300, 1e300, "a finite end time [s]");
    deltaTRequested_ = number("deltaT", d.get<double>("deltaT"), 0, 1e300, "a positive first or fixed step [s]");
    const std::string stop =
        d.getWordOrDefault("stopAt", {"endTime", "writeNow", "noWriteNow", "nextWrite"}, "endTime");
    stopAt_ = stop == "endTime" ? StopAt::endTime
        : stop == "writeNow"    ? StopAt::writeNow
        : stop == "noWriteNow"  ? StopAt::noWriteNow
                                : StopAt::nextWrite;
    const std::string wc = d.getWordOrDefault(
        "writeControl", {"timeStep", "runTime", "adjustableRunTime", "clockTime", "cpuTime"}, "timeStep");
    writeControl_ = wc == "timeStep" ? WriteControl::timeStep
        : wc == "runTime"            ? WriteControl::runTime
        : wc == "adjustableRunTime"  ? WriteControl::adjustableRunTime
        : wc == "clockTime"          ? WriteControl::clockTime
                                     : WriteControl::cpuTime;
    if (!d.found("writeInterval")) d.get<double>("writeInterval"); // the usual "missing keyword" message
    if (writeControl_ == WriteControl::timeStep)
        writeInterval_ = static_cast<double>(integer("writeInterval", 1, 1, 1000000000000L,
                                                     "the number of steps between writes (writeControl timeStep)"));
    else
        writeInterval_ = number("writeInterval", d.get<double>("writeInterval"), 0, 1e300,
                                "a positive interval [s] (writeControl " + wc + ")");
    purgeWrite_ = static_cast<int>(integer("purgeWrite", 0, 0, 1000000, "the number of time folders kept (0: all)"));
    binary_ = d.getWordOrDefault("writeFormat", {"ascii", "binary"}, "ascii") == "binary";
    writePrecision_ = static_cast<int>(integer("writePrecision", 6, 1, 17, "significant digits of ascii output"));
    timePrecision_ = static_cast<int>(integer("timePrecision", 6, 1, 17, "significant digits of time names"));
    runTimeModifiable_ = d.getOrDefault<bool>("runTimeModifiable", true);
    adjustTimeStep_ = d.getOrDefault<bool>("adjustTimeStep", false);
    maxCo_ =
        number("maxCo", d.getOrDefault<double>("maxCo", 0.3), 0, 1, "a Courant number: the step is maxCo h/(c + |U|)");
    maxDeltaT_ =
        number("maxDeltaT", d.getOrDefault<double>("maxDeltaT", 1e30), 0, 1e300, "a positive largest step [s]");
    minDeltaT_ = d.found("minDeltaT")
        ? number("minDeltaT", d.get<double>("minDeltaT"), 0, 1e300, "a positive smallest stable step [s]")
        : 0;
    minDeltaTRatio_ = number("minDeltaTRatio", d.getOrDefault<double>("minDeltaTRatio", 1e-3), 0, 1,
                             "a fraction of the first stable step", true);
    maxSpeed_ =
        d.found("maxSpeed") ? number("maxSpeed", d.get<double>("maxSpeed"), 0, 1e300, "a positive speed [m/s]") : 0;
    maxKineticEnergy_ = d.found("maxKineticEnergy")
        ? number("maxKineticEnergy", d.get<double>("maxKineticEnergy"), 0, 1e300, "a positive energy [J]")
        : 0;
    outputFormat_ = d.getWordOrDefault("outputFormat", {"foam", "hdf5", "both"}, "foam");
    if (stopAt_ == StopAt::writeNow) requestStop(true);
    if (stopAt_ == StopAt::noWriteNow) requestStop(false);
}

std::string Time::timeName(double t) const {
    if (t == 0) return "0"; // also -0
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", timePrecision_, t);
    return buf;
}

std::string Time::writeName(std::string* note) {
    const int before = timePrecision_;
    std::string name = timeName(time_);
    // a name of an earlier time: the start time's folder or this run's last write
    auto taken = [&](const std::string& n) {
        return (n == startTimeName_ && time_ != startTime_) || (n == lastWriteName_ && !lastWriteName_.empty());
    };
    while (taken(name) && timePrecision_ < 17) {
        ++timePrecision_;
        name = timeName(time_);
    }
    if (taken(name))
        throw RunError("time " + timeName(time_) + ": its folder name would overwrite time " + name +
                       " written before (the step is below the resolution of a double)");
    if (note && timePrecision_ != before)
        *note = "Increased the timePrecision from " + std::to_string(before) + " to " + std::to_string(timePrecision_) +
            " to tell time " + name + " from the last written time";
    lastWriteName_ = name;
    return name;
}

void Time::checkSteps() const {
    const bool timed = writeControl_ == WriteControl::runTime || writeControl_ == WriteControl::adjustableRunTime;
    if (timed && (endTime_ - startTime_) / writeInterval_ > 1e7)
        controlDict_.error("writeInterval",
                           "writeInterval " + numberText(writeInterval_) + " s would write " +
                               numberText((endTime_ - startTime_) / writeInterval_) + " time folders from " +
                               startTimeName_ + " to endTime " + numberText(endTime_) + " (at most 1e7)");
    if (adjustTimeStep_ && maxDeltaT_ < minDeltaT())
        controlDict_.error(
            "maxDeltaT",
            "maxDeltaT " + numberText(maxDeltaT_) + " s is below minDeltaT " + numberText(minDeltaT()) + " s (" +
                (minDeltaT_ > 0 ? "set in controlDict" : "its default, 1e-8 of the run's span") +
                "): the run would take more than " + numberText((endTime_ - startTime_) / maxDeltaT_) + " steps");
    if (!adjustTimeStep_ && deltaTRequested_ < minDeltaT())
        controlDict_.error(
            "deltaT",
            "the fixed step " + numberText(deltaTRequested_) + " s is below minDeltaT " + numberText(minDeltaT()) +
                " s (" + (minDeltaT_ > 0 ? "set in controlDict" : "its default, 1e-8 of the run's span") +
                "): the run would take more than " + numberText((endTime_ - startTime_) / deltaTRequested_) + " steps");
}

double Time::slotTime(long k) const { return static_cast<double>(k) * writeInterval_; }

double Time::minDeltaT() const { return minDeltaT_ > 0 ? minDeltaT_ : 1e-8 * std::max(endTime_ - startTime_, 1e-300); }

void Time::setRestart(double t, long index, double dt) {
    time_ = t;
    index_ = index;
    if (dt > 0) deltaT_ = dt;
    if (writeControl_ == WriteControl::timeStep)
        lastWriteSlot_ = index / std::max(1L, std::lround(writeInterval_));
    else
        lastWriteSlot_ = static_cast<long>(std::floor(t / writeInterval_ + 1e-6));
}

double Time::chooseDeltaT(double stable) {
    double dt = adjustTimeStep_ ? std::min(stable, maxDeltaT_) : deltaTRequested_;
    if (adjustTimeStep_ && index_ > 0) dt = std::min(dt, 1.2 * deltaT_); // no sudden growth (also after a restart)
    // the time this step may not pass: endTime, or with adjustableRunTime the next write
    // time when that comes first (within round-off of endTime it is the same time: a run
    // stopped there aims at the very number a run going on aims at)
    double target = endTime_;
    const bool adjustable = writeControl_ == WriteControl::adjustableRunTime && adjustTimeStep_;
    targetIsEnd_ = true;
    if (adjustable) {
        const double next = slotTime(lastWriteSlot_ + 1);
        const double roundOff = 1e-12 * std::max(std::abs(endTime_), std::abs(next));
        if (next < endTime_ - roundOff) targetIsEnd_ = false;
        if (next <= endTime_ + roundOff) target = next;
    }
    const double left = target - time_;
    landing_ = false;
    if (left > 0) {
        if (adjustable) {
            const double nSteps = std::max(1.0, std::ceil(left / dt * (1 - 1e-12)));
            dt = left / nSteps;
            landing_ = nSteps == 1;
        } else if (dt >= left * (1 - 1e-12)) {
            dt = left;
            landing_ = true;
        }
    }
    target_ = target;
    deltaT_ = dt;
    return dt;
}

void Time::increment() {
    time_ = landing_ ? target_ : time_ + deltaT_; // a step that ends on a write or the end ends there exactly
    if (landing_ && targetIsEnd_) endLanded_ = true;
    landing_ = false;
    ++index_;
    writeTime_ = false;
    switch (writeControl_) {
    case WriteControl::timeStep: writeTime_ = index_ % std::max(1L, std::lround(writeInterval_)) == 0; break;
    case WriteControl::runTime:
    case WriteControl::adjustableRunTime: {
        const long slot = static_cast<long>(std::floor(time_ / writeInterval_ + 1e-6));
        if (slot > lastWriteSlot_) {
            writeTime_ = true;
            lastWriteSlot_ = slot;
        }
        break;
    }
    case WriteControl::clockTime:
    case WriteControl::cpuTime: {
        const double e = writeControl_ == WriteControl::clockTime ? elapsedClock() : elapsedCpu();
        long slot = static_cast<long>(std::floor(e / writeInterval_));
        if (Pstream::parallel()) slot = static_cast<long>(Pstream::max(static_cast<double>(slot))); // (one clock)
        if (slot > lastWriteSlot_) {
            writeTime_ = true;
            lastWriteSlot_ = slot;
        }
        break;
    }
    }
    // a parallel run's processes stop at the same step, whichever of them the signal reached first
    if (Pstream::any(signalled())) requestStop(true);
    if (stopAt_ == StopAt::nextWrite && writeTime_) stopNow_ = true;
    if (stopNow_ && stopWrite_) writeTime_ = true;
    if (reachedEnd()) writeTime_ = true; // always write the end
}

bool Time::reachedEnd() const {
    // landed on endTime (or on the write time within round-off of it, where chooseDeltaT aims)
    return endLanded_ || time_ >= endTime_ - 1e-9 * std::max(deltaT_, 1e-300);
}

bool Time::running() const { return !stopNow_ && !reachedEnd(); }

void Time::requestStop(bool write) {
    stopNow_ = true;
    stopWrite_ = write;
}

bool Time::readIfModified() {
    if (!runTimeModifiable_) return false;
    const double t = wallNow();
    // (a parallel run's processes look and re-read at the same step: any() of their own clocks)
    if (!Pstream::any(t - lastCheck_ >= 0.5)) return false;
    lastCheck_ = t;
    std::error_code ec;
    auto stamp = fs::last_write_time(controlDictPath(), ec);
    if (!Pstream::any(!ec && stamp != controlDictStamp_)) return false;
    const Time before = *this; // a bad edit keeps every old setting, not some of them
    try {
        read();
        checkSteps();
    } catch (...) {
        *this = before;
        controlDictStamp_ = stamp; // (reported once, not at every check)
        throw;
    }
    return true;
}

std::vector<std::string> Time::recordWrite(const std::string& name) {
    written_.push_back(name);
    std::vector<std::string> purge;
    if (purgeWrite_ > 0)
        while (static_cast<int>(written_.size()) > purgeWrite_) {
            purge.push_back(written_.front());
            written_.erase(written_.begin());
        }
    return purge;
}

double Time::elapsedClock() const { return wallNow() - clock0_; }
double Time::elapsedCpu() const { return cpuNow() - cpu0_; }

} // namespace sgf
