#pragma once
/*---------------------------------------------------------------------------*\
Description
    Structure-of-arrays particle storage. Index ranges:
        [0, nSoil)                 soil (material) particles: integrated in time
        [nSoil, nSoil + nWall)     wall particles (ghost or repulsive), tagged by wallId
        [nSoil + nWall, imagesBegin())
                                   halo: copies of other processes' soil within reach
                                   (a parallel run, cloud/halo/Halo.H; none otherwise)
        [imagesBegin(), size())    images (symmetry-plane mirrors), rebuilt with the
                                   neighbour list and refreshed from their source each step
    The sums see halo particles and images as they see soil partners.
    Models add per-particle state with addScalar()/addSymmTensor(); such state is
    written with every time folder and restored on restart.
\*---------------------------------------------------------------------------*/
#include "core/primitives/Vec3.H"

#include <map>
#include <string>
#include <vector>

namespace sgf {

struct ParticleFields {
    // ---- core state (size() entries each) ----
    std::vector<Vec3> x; ///< position [m]
    std::vector<Vec3> v; ///< velocity [m/s]
    std::vector<Vec3> x0; ///< position at the start (displacement = x - x0)
    std::vector<double> m; ///< mass [kg]
    std::vector<double> rho; ///< density [kg/m^3]
    std::vector<SymmTensor> sigma; ///< Cauchy stress, tension positive [Pa]
    std::vector<int> material; ///< material index (soil), wall index (walls)
    std::vector<long> origId; ///< id at creation (follows the particle)

    // ---- rates (computed each evaluation) ----
    std::vector<Vec3> dvdt;
    std::vector<double> drhodt;
    std::vector<SymmTensor> strainRate; ///< symmetric velocity gradient
    std::vector<Vec3> spin; ///< antisymmetric part: (w_yz, w_xz, w_xy)

    // ---- images ----
    std::vector<int> imageSource; ///< for images: index of the particle mirrored
    std::vector<int> imagePlane; ///< for images: symmetry plane index

    std::size_t nSoil = 0, nWall = 0;
    std::size_t nHalo = 0; ///< after the walls (parallel runs)
    std::size_t haloBegin() const { return nSoil + nWall; }
    std::size_t imagesBegin() const { return nSoil + nWall + nHalo; }

    // ---- model-added named state (soil particles only, size nSoil) ----
    std::map<std::string, std::vector<double>> scalarState;
    std::map<std::string, std::vector<SymmTensor>> tensorState;

    std::size_t size() const { return x.size(); }

    /// Add (or find) a named scalar state field of nSoil entries, initialised to v0.
    std::vector<double>& addScalar(const std::string& name, double v0 = 0.0);
    std::vector<SymmTensor>& addSymmTensor(const std::string& name);

    /// Resize all core arrays to n (keeps contents).
    void resize(std::size_t n);
    /// Append one particle with everything else zero; returns its index.
    std::size_t append(const Vec3& pos, double mass, double density, int mat, long id);
    /// Remove particles where keep[i] is false (soil or wall ranges); halo and images are dropped.
    void compact(const std::vector<char>& keep);
};

} // namespace sgf
