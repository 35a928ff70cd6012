/*---------------------------------------------------------------------------*\
Application
    probeHistories

Description
    Time histories of cloud fields at probes (followed particles or fixed,
    kernel-interpolated points) over the written times, in the layout of
    OpenFOAM's probes function object:
        postProcessing/probeHistories/<firstTime>/<field>
    Settings in system/probeHistoriesDict (see src/postProcessing/ProbeHistories.H).
    A probe farther than maxDistance (default 3 particle spacings) from every
    particle is an error naming the file, line, probe and nearest particle.

Usage
    probeHistories [-case DIR] [-time RANGE] [-latestTime] [-dict FILE]
\*---------------------------------------------------------------------------*/
#include "core/args/ArgList.H"
#include "core/error/Error.H"
#include "postProcessing/ProbeHistories.H"

#include <filesystem>
#include <iostream>

using namespace sgf;
namespace fs = std::filesystem;

namespace {

int run(int argc, char** argv) {
    ArgList args("probeHistories",
                 "Histories of cloud fields at probes (particles followed by origId, or fixed points\n"
                 "interpolated with the SPH kernel) from system/probeHistoriesDict, written to\n"
                 "postProcessing/probeHistories/<firstTime>/<field>.",
                 {{"time", "ranges", "select times, e.g. 0.1 or 0:0.5 or 0.2: or 0.1,0.3"},
                  {"latestTime", "", "select the latest time only"},
                  {"dict", "file", "read this dictionary instead of system/probeHistoriesDict"}});
    if (!args.parse(argc, argv)) return 0;
    args.printBanner();

    const fs::path caseDir = args.caseDir();
    ProbeHistoriesOptions opt;
    opt.timeRange = args.get("time");
    opt.latestTime = args.found("latestTime");
    opt.log = &std::cout;
    if (args.found("time") && opt.timeRange.empty()) throw InputError("probeHistories: -time needs a range");

    const fs::path dictFile = args.dictFile("probeHistoriesDict",
                                            "fields (U displacement sigma);\n"
                                            "       probes { crest { type particle; location "
                                            "(0.1 0.2 0); } }");
    std::cout << "Reading " << dictFile.string() << "\n";
    const Dictionary dict = Dictionary::fromFile(dictFile);

    const ProbeHistoriesResult r = runProbeHistories(caseDir, dict, opt);
    std::cout << "Probes:";
    for (const auto& p : r.probes) std::cout << ' ' << p.name;
    std::cout << "\nFields:";
    for (const auto& f : r.fields) std::cout << ' ' << f.field;
    std::cout << "\n";
    if (!r.warnings.empty()) std::cout << r.warnings.size() << " warning(s), see above\n";
    std::cout << "\nEnd\n" << std::endl;
    return 0;
}

} // namespace

int main(int argc, char** argv) { return sgf::guardedMain(run, argc, argv); }
