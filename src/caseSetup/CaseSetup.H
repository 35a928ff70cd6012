#pragma once
/*---------------------------------------------------------------------------*\
Description
    Case preparation for sphGeoFoam (the library behind the setParticles
    utility): turns a setParticlesDict into soil and wall particles, and writes
    the start time folder the solver reads.

        buildParticleSetup   dictionary -> particles (nothing is written; every
                             input problem is an InputError "file:line: keyword
                             'k': ..."), from blocks or, with fromMesh, from
                             the cells of constant/polyMesh
        writeParticleSetup   the start time folder (atomic), the bounding
                             mesh where there is no mesh, case.foam and the
                             system stubs; refuses to replace a start folder
                             that has later time folders beside it unless
                             overwrite is set

    The dictionary syntax is documented in
    applications/utilities/setParticles/README.md.

Usage
    const auto dict = sgf::Dictionary::fromFile(caseDir / "system" / "setParticlesDict");
    sgf::ParticleSetup s = sgf::buildParticleSetup(dict, {caseDir, false});
    sgf::writeParticleSetup(s, caseDir, {});
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "core/primitives/Vec3.H"
#include "io/CloudData.H"
#include "io/CloudGeometry.H"

#include <filesystem>
#include <string>
#include <vector>

namespace sgf {

struct ParticleSetup {
    int dim = 2;
    double dx = 0; ///< particle spacing [m]
    bool fromMesh = false; ///< particles are the cells of constant/polyMesh
    long nCandidates = 0; ///< particles before regions (lattice points or cells)

    std::vector<std::string> zoneNames; ///< zone index -> name (blocks' zones or cellZones)
    std::vector<std::string> materialNames; ///< material index -> name (materials with particles)
    std::vector<double> materialDensity; ///< kg/m^3 per material
    std::vector<std::string> wallNames; ///< wall id -> name
    std::vector<int> wallLayers; ///< per wall

    struct Soil {
        std::vector<Vec3> x;
        std::vector<double> mass, rho;
        std::vector<int> material; ///< index into materialNames
        std::vector<int> zone; ///< index into zoneNames, -1 for no zone
        std::vector<Vec3> U;
        std::vector<SymmTensor> sigma;
        std::size_t size() const { return x.size(); }
    } soil;

    struct Walls {
        std::vector<Vec3> x;
        std::vector<int> wallId;
        std::vector<Vec3> normal; ///< unit normal pointing into the soil
        std::vector<double> distance; ///< distance behind the wall plane (> 0)
        std::vector<double> mass;
        std::vector<Vec3> U;
        bool hasU = false; ///< some wall gave a velocity U
        std::size_t size() const { return x.size(); }
    } walls;

    std::vector<std::string> notes; ///< things the user should know (printed by setParticles)

    CloudData soilCloud() const; ///< cloud "soil": positions mass rho material origId U sigma
    CloudData wallsCloud() const; ///< cloud "walls": positions wallId wallNormal wallDistance mass origId [U]
    CloudGeometry geometry() const;
};

struct SetupOptions {
    std::filesystem::path caseDir = "."; ///< for -mesh (constant/polyMesh), constant/cloudProperties
    bool fromMesh = false; ///< one particle per cell of constant/polyMesh
};

/// Build the particles described by `dict` (a setParticlesDict). Throws InputError.
ParticleSetup buildParticleSetup(const Dictionary& dict, const SetupOptions& opt);

struct WriteOptions {
    bool overwrite = false; ///< replace a start folder even when later time folders exist
    bool dryRun = false; ///< check and report, write nothing
};

struct WriteReport {
    std::string timeName; ///< the start folder written
    std::filesystem::path timeDir;
    bool wroteMesh = false; ///< the one-cell bounding mesh was (re)written
    std::vector<std::string> notes;
};

/// Name of the start time folder: controlDict's startTime (formatted as the solver names
/// times, or the existing folder of that value), "0" without a controlDict.
std::string startTimeName(const std::filesystem::path& caseDir);

/// Throws InputError if <case>/<timeName> exists, later time folders exist and !overwrite.
void checkStartFolderReplaceable(const std::filesystem::path& caseDir, const std::string& timeName, bool overwrite);

/// Write the start folder and the case files (see the file comment).
WriteReport writeParticleSetup(const ParticleSetup& s, const std::filesystem::path& caseDir, const WriteOptions& opt);

} // namespace sgf
