/*---------------------------------------------------------------------------*\
Application
    reconstructParticles

Description
    Merge the processor folders of a decomposed case back into its time
    folders, as OpenFOAM's reconstructPar does for fields: each cloud's
    particles in the order of their origId, every field file element by
    element (a decompose-reconstruct round trip gives the serial files byte
    for byte; src/parallel/ProcessorFolders.H). OpenFOAM's reconstructPar
    needs the cell addressing of a decomposed mesh, which a particle
    decomposition has none of.

Usage
    reconstructParticles [-case DIR] [-time RANGE] [-latestTime] [-newTimes]
\*---------------------------------------------------------------------------*/
#include "core/args/ArgList.H"
#include "parallel/ProcessorFolders.H"

#include <iostream>

using namespace sgf;

namespace {

int run(int argc, char** argv) {
    ArgList args("reconstructParticles", "Merge processorN/<time> folders back into the case's <time> folders.",
                 {{"time", "ranges", "select times, e.g. 0.5 or 0:0.5 (default: every time)"},
                  {"latestTime", "", "reconstruct the latest time only"},
                  {"newTimes", "", "only times the case does not have yet"}});
    if (!args.parse(argc, argv)) return 0;
    args.printBanner();
    ReconstructOptions opt;
    opt.times = {args.get("time"), args.found("latestTime")};
    opt.newTimes = args.found("newTimes");
    opt.log = &std::cout;
    const ReconstructResult r = reconstructCase(args.caseDir(), opt);
    std::cout << "\nReconstructed " << r.times.size() << " time(s) from " << r.nDomains << " processors\n\nEnd\n"
              << std::endl;
    return 0;
}

} // namespace

int main(int argc, char** argv) { return sgf::guardedMain(run, argc, argv); }
