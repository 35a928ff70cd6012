/*---------------------------------------------------------------------------*\
Application
    sphGeoFoam

Description
    Explicit SPH solver for soils that flow, fail and shake (docs/theory.md). Reads
    system/controlDict, constant/cloudProperties and the clouds of the start
    time folder (made by setParticles), advances the cloud and writes time
    folders that ParaView (case.foam) and foamToVTK read.

    A parallel run (docs/parallel.md): decomposeParticles, then
        mpirun -np N sphGeoFoam -parallel
    each process runs its processorN folder's soil and writes its time folders.

Usage
    sphGeoFoam [-case DIR] [-noFunctionObjects] [-parallel]
    sphGeoFoam -list kernel|materials|softening|boundaries|integrator|artificialViscosity|
                     tensileInstability|functions     (the models of a family, a line each)
\*---------------------------------------------------------------------------*/
#include "cloud/CaseState.H"
#include "cloud/RunGuards.H"
#include "cloud/RunReport.H"
#include "cloud/SphCloud.H"
#include "core/args/ArgList.H"
#include "core/selection/Families.H"
#include "core/time/Time.H"
#include "functionObjects/FunctionObject.H"
#include "io/AtomicFiles.H"
#include "parallel/DecomposedCase.H"
#include "parallel/decomposition/DecompositionMethod.H"
#include "core/Pstream/Pstream.H"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <omp.h>

using namespace sgf;
namespace fs = std::filesystem;

