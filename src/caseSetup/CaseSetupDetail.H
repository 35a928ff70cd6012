#pragma once
/*---------------------------------------------------------------------------*\
Description
    Internals of src/caseSetup shared by its .C files: particle candidates
    before regions, the block lattice, polyMesh cells, regions, walls and
    the initial stress. Not for use outside src/caseSetup (and its tests).
\*---------------------------------------------------------------------------*/
#include "caseSetup/CaseSetup.H"

#include <filesystem>
#include <string>
#include <vector>

namespace sgf::caseSetupDetail {

/// Throw "pos: keyword 'key' in 'scope': msg" (the Dictionary message format).
[[noreturn]] void failAt(const SourcePos& pos, const std::string& key, const std::string& scope,
                         const std::string& msg);

/// "(x y z)" with up to 6 significant digits.
std::string str(const Vec3& v);
std::string num(double v);

// ---- ParticleBudget.C ----
/// Memory per particle (soil or wall) of setParticles (its arrays and the written clouds: about
/// 450 bytes measured) and of the solver (neighbour lists, rates, model state: about 1400 bytes
/// in 2-D, up to 2800 per soil particle in 3-D); maximum resident sizes from /usr/bin/time -v at
/// two spacings of tutorials/granularColumn2D and rectangularColumn/threeD.
constexpr int kSetupBytesPerParticle = 500;
constexpr int kSolverBytesPerParticle = 3000;
/// Physical memory of the machine [bytes], or the cgroup's limit when smaller (0: unknown).
double machineMemoryBytes();
/// The most particles (soil and walls) one setup may make, and those counted so far. Each part
/// counts what it will make (an upper bound) before it allocates it.
struct ParticleBudget {
    double limit = 0; ///< particles
    std::string limitText; ///< where the limit comes from, for messages
    bool userLimit = false;
    double used = 0; ///< particles counted so far
    /// Count n more particles that `what` ("the blocks make ...") makes. Returns the error
    /// message when the total passes the limit or n is not a count, else "".
    std::string add(double n, const std::string& what);
};
/// `maxParticles N;` of d, else what the machine's memory holds at kSetupBytesPerParticle
/// (at most 2^31 - 1: the solver's particle indices are 32-bit).
ParticleBudget particleBudget(const Dictionary& d);

/// Particles before regions: one per lattice point (block cell) or mesh cell.
struct Candidates {
    std::vector<Vec3> x;
    std::vector<double> volume; ///< cell volume [m^3] (2-D: area [m^2] times 1 m)
    std::vector<int> zone; ///< index into zoneNames, -1 = no zone
    std::vector<int> source; ///< block index (blocks) or cell index (mesh)
    std::vector<std::string> zoneNames;
    std::vector<SourcePos> zonePos; ///< where each zone was named (blocks), for messages
    double dx = 0; ///< particle spacing [m]
    Vec3 latticeRef; ///< one lattice point (walls line up with it)
    Vec3 domainLo, domainHi; ///< bounding box of the blocks' vertices or the mesh's points (2-D: z = 0)
    std::string what; ///< "block" or "cell" (for messages)
    std::size_t size() const { return x.size(); }
};

// ---- BlockLattice.C ----
/// The lattice of `blocks` over `vertices` (scaled by `scale`). `spacing` > 0 is the
/// particleSpacing [m] (0: from the divisions). Throws InputError (inverted or
/// overlapping blocks, inconsistent spacing, bad lists, more lattice points than the budget).
Candidates buildBlockLattice(const Dictionary& d, int dim, double scale, double spacing, ParticleBudget& budget);

// ---- PolyMeshCells.C ----
struct PolyMeshCells {
    std::vector<Vec3> centre;
    std::vector<double> volume;
    std::vector<int> zone; ///< -1 = in no cellZone
    std::vector<std::string> zoneNames;
    Vec3 lo, hi; ///< bounding box of the points
};
/// Read the ascii files of <case>/constant/polyMesh (points, faces, owner, neighbour,
/// cellZones if present); cell centres and volumes by the face-pyramid method.
PolyMeshCells readPolyMeshCells(const std::filesystem::path& polyMeshDir);
/// Candidates from the mesh cells (2-D: z = 0, volume = area * 1 m).
Candidates meshCandidates(const std::filesystem::path& caseDir, const Dictionary& d, int dim, double scale,
                          double spacing, std::vector<std::string>& notes);

// ---- Regions.C ----
/// Per-candidate outcome of the regions.
struct RegionResult {
    std::vector<char> keep;
    std::vector<int> material; ///< index into materialNames (-1: the zone's)
    std::vector<Vec3> U;
    std::vector<int> wall; ///< index into wallNames for lattice points made wall particles (-1: none)
    /// Unit normal into the soil and distance to the region's surface of each wall particle
    /// (lattice points, then per extra wall); zero for a polygon (no surface computed).
    std::vector<Vec3> wallNormal;
    std::vector<double> wallDistance;
    std::vector<Vec3> extraWallNormal;
    std::vector<double> extraWallDistance;
    /// Wall particles of box regions with their own `spacing` (not lattice points): position,
    /// volume and index into wallNames.
    std::vector<Vec3> extraWallX;
    std::vector<double> extraWallVolume;
    std::vector<int> extraWall;
    std::vector<std::string> wallNames; ///< walls made by regions (action wall <name>), in order
    std::vector<std::string> materialNames; ///< materials named by regions, in order
    /// A line per region: "region 0 (box) delete: 120 particles", or a warning naming the
    /// region and its line when it selects no particle (it may be meant: not an error).
    std::vector<std::string> notes;
};
/// A region that lies entirely outside the domain (c.domainLo/Hi) is an InputError; one filled at
/// its own spacing (it makes its own particles) and an inverted one may. Regions filled at their
/// own spacing count their cells in `budget` before they are filled.
RegionResult applyRegions(const Dictionary& d, const Candidates& c, int dim, double scale, ParticleBudget& budget);

/// Sub-dictionaries of a list entry `key ( word { ... } word { ... } )`, each
/// with its entries' real file positions; `types` receives the words.
std::vector<Dictionary> dictList(const Dictionary& d, const std::string& key, std::vector<std::string>& types,
                                 std::vector<SourcePos>& typePos);

// ---- Walls.C ----
/// Wall particles of `walls { ... }` (d may lack it: no walls); each wall counts its particles
/// in `budget` before it makes them.
void buildWalls(const Dictionary& d, int dim, double scale, const Candidates& lattice, double defaultDensity,
                ParticleBudget& budget, ParticleSetup& s);

// ---- InitialStress.C ----
/// sigma of the soil particles from `initialStress` (zero when absent).
void initialStress(const Dictionary& d, const std::filesystem::path& caseDir, ParticleSetup& s);

} // namespace sgf::caseSetupDetail
