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

#include <vector>

namespace sgf {

struct WallContacts {
    std::vector<const BoundaryModel*> models; ///< by wall id
    WallParticles particles;
    const int* wallOf = nullptr; ///< wall id by particle index (ParticleFields::material)
    bool any() const { return !models.empty(); }
};

/// Per-thread buffers of one centre's wall partners and pushes.
struct WallBuffers {
    std::vector<WallPartner> partners;
    std::vector<Vec3> pushes;
    void reserve(std::size_t n) {
        if (partners.size() < n) {
            partners.resize(n);
            pushes.resize(n);
        }
    }
};

/// For each run of one wall among nb's wall partners: onPartners(first, end, partner*) when
/// the wall's particles enter the sums, onPushes(first, end, push*) when they push.
template <class OnPartners, class OnPushes>
inline void forEachWallContact(const WallContacts& walls, const ContactCentre& a, const PairRanges& nb,
                               WallBuffers& buf, OnPartners&& onPartners, OnPushes&& onPushes) {
    buf.reserve(static_cast<std::size_t>(nb.wallEnd - nb.soilEnd));
    forEachWallRun(
        nb, [&](int j) { return walls.wallOf[j]; },
        [&](int w, int q, int e) {
            const BoundaryModel& m = *walls.models[w];
            if (m.partners(a, walls.particles, nb.j + q, e - q, buf.partners.data()))
                onPartners(q, e, buf.partners.data());
            if (m.pushes(a, walls.particles, nb.j + q, nb.r2 + q, e - q, buf.pushes.data()))
                onPushes(q, e, buf.pushes.data());
        });
}

} // namespace sgf
