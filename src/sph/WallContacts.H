#pragma once
/*---------------------------------------------------------------------------*\
Description
    The walls as every pair sum sees them: the boundary model of each wall id
    and the wall particles' data. For a centre and a run of neighbouring
    particles of one wall (particles/PairLoop.H, forEachWallRun) the model
    gives their partners in the SPH sums and their pushes (BoundaryModel.H).
    The cloud knows no wall model by name; a sum knows no more than this.
\*---------------------------------------------------------------------------*/
#include "particles/PairLoop.H"
#include "submodels/boundaryModels/BoundaryModel.H"

#include <algorithm>
#include <omp.h>
#include <vector>

namespace sgf {

struct WallContacts {
    std::vector<const BoundaryModel*> models; ///< by wall id
    WallParticles particles;
    const int* wallOf = nullptr; ///< wall id by particle index (ParticleFields::material)
};

/// Per-thread buffers of one centre's wall partners and pushes, by wall candidate
/// (k = q - soilEnd for the partner q of PairRanges).
struct WallBuffers {
    std::vector<WallPartner> partners;
    std::vector<Vec3> pushes;
    std::vector<unsigned char> acts; ///< bit 1: partners[k] enters the sums; bit 2: pushes[k] pushes
    static constexpr unsigned char partner = 1, push = 2;
};

/// Buffers for every thread a pair loop over `ranges` may run on.
inline std::size_t threadCount(const std::vector<long>& ranges) {
    return static_cast<std::size_t>(std::max<int>({1, static_cast<int>(ranges.size()) - 1, omp_get_max_threads()}));
}

/// The walls' contacts with the centre a: for each wall candidate of nb (a run of one wall at a
/// time) its partner and its push, as its boundary model gives them. A sum then goes through
/// the wall candidates in order with the buffers (its accumulators stay its own: nothing of
/// the sum is passed to the models).
void gatherWallContacts(const WallContacts& walls, const ContactCentre& a, const PairRanges& nb, WallBuffers& buf);

} // namespace sgf
