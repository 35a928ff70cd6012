#include "core/time/Time.H"
#include "io/FoamCloudIO.H"

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <ctime>

namespace sgf {

namespace fs = std::filesystem;

namespace {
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

Time::Time(const fs::path& caseDir) : caseDir_(caseDir) {
    if (!fs::exists(controlDictPath()))
        throw InputError("cannot find " + controlDictPath().string() + " (is '" + caseDir.string() +
                         "' a case folder? use -case DIR)");
    read();
    const Dictionary& d = controlDict_;
    const std::string startFrom =
        d.getWordOrDefault("startFrom", {"startTime", "latestTime", "firstTime"}, "startTime");
    auto times = listTimeFolders(caseDir_);
    if (startFrom == "startTime") {
        startTime_ = d.get<double>("startTime");
        startTimeName_.clear();
        for (const auto& t : times)
            if (std::abs(t.first - startTime_) <= 1e-12 * std::max(1.0, std::abs(startTime_)))
                startTimeName_ = t.second;
        if (startTimeName_.empty())
            d.error("startTime", "no time folder for startTime " + timeName(startTime_) +
                                     " in " + caseDir_.string() + " (run setParticles first?)");
    } else {
        if (times.empty())
            d.error("startFrom", "no time folders in " + caseDir_.string() + " (run setParticles first?)");
        const auto& t = startFrom == "latestTime" ? times.back() : times.front();
        startTime_ = t.first;
        startTimeName_ = t.second;
    }
    time_ = startTime_;
    deltaT_ = deltaTRequested_;
    clock0_ = wallNow();
    cpu0_ = cpuNow();
    lastCheck_ = clock0_;
}

void Time::read() {
    controlDict_ = Dictionary::fromFile(controlDictPath());
    controlDictStamp_ = fs::last_write_time(controlDictPath());
    const Dictionary& d = controlDict_;
    d.checkKeywordsAllowingVariables({"FoamFile", "application", "startFrom", "startTime", "stopAt", "endTime",
                     "deltaT", "writeControl", "writeInterval", "purgeWrite", "writeFormat",
                     "writePrecision", "writeCompression", "timeFormat", "timePrecision",
                     "runTimeModifiable", "adjustTimeStep", "maxCo", "maxDeltaT", "functions",
                     "outputFormat", "libs"});
    endTime_ = d.get<double>("endTime");
    deltaTRequested_ = d.get<double>("deltaT");
    if (!(deltaTRequested_ > 0)) d.error("deltaT", "deltaT must be positive");
    const std::string stop =
        d.getWordOrDefault("stopAt", {"endTime", "writeNow", "noWriteNow", "nextWrite"}, "endTime");
    stopAt_ = stop == "endTime" ? StopAt::endTime
            : stop == "writeNow" ? StopAt::writeNow
            : stop == "noWriteNow" ? StopAt::noWriteNow : StopAt::nextWrite;
    const std::string wc = d.getWordOrDefault(
        "writeControl", {"timeStep", "runTime", "adjustableRunTime", "clockTime", "cpuTime"}, "timeStep");
    writeControl_ = wc == "timeStep" ? WriteControl::timeStep
                  : wc == "runTime" ? WriteControl::runTime
                  : wc == "adjustableRunTime" ? WriteControl::adjustableRunTime
                  : wc == "clockTime" ? WriteControl::clockTime : WriteControl::cpuTime;
    writeInterval_ = d.get<double>("writeInterval");
    if (!(writeInterval_ > 0)) d.error("writeInterval", "writeInterval must be positive");
    purgeWrite_ = d.getOrDefault<int>("purgeWrite", 0);
    binary_ = d.getWordOrDefault("writeFormat", {"ascii", "binary"}, "ascii") == "binary";
    writePrecision_ = d.getOrDefault<int>("writePrecision", 6);
    timePrecision_ = d.getOrDefault<int>("timePrecision", 6);
    runTimeModifiable_ = d.getOrDefault<bool>("runTimeModifiable", true);
    adjustTimeStep_ = d.getOrDefault<bool>("adjustTimeStep", false);
    maxCo_ = d.getOrDefault<double>("maxCo", 0.3);
    maxDeltaT_ = d.getOrDefault<double>("maxDeltaT", 1e30);
    outputFormat_ = d.getWordOrDefault("outputFormat", {"foam", "hdf5", "both"}, "foam");
    if (stopAt_ == StopAt::writeNow) requestStop(true);
    if (stopAt_ == StopAt::noWriteNow) requestStop(false);
}

std::string Time::timeName(double t) const {
    char buf[64];
    if (std::abs(t) < 1e-15) return "0";
    std::snprintf(buf, sizeof buf, "%.*g", timePrecision_, t);
    return buf;
}

void Time::setRestart(double t, long index, double dt) {
    time_ = t;
    index_ = index;
    if (dt > 0) deltaT_ = dt;
    if (writeControl_ == WriteControl::timeStep)
        lastWriteSlot_ = index / std::max(1L, std::lround(writeInterval_));
    else
        lastWriteSlot_ = std::lround(std::floor((t - 0.0) / writeInterval_ + 1e-9));
}

double Time::chooseDeltaT(double stable) {
    double dt = adjustTimeStep_ ? std::min(stable, maxDeltaT_) : deltaTRequested_;
    if (adjustTimeStep_ && index_ > 0) dt = std::min(dt, 1.2 * deltaT_); // no sudden growth (also after a restart)
    if (writeControl_ == WriteControl::adjustableRunTime && adjustTimeStep_) {
        const double next = (lastWriteSlot_ + 1) * writeInterval_;
        const double left = next - time_;
        if (left > 0) {
            const double nSteps = std::ceil(left / dt * (1 - 1e-12));
            dt = left / std::max(1.0, nSteps);
        }
    }
    const double toEnd = endTime_ - time_;
    if (toEnd > 0 && dt > toEnd) dt = toEnd;
    deltaT_ = dt;
    return dt;
}

void Time::increment() {
    time_ += deltaT_;
    ++index_;
    writeTime_ = false;
    switch (writeControl_) {
    case WriteControl::timeStep:
        writeTime_ = index_ % std::max(1L, std::lround(writeInterval_)) == 0;
        break;
    case WriteControl::runTime:
    case WriteControl::adjustableRunTime: {
        const long slot = std::lround(std::floor(time_ / writeInterval_ + 1e-6));
        if (slot > lastWriteSlot_) { writeTime_ = true; lastWriteSlot_ = slot; }
        break;
    }
    case WriteControl::clockTime:
    case WriteControl::cpuTime: {
        const double e = writeControl_ == WriteControl::clockTime ? elapsedClock() : elapsedCpu();
        const long slot = static_cast<long>(std::floor(e / writeInterval_));
        if (slot > lastWriteSlot_) { writeTime_ = true; lastWriteSlot_ = slot; }
        break;
    }
    }
    if (signalled()) requestStop(true);
    if (stopAt_ == StopAt::nextWrite && writeTime_) stopNow_ = true;
    if (stopNow_ && stopWrite_) writeTime_ = true;
    if (time_ >= endTime_ - 1e-9 * std::max(deltaT_, 1e-30)) writeTime_ = true; // always write the end
}

bool Time::running() const {
    return !stopNow_ && time_ < endTime_ - 1e-9 * std::max(deltaT_, 1e-30);
}

void Time::requestStop(bool write) {
    stopNow_ = true;
    stopWrite_ = write;
}

bool Time::readIfModified() {
    if (!runTimeModifiable_) return false;
    const double t = wallNow();
    if (t - lastCheck_ < 0.5) return false;
    lastCheck_ = t;
    std::error_code ec;
    auto stamp = fs::last_write_time(controlDictPath(), ec);
    if (ec || stamp == controlDictStamp_) return false;
    read();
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
