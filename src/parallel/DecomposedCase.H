#pragma once
/*---------------------------------------------------------------------------*\
Description
    What a process of a parallel run reads of a decomposed case
    (ProcessorFolders.H): its own soil from processorN/<time>, every wall
    particle from all the processor folders (each process holds them all:
    cloud/halo/Halo.H), and the cuts. Checks that the run has as many
    processes as the case has processor folders, and that they agree.

Usage
    sgf::DecomposedCase dc = sgf::readDecomposedCase(caseDir);   // collective
    CaseClouds clouds = sgf::readDecomposedClouds(caseDir, dc, "0");
\*---------------------------------------------------------------------------*/
#include "cloud/CaseState.H"
#include "parallel/ProcessorFolders.H"

#include <filesystem>
#include <string>

namespace sgf {

struct DecomposedCase {
    ProcessorFolders folders;
    std::filesystem::path processorDir; ///< this process's processorN
};

/// The record of the processor folders, checked against the processes of the run: an InputError
/// when their number differs from -np (mpirun) or they disagree (readProcessorFolders).
DecomposedCase readDecomposedCase(const std::filesystem::path& caseDir);

/// This process's soil and every wall particle of time `timeName` (wall particles in the order
/// setParticles made them: origId -1, -2, ...).
CaseClouds readDecomposedClouds(const std::filesystem::path& caseDir, const DecomposedCase& dc,
                                const std::string& timeName);

} // namespace sgf
