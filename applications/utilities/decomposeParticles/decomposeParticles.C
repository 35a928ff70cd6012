/*---------------------------------------------------------------------------*\
Application
    decomposeParticles

Description
    Split a case's particles into processor folders for a parallel run, as
    OpenFOAM's decomposePar splits a mesh: system/decomposeParDict
    (numberOfSubdomains; method simple, hierarchical or recursiveBisection)
    -> processorN/<time>/lagrangian/<cloud>/..., processorN/constant/polyMesh
    and processorN/constant/decomposition (src/parallel/ProcessorFolders.H).
    OpenFOAM's own decomposePar gives cells, not particles, to processors: on
    this suite's one-cell bounding mesh it would put every particle on one.

Usage
    decomposeParticles [-case DIR] [-time RANGE] [-latestTime] [-force] [-dict FILE]
\*---------------------------------------------------------------------------*/
#include "core/args/ArgList.H"
#include "parallel/ProcessorFolders.H"

#include <filesystem>
#include <iostream>

using namespace sgf;
namespace fs = std::filesystem;

namespace {

int run(int argc, char** argv) {
    ArgList args("decomposeParticles",
                 "Split the particles of a case's time folders into processorN folders by\n"
                 "system/decomposeParDict (numberOfSubdomains, method simple|hierarchical|recursiveBisection).",
                 {{"time", "ranges", "select times, e.g. 0 or 0:0.5 (default: every time)"},
                  {"latestTime", "", "decompose the latest time only"},
                  {"force", "", "replace processor folders already there"},
                  {"dict", "file", "read this dictionary instead of system/decomposeParDict"}});
    if (!args.parse(argc, argv)) return 0;
    args.printBanner();
    const fs::path caseDir = args.caseDir();
    const fs::path dictFile =
        args.dictFile("decomposeParDict", "numberOfSubdomains 2;\n       method recursiveBisection;");
    std::cout << "Reading " << dictFile.string() << "\n";
    const Dictionary dict = Dictionary::fromFile(dictFile);
    DecomposeOptions opt;
    opt.times = {args.get("time"), args.found("latestTime")};
    opt.force = args.found("force");
    opt.log = &std::cout;
    const DecomposeResult r = decomposeCase(caseDir, dict, opt);
    std::cout << "\nProcessors: " << r.nDomains << " (method " << dict.get<std::string>("method") << ")\n";
    std::size_t total = 0, most = 0;
    for (std::size_t k = 0; k < r.counts.size(); ++k) {
        std::cout << "    processor" << k << ": " << r.counts[k] << " particles\n";
        total += r.counts[k];
        most = std::max(most, r.counts[k]);
    }
    std::cout << "Largest share " << most << " of " << total << " (" << 100.0 * most * r.nDomains / total - 100.0
              << " % above the mean), times " << r.times.size() << "\n\nEnd\n"
              << std::endl;
    return 0;
}

} // namespace

int main(int argc, char** argv) { return sgf::guardedMain(run, argc, argv, "Nothing was written."); }
