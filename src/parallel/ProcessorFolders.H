#pragma once
/*---------------------------------------------------------------------------*\
Description
    A decomposed case, as OpenFOAM lays it out (docs/parallel.md):

        <case>/processorN/constant/polyMesh        the case's bounding mesh
        <case>/processorN/constant/decomposition   this file's record (below)
        <case>/processorN/<time>/lagrangian/<cloud>/{positions,<fields>}
        <case>/processorN/<time>/uniform/...        as the serial time folder

    decomposeCase fits system/decomposeParDict's method to the particles of
    the first selected time (every cloud but `walls`), and gives every particle
    of every cloud and selected time to the processor whose part of the cuts
    holds it. The field files are split element by element (ListRecords.H), so
    reconstructCase, which merges the processors' particles in the order
    setParticles numbered them (origId 0, 1, 2, ... of the soil; -1, -2, ...
    of the wall particles), gives back the serial files byte for byte.

    The record (constant/decomposition) holds numberOfSubdomains, this
    processor's index, the method, the cuts (Partition.H) and an id that the
    cuts determine: processor folders with different ids, a missing or extra
    processor folder, or a count that differs from the folders found are
    errors naming the folder.

    Writing: every processor folder is built hidden and moved into place when
    all are complete (io/AtomicFiles.H); folders already there are an error
    unless `force` (OpenFOAM's -force), and a reconstructed time folder
    appears whole.

Usage
    sgf::decomposeCase(caseDir, sgf::Dictionary::fromFile(caseDir / "system/decomposeParDict"), {});
    sgf::reconstructCase(caseDir, {});
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "parallel/decomposition/Partition.H"

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace sgf {

struct TimeSelection {
    std::string range; ///< -time ranges ("" = every time)
    bool latestTime = false;
};

struct DecomposeOptions {
    TimeSelection times;
    bool force = false; ///< replace processor folders already there
    std::ostream* log = nullptr;
};

struct DecomposeResult {
    int nDomains = 0;
    std::vector<std::string> times;
    std::vector<std::size_t> counts; ///< particles per processor (the fitted clouds, first time)
};

struct ReconstructOptions {
    TimeSelection times;
    bool newTimes = false; ///< only times the case does not have yet
    std::ostream* log = nullptr;
};

struct ReconstructResult {
    int nDomains = 0;
    std::vector<std::string> times; ///< the times written
};

/// The record of a decomposed case's processor folders, checked across them.
struct ProcessorFolders {
    int nDomains = 0;
    std::string method, id;
    Partition partition;
};

DecomposeResult decomposeCase(const std::filesystem::path& caseDir, const Dictionary& decomposeParDict,
                              const DecomposeOptions& opt);
ReconstructResult reconstructCase(const std::filesystem::path& caseDir, const ReconstructOptions& opt);

/// Read and check <case>/processor*/constant/decomposition: an InputError naming the folder when none
/// is there, one is missing, holds another decomposition or is not the index its name says.
ProcessorFolders readProcessorFolders(const std::filesystem::path& caseDir);

/// The processorN folders of a case, by N.
std::vector<std::filesystem::path> listProcessorFolders(const std::filesystem::path& caseDir);

} // namespace sgf
