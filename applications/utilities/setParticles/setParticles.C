/*---------------------------------------------------------------------------*\
Application
    setParticles

Description
    Case preparation for sphGeoFoam, as blockMesh + setFields are for
    OpenFOAM: reads system/setParticlesDict and writes the start time folder
    (controlDict's startTime, or 0 without a controlDict) with the soil and
    wall particle clouds:

        <time>/lagrangian/soil/{positions,mass,rho,material,origId,U,sigma}
        <time>/lagrangian/walls/{positions,wallId,wallNormal,wallDistance,mass,origId[,U]}
        <time>/uniform/lagrangian/soil/cloudProperties  (dimension, particleSpacing,
                                                        materials, walls)
        constant/polyMesh   a one-cell box around the particles, where there is
                            no mesh (a blockMesh mesh is kept)
        case.foam, system/fvSchemes, system/fvSolution  (for ParaView, foamToVTK)

    The time folder is written atomically. An existing start folder is
    replaced, unless later time folders (results) exist beside it: then
    -overwrite is needed. Bad input stops it before anything is written.
    The particles are counted before they are made: more than maxParticles
    (a mistyped spacing) is an error naming the file, line and keyword, the
    count and the memory it would need. A region entirely outside the blocks
    is an error; one that selects no particle, a warning among the notes.

Usage
    setParticles [-case DIR] [-dict FILE] [-mesh] [-overwrite] [-dry-run]

    -mesh      one particle per cell of constant/polyMesh (made by blockMesh),
               cellZones -> materials; instead of vertices/blocks
    -overwrite replace the start folder even when later time folders exist
    -dry-run   check the dictionary and print the summary; write nothing

    system/setParticlesDict:

    convertToMeters 0.001;     // scales vertices, particleSpacing, regions, walls
    dimension       2;         // 2 (plane strain, x-y, z = 0) or 3
    particleSpacing 2;         // optional when the blocks give divisions
    maxParticles    5e7;       // optional: the most particles (soil + walls) to make;
                               // default what this machine's memory holds at 500 bytes
                               // each (physical memory, or the cgroup's limit), at most 2^31-1
    vertices ( (0 0 0) (200 0 0) (200 100 0) (0 100 0)
               (0 0 1) (200 0 1) (200 100 1) (0 100 1) );
    blocks   ( hex (0 1 2 3 4 5 6 7) column (100 50 1) simpleGrading (1 1 1) );
    materials { column sand; }            // zone -> material (every zone needs one)
    defaultMaterial sand;                 // optional: blocks/cells in no zone
    density   { sand 2650; }              // kg/m^3 (else constant/cloudProperties rho)
    initialStress { type geostatic; gravity (0 -9.81 0); K0 0.5; surface 0.1; }
                                          // or { type zero; }; surface in metres, optional
    regions
    (
        box       { min (..); max (..); action delete; }
        cylinder  { p1 (..); p2 (..); radius 5; action material clay; }
        sphere    { centre (..); radius 5; action setFields; fields { U (1 0 0); } }
        polygon   { points ((0 0) (10 0) (0 10)); zMin 0; zMax 1; action delete; }
        halfSpace { point (..); normal (..); action delete; invert no; }
        cylinder  { p1 (..); p2 (..); radius 5; invert yes; action wall container; }  // lattice points
                                                                // become wall particles, with the
                                                                // normal and distance of its surface
        box       { min (..); max (..); action wall blade; spacing 0.002; }  // a wall box filled at
                                                                // its own spacing (a thin blade)
        box       { min (..); max (..); action setFields;       // a linear field:
                    fields { U (0 0 0); gradU (0 2 0 0 0 0 0 0 0); origin (0 0 0); } }
    );                                                          // U + (x - origin).gradU
    walls
    {
        floor { type plane; point (0 0 0); normal (0 1 0); min (-10 -10 0); max (210 0 0);
                layers 3; density 2650; U (0 0 0); }   // overhang N: spacings beyond min/max (default: layers)
    }

    See README.md in this folder for every keyword and its rules.
\*---------------------------------------------------------------------------*/
#include "SetParticlesSummary.H"

#include "caseSetup/CaseSetup.H"
#include "io/AtomicFiles.H"
#include "core/args/ArgList.H"

#include <filesystem>
#include <iostream>

using namespace sgf;
namespace fs = std::filesystem;

namespace {

int run(int argc, char** argv) {
    ArgList args("setParticles", "Make the soil and wall particles of a sphGeoFoam case from system/setParticlesDict.",
                 {{"dict", "file", "read this dictionary instead of system/setParticlesDict"},
                  {"mesh", "", "one particle per cell of constant/polyMesh (blockMesh), cellZones -> materials"},
                  {"overwrite", "", "replace the start folder even when later time folders exist"},
                  {"dry-run", "", "check the dictionary and print the summary; write nothing"}});
    if (!args.parse(argc, argv)) return 0;
    args.printBanner();
    const fs::path caseDir = args.caseDir();
    if (!args.found("dry-run"))
        for (const fs::path& dir : {caseDir, caseDir / "constant", caseDir / "system"})
            for (const auto& name : removeStaleTemporaries(dir))
                std::cout << "Removed " << (dir / name).string() << ": left by a run that was killed\n";
    fs::path dictPath = caseDir / "system" / "setParticlesDict";
    if (args.found("dict")) {
        dictPath = args.get("dict");
        if (dictPath.is_relative() && !fs::exists(dictPath)) dictPath = caseDir / dictPath;
    }
    std::cout << "Reading " << dictPath.string() << "\n";
    const Dictionary dict = Dictionary::fromFile(dictPath);

    SetupOptions so;
    so.caseDir = caseDir;
    so.fromMesh = args.found("mesh");
    if (so.fromMesh) std::cout << "Reading the cells of " << (caseDir / "constant" / "polyMesh").string() << "\n";
    const ParticleSetup s = buildParticleSetup(dict, so);

    WriteOptions wo;
    wo.overwrite = args.found("overwrite");
    wo.dryRun = args.found("dry-run");
    const WriteReport r = writeParticleSetup(s, caseDir, wo);
    printSetupSummary(std::cout, s);
    for (const auto& n : r.notes) std::cout << "    " << n << "\n";
    if (wo.dryRun)
        std::cout << "\n-dry-run: nothing written (would write time folder " << r.timeName << ")\n";
    else
        std::cout << "\nWrote time folder " << r.timeDir.string() << ": lagrangian/soil"
                  << (s.walls.size() ? ", lagrangian/walls" : "") << ", uniform/lagrangian/soil/cloudProperties\n";
    std::cout << "\nEnd\n";
    return 0;
}

} // namespace

int main(int argc, char** argv) { return sgf::guardedMain(run, argc, argv, "Nothing was written."); }
