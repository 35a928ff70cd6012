#pragma once
/*---------------------------------------------------------------------------*\
Description
    OpenFOAM lagrangian output and input of a CloudData, in the layout that
    ParaView 5.11's OpenFOAM reader and ESI v1912 foamToVTK read
    (docs/fileFormats.md):

        <case>/case.foam
        <case>/constant/polyMesh/{points,faces,owner,neighbour,boundary}
        <case>/<time>/lagrangian/<cloud>/positions      Cloud<passiveParticle>
        <case>/<time>/lagrangian/<cloud>/<field>        label/scalar/vector/
                                                        symmTensorField
        <case>/<time>/uniform/lagrangian/<cloud>/cloudProperties
                                                        geometry positions;

    positions are Cartesian `(x y z) celli` with celli = 0 (the one-cell
    bounding mesh). Binary files: `format binary; arch "LSB;label=32;
    scalar=64";`, fields `N\n(` raw `)`, positions `N\n(\n` then per particle
    `(` 3 doubles + int32 `)` `\n`, then `)`. Ascii numbers use %.*g with
    WriteFormat::precision; 17 round-trips doubles exactly.

    Atomic writing: writeFoamCloud writes plain files; put it inside a
    TimeFolderTransaction (io/AtomicFiles.H) so a time folder appears whole
    (written in place, files of fields no longer in the cloud would stay).

Usage
    sgf::TimeFolderTransaction tx(caseDir, "0.5");
    sgf::writeFoamCloud(tx.dir(), cloud, {true, 6}, "0.5");
    tx.commit();
    sgf::CloudData back = sgf::readFoamCloud(caseDir / "0.5", "soil");
\*---------------------------------------------------------------------------*/
#include "io/AtomicFiles.H"
#include "io/CloudData.H"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sgf {

struct WriteFormat {
    bool binary = false;
    int precision = 6; ///< significant digits in ascii (%.*g); 17 = exact
};

/// Write cloud `c` below `timeDir` (created if missing). `timeName` goes into
/// the headers' `location`; empty -> the folder name of `timeDir` (a
/// TimeFolderTransaction temp name is recognised). Throws RunError on I/O
/// failure or a label outside int32.
void writeFoamCloud(const std::filesystem::path& timeDir, const CloudData& c, const WriteFormat& f,
                    const std::string& timeName = "");

/// Read `<timeDir>/lagrangian/<cloudName>`: positions and every field file in
/// the folder whose class is labelField, scalarField, vectorField or
/// symmTensorField (other classes, hidden files and `*~` are skipped). Fields
/// of each kind are sorted by name. ascii/binary from each header. Throws
/// InputError naming the file (and line, ascii) on malformed input, a missing
/// positions file or a field whose length differs from positions.
CloudData readFoamCloud(const std::filesystem::path& timeDir, const std::string& cloudName);

/// One-cell hex mesh `lo`..`hi` in <case>/constant/polyMesh (patch `walls`),
/// replaced atomically. A zero-thickness direction (2-D runs) is padded to
/// half the largest extent (or 1). Throws InputError if hi < lo.
void writeBoundingMesh(const std::filesystem::path& caseDir, Vec3 lo, Vec3 hi);

/// Bounding box of the positions of `clouds`, grown by `pad` times its
/// largest extent on every side (foamToVTK snaps outside particles).
std::pair<Vec3, Vec3> paddedBoundingBox(const std::vector<const CloudData*>& clouds, double pad = 0.05);

/// Create an empty <case>/case.foam if there is none (ParaView opens it).
void writeCaseFoam(const std::filesystem::path& caseDir);

/// Create system/fvSchemes and system/fvSolution stubs (empty sub-dicts) if
/// absent: foamToVTK needs them. system/controlDict is the case's own.
void writeFoamSystemStubs(const std::filesystem::path& caseDir);

} // namespace sgf