namespace {

/// The models of the family selected by `family` (the keyword of its SGF_REGISTER_FAMILY line), a line each.
bool listFamily(const std::string& family) {
    const ModelFamily* selected = Families::find(family);
    if (!selected) {
        std::cerr << "-list: unknown family '" << family << "'. Valid (the keywords that select the models):\n";
        for (const ModelFamily* f : Families::all()) std::cerr << "    " << f->keyword << "  (" << f->where << ")\n";
        return false;
    }
    const ModelFamily::Models models = selected->models();
    std::size_t w = 0;
    for (const auto& m : models) w = std::max(w, m.first.size());
    for (const auto& [name, what] : models) std::cout << name << std::string(w + 2 - name.size(), ' ') << what << '\n';
    return true;
}

int run(int argc, char** argv) {
    ArgList args("sphGeoFoam", "SPH solver for soils: granular flow, clays, seismic slopes.",
                 {{"noFunctionObjects", "", "do not execute functionObjects"},
                  {"list", "family", "list the models of a family and exit"},
                  {"parallel", "", "run a decomposed case on the processes of mpirun (decomposeParticles)"}});
    if (!args.parse(argc, argv)) return 0;
    if (args.found("list")) return listFamily(args.get("list")) ? 0 : 1;
    Pstream::init(argc, argv, args.found("parallel"));
    if (!Pstream::master() && !std::freopen("/dev/null", "w", stdout)) // only the master talks (errors: all)
        throw RunError("cannot quiet the output of process " + std::to_string(Pstream::rank()));
    args.printBanner();

    const fs::path caseDir = args.caseDir();
    DecomposedCase decomposed;
    if (Pstream::parallel()) {
        decomposed = readDecomposedCase(caseDir);
        std::cout << "Parallel  : " << Pstream::nProcs() << " processes (" << Pstream::library() << "), "
                  << decomposed.folders.method << " decomposition " << decomposed.folders.id << "\n\n";
    }
    const fs::path timesDir = Pstream::parallel() ? decomposed.processorDir : caseDir;
    Time runTime(caseDir, timesDir);
    if (Pstream::parallel() && Pstream::min(runTime.value()) != Pstream::max(runTime.value()))
        throw InputError(timesDir.string() + ": starts from " + runTime.startTimeName() +
                         ", another processor folder from another time (a run stopped between the processors' "
                         "writes?): remove the newer time folders, or set startFrom startTime");
    for (const fs::path& dir : {caseDir, caseDir / "constant", caseDir / "system", timesDir})
        for (const auto& name : removeStaleTemporaries(dir))
            std::cout << "Removed " << (dir / name).string() << ": left by a run that was killed\n";
    std::cout << "Create time: starting from " << runTime.startTimeName() << ", endTime " << runTime.endTime() << "\n";
    const Dictionary props = Dictionary::fromFile(caseDir / "constant" / "cloudProperties");
    CaseClouds clouds = Pstream::parallel() ? readDecomposedClouds(caseDir, decomposed, runTime.startTimeName())
                                            : readCaseClouds(caseDir, runTime.startTimeName());
    // errors about the particle data itself (not a dictionary line) name the folder they came from
    auto makeCloud = [&]() {
        try {
            return std::make_unique<SphCloud>("soil", props, clouds.geometry, clouds.soil,
                                              clouds.hasWalls ? &clouds.walls : nullptr);
        } catch (const InputError& e) {
            const std::string m = e.what();
            const bool aboutParticles =
                m.rfind("cloud field", 0) == 0 || m.rfind("particle ", 0) == 0 || m.rfind("wall particle", 0) == 0;
            if (!aboutParticles) throw; // dictionary errors already name file and line
            throw InputError((timesDir / runTime.startTimeName() / "lagrangian").string() + ": " + m +
                             " (written by setParticles; rerun it, or check the folder)");
        }
    };
    const std::unique_ptr<SphCloud> cloudPtr = makeCloud();
    SphCloud& cloud = *cloudPtr;
    if (Pstream::parallel()) { // the cuts of the processor folders; refitted by decomposeParDict's method
        const fs::path dictFile = caseDir / "system" / "decomposeParDict";
        if (!fs::exists(dictFile))
            throw InputError("cannot find " + dictFile.string() +
                             ": a parallel run refits its cuts with the decomposition's method (the one "
                             "decomposeParticles used)");
        const Dictionary decomposeDict = Dictionary::fromFile(dictFile);
        if (numberOfSubdomains(decomposeDict) != Pstream::nProcs())
            decomposeDict.error("numberOfSubdomains",
                                "numberOfSubdomains " + std::to_string(numberOfSubdomains(decomposeDict)) +
                                    " is not the " + std::to_string(Pstream::nProcs()) +
                                    " processor folders the case was decomposed into");
        cloud.setParallel(
            decomposed.folders.partition,
            [decomposeDict](const std::vector<Vec3>& x) { return decompose(decomposeDict, x).partition; },
            maxImbalance(decomposeDict));
    }
    const RestartInfo restart = readRestartInfo(timesDir / runTime.startTimeName());
    if (restart.found) {
        runTime.setRestart(restart.value, restart.index, restart.deltaT);
        cloud.setIntegratorMemory(restart.integratorMemory);
    }
    if (!restart.found) // the particles as setParticles made them
        for (const auto& line : cloud.densityNotes()) std::cout << "Cloud " << cloud.name() << ": " << line << "\n";
    const auto& f = cloud.fields();
    std::cout << "Cloud soil: " << Pstream::sum(static_cast<long>(f.nSoil)) << " particles, " << f.nWall
              << " wall particles, " << cloud.dim() << "-D, dx " << cloud.geometry().spacing << " m, h " << cloud.h()
              << " m\n"
              << "Interaction loop: " << cloud.loopVariant() << "\n";

    FunctionObjectContext ctx{caseDir, runTime.startTimeName(), &cloud};
    const bool fo = !args.found("noFunctionObjects");
    FunctionObjectList functions(fo ? runTime.controlDict().findDict("functions") : nullptr, ctx);
    for (const auto& line : cloud.surfaceLoadNotes()) std::cout << "Cloud " << cloud.name() << ": " << line << "\n";
    for (const auto& line : cloud.wallNotes()) std::cout << "Cloud " << cloud.name() << ": " << line << "\n";
    if (functions.size()) {
        std::cout << "Function objects:";
        for (const auto& n : functions.names()) std::cout << ' ' << n;
        std::cout << "\n";
    }
    StateWriter writer(runTime, cloud);
    Time::installSignalHandlers();
    std::cout << "\nStarting time loop\n" << std::endl;

    const double t0 = runTime.value();
    long steps = 0;
    double lastReport = -1e30;
    std::string limiter;
    // for the first time step estimate (every process: a parallel run's first evaluation is collective)
    if ((f.nSoil > 0 || Pstream::parallel()) && !cloud.ratesValid()) cloud.computeRates();
    RunGuards guards(runTime, cloud);
    double stable = guards.stableDeltaT(limiter);
    if (!runTime.running())
        std::cout << "Nothing to run: the start time " << runTime.startTimeName() << " is the end time\n";
    while (runTime.running()) {
        // controlDict edits (runTimeModifiable) act on this step: a new endTime clips it and
        // stopAt writeNow makes it a write time
        try {
            if (runTime.readIfModified())
                std::cout << "Re-read " << runTime.controlDictPath().string() << ": endTime " << runTime.endTime()
                          << std::endl;
        } catch (const InputError& e) {
            std::cout << "Warning: controlDict changed but cannot be read, keeping the old settings:\n  " << e.what()
                      << std::endl;
        }
        const double dt = runTime.chooseDeltaT(stable);
        if (!runTime.adjustTimeStep() && dt > stable * 1.0001 && steps == 0)
            std::cout << "Warning: deltaT " << dt << " exceeds the stable step " << stable << " (" << limiter
                      << " limit); consider adjustTimeStep yes\n";
        for (const auto& w : cloud.evolve(runTime.value(), dt))
            std::cout << "Time = " << runTime.timeName() << ": wall '" << w << "' removed" << std::endl;
        runTime.increment();
        ++steps;
        // the new state is checked before anything writes it: a diverged state never
        // becomes a time folder (the last one written stays the latest time)
        stable = guards.stableDeltaT(limiter);
        if (fo) functions.execute(runTime.value(), runTime.timeIndex());
        if (runTime.writeTime()) {
            guards.checkBeforeWrite();
            std::string note;
            const std::string name = runTime.writeName(&note);
            if (!note.empty()) std::cout << note << std::endl;
            const auto dir = writer.write(runTime, name);
            std::cout << "    Writing " << dir.filename().string() << std::endl;
            for (const auto& old : runTime.recordWrite(dir.filename().string())) fs::remove_all(timesDir / old);
        }
        const double clock = runTime.elapsedClock();
        if (clock - lastReport >= 5.0 || !runTime.running()) {
            lastReport = clock;
            printProgress(runTime, t0, dt, limiter, cloud, steps);
        }
        if (Time::signalled() && !runTime.running())
            std::cout << "Signal received: wrote time " << runTime.timeName() << " and stopping" << std::endl;
    }

    printRunSummary(cloud, steps, runTime.elapsedClock());
    if (Pstream::parallel()) { // what the decomposition costs: the processes' shares, halo, migration, messages
        const std::vector<double> mine{double(f.nSoil), double(cloud.halo().nReceived()), double(cloud.nMigrated()),
                                       Pstream::commSeconds()};
        std::cout << "Parallel: rebalanced " << cloud.nRebalances() << " times (maxImbalance of decomposeParDict)\n";
        const std::vector<double> all = Pstream::allGather(mine);
        std::cout << "Parallel: soil, halo received, migrated, seconds in exchanges and reductions per process:";
        for (int r = 0; r < Pstream::nProcs(); ++r)
            std::printf("%s %.0f %.0f %.0f %.2f", r ? " |" : "", all[4 * r], all[4 * r + 1], all[4 * r + 2],
                        all[4 * r + 3]);
        std::cout << std::flush;
        std::printf("\n");
    }
    std::printf("ExecutionTime = %.2f s  ClockTime = %.0f s\n\nEnd\n", runTime.elapsedCpu(), runTime.elapsedClock());
    return 0;
}

} // namespace

int main(int argc, char** argv) { return sgf::guardedMain(run, argc, argv); }
