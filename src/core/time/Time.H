#pragma once
/*---------------------------------------------------------------------------*\
Description
    Run control from system/controlDict, with OpenFOAM's semantics:
        startFrom  startTime | latestTime | firstTime;   startTime 0;
        stopAt     endTime | writeNow | noWriteNow | nextWrite;   endTime 1;
        deltaT 1e-5;  adjustTimeStep yes;  maxCo 0.3;  maxDeltaT 1;
        writeControl timeStep | runTime | adjustableRunTime | clockTime | cpuTime;
        writeInterval 0.05;  purgeWrite 0;
        writeFormat ascii | binary;  writePrecision 6;  timePrecision 6;
        runTimeModifiable yes;       // controlDict re-read when it changes
        functions { ... }
    SIGINT/SIGTERM request "write now and stop" (checked every step).

    Guards against a run that cannot end or has diverged (docs/reliability.md):
        minDeltaT      1e-9;   // stop when the stable step falls below it
                               // (default 1e-8 (endTime - startTime): 1e8 steps)
        minDeltaTRatio 1e-3;   // stop when it falls below this fraction of the run's
                               // first stable step (a blow-up)
        maxSpeed       20;     // stop when a soil particle is faster [m/s] (default
                               // from the case's scales: SphCloud::speedBound)
        maxKineticEnergy 100;  // stop when the soil's kinetic energy is larger [J]
                               // (default SphCloud::kineticEnergyBound)

    Write times are counted, not summed: the k-th write of runTime and
    adjustableRunTime is at k writeInterval, and a step that ends on a write or
    on endTime ends exactly there, so a run stopped at any write time and
    restarted takes the same steps as one that went straight through. A time
    name that would collide with the start time's or the last write's gets more
    digits (as OpenFOAM grows timePrecision).
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"

#include <filesystem>
#include <string>
#include <vector>

namespace sgf {

class Time {
public:
    enum class WriteControl { timeStep, runTime, adjustableRunTime, clockTime, cpuTime };
    enum class StopAt { endTime, writeNow, noWriteNow, nextWrite };

    /// Reads system/controlDict and chooses the start time folder.
    explicit Time(const std::filesystem::path& caseDir);
    /// A run whose time folders are in `timesDir` (a parallel run's processorN), its system/ in caseDir.
    Time(const std::filesystem::path& caseDir, const std::filesystem::path& timesDir);

    const std::filesystem::path& caseDir() const { return caseDir_; }
    /// Where the time folders are: the case, or a parallel run's processorN.
    const std::filesystem::path& timesDir() const { return timesDir_; }
    const Dictionary& controlDict() const { return controlDict_; }
    std::filesystem::path controlDictPath() const { return caseDir_ / "system" / "controlDict"; }

    double value() const { return time_; }
    long timeIndex() const { return index_; }
    double deltaT() const { return deltaT_; }
    double endTime() const { return endTime_; }
    double startTime() const { return startTime_; }
    const std::string& startTimeName() const { return startTimeName_; }
    std::string timeName() const { return timeName(time_); }
    std::string timeName(double t) const;

    bool adjustTimeStep() const { return adjustTimeStep_; }
    double maxCo() const { return maxCo_; }
    /// Floor of the stable step [s] (minDeltaT, or its default from the run's span).
    double minDeltaT() const;
    double minDeltaTRatio() const { return minDeltaTRatio_; }
    /// maxSpeed [m/s]; 0 when not set (the cloud's bound applies).
    double maxSpeed() const { return maxSpeed_; }
    /// maxKineticEnergy [J]; 0 when not set (the cloud's bound applies).
    double maxKineticEnergy() const { return maxKineticEnergy_; }
    bool binary() const { return binary_; }
    int writePrecision() const { return writePrecision_; }
    const std::string& outputFormat() const { return outputFormat_; } ///< foam | hdf5 | both

    /// Restore time, index and step from a restart (uniform/time).
    void setRestart(double t, long index, double dt);

    /// Choose the next step: `stable` from the cloud; honours maxDeltaT, deltaT when not
    /// adjusting, and the next write time for adjustableRunTime. Returns the step.
    double chooseDeltaT(double stable);
    /// Advance the time by the chosen step; decides whether this is a write time.
    void increment();
    /// True while the run should continue.
    bool running() const;
    /// True when the state should be written after this step.
    bool writeTime() const { return writeTime_; }
    /// Name of the time folder to write now: timeName(), with more digits (kept for the
    /// rest of the run) when it would equal the start time's or the last write's name;
    /// `note` says so. Throws RunError when 17 digits cannot tell them apart.
    std::string writeName(std::string* note = nullptr);
    /// Name of this run's last write ("" before the first).
    const std::string& lastWriteName() const { return lastWriteName_; }
    /// Signals, stopAt writeNow/noWriteNow edits: ask to stop (writing or not).
    void requestStop(bool write);

    /// Re-read controlDict if it changed on disk (runTimeModifiable); returns true if re-read.
    bool readIfModified();
    /// Time folders written by this run (for purgeWrite); returns folders to delete.
    std::vector<std::string> recordWrite(const std::string& name);

    double elapsedClock() const;
    double elapsedCpu() const;

    /// Install SIGINT/SIGTERM handlers that call requestStop(true) at the next step.
    static void installSignalHandlers();
    static bool signalled();

private:
    void read();
    bool reachedEnd() const;
    void checkSteps() const; ///< a fixed deltaT not below minDeltaT, at most 1e7 writes
    /// Time of the k-th write slot (k writeInterval, computed the same way everywhere).
    double slotTime(long k) const;
    std::filesystem::path caseDir_, timesDir_;
    Dictionary controlDict_;
    std::filesystem::file_time_type controlDictStamp_;
    double time_ = 0, startTime_ = 0, endTime_ = 0, deltaT_ = 0, deltaTRequested_ = 0;
    double maxCo_ = 0.3, maxDeltaT_ = 1e30, writeInterval_ = 1;
    double minDeltaT_ = 0, minDeltaTRatio_ = 1e-3, maxSpeed_ = 0, maxKineticEnergy_ = 0; ///< 0: the default
    double target_ = 0; ///< the write or end time this step ends on exactly, when landing_
    bool landing_ = false;
    bool targetIsEnd_ = false; ///< target_ is endTime (or the write time within round-off of it)
    bool endLanded_ = false; ///< a step landed on it
    std::string lastWriteName_;
    long index_ = 0;
    std::string startTimeName_;
    WriteControl writeControl_ = WriteControl::timeStep;
    StopAt stopAt_ = StopAt::endTime;
    bool adjustTimeStep_ = false, runTimeModifiable_ = true, binary_ = false;
    int writePrecision_ = 6, timePrecision_ = 6, purgeWrite_ = 0;
    std::string outputFormat_ = "foam";
    bool writeTime_ = false, stopNow_ = false, stopWrite_ = true;
    long lastWriteSlot_ = 0;
    double clock0_ = 0, cpu0_ = 0, lastCheck_ = 0;
    std::vector<std::string> written_;
};

} // namespace sgf
