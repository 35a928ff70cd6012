#pragma once
/*---------------------------------------------------------------------------*\
Description
    The time folders of a case: its folders with numeric names, as OpenFOAM's
    foamListTimes lists them. Time's startFrom picks one; setParticles looks
    for later times beside its start folder; probeHistories reads them all.
\*---------------------------------------------------------------------------*/
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sgf {

/// Numeric folder names in `caseDir`, sorted by value (ties by name).
/// Hidden folders (temp folders), constant, system and non-numbers skipped.
/// Throws RunError when `caseDir` cannot be listed.
std::vector<std::pair<double, std::string>> listTimeFolders(const std::filesystem::path& caseDir);

} // namespace sgf
