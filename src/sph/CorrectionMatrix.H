#pragma once
/*---------------------------------------------------------------------------*\
Description
    The kernel gradient correction matrices of every particle, for the
    corrected momentum equation (`kernelGradientCorrection full`; Bonet & Lok
    1999, their Eq. 41 with the correction of each particle):
        B_i    = -sum_j (m_j/rho_j) r_ij (x) grad_i W_ij       (symmetric)
        dv_i/dt = sum_j m_j (P_i B_i^-1 + P_j B_j^-1) . grad_i W_ij + ...
    The pair force stays antisymmetric (i's is minus j's), so linear momentum
    is conserved; a linear stress field then has the exact divergence also
    where the support is cut (free surfaces), where the uncorrected sum gives
    about half of it. B_i^-1 is the identity where B is nearly singular (a
    particle with too few neighbours), and drawn towards I where it is large
    (limitCorrection); the pair loop's own correction of the velocity gradient
    (`yes`) uses the same inverse, without the limit.

    The matrices need the whole neighbourhood before the pair loop, so they
    take a pass of their own (particles/PairLoop.H): one sweep of the pairs
    inside the support with positions and volumes only. A ghost wall particle
    counts with the soil particle's density, as in the pair loop; a repulsive
    wall particle does not
    count (their boundary models' partners, WallContacts.H). Images take
    their source's matrix, mapped.

    The same pass gives the mean artificial-stress weight of each particle
    for `artificialStress { removeMeanField yes; }` (ArtificialStress.H; w = f^n):
        c_i = sum_j V_j w_ij r_ij^2 F_ij / sum_j V_j r_ij^2 F_ij = tr C / tr B.
\*---------------------------------------------------------------------------*/
#include "particles/NeighbourList.H"
#include "particles/PairLoop.H"
#include "particles/ParticleFields.H"
#include "sph/PackedState.H"
#include "sph/WallContacts.H"
#include "submodels/kernels/Kernel.H"

#include <algorithm>
#include <cmath>
#include <omp.h>
#include <vector>

namespace sgf {

/// B^-1 of a symmetric B (2-D: the in-plane block), or the identity where det B is below a floor
/// (B ~ I inside the body; det -> 0 at a lone particle).
template <int D> inline SymmTensor inverseCorrection(const SymmTensor& B) {
    if constexpr (D == 2) {
        const double det = B.xx * B.yy - B.xy * B.xy;
        if (!(det > 0.05)) return {1, 0, 0, 1, 0, 1};
        return {B.yy / det, -B.xy / det, 0.0, B.xx / det, 0.0, 1.0};
    } else {
        const double c00 = B.yy * B.zz - B.yz * B.yz, c01 = B.yz * B.xz - B.xy * B.zz, c02 = B.xy * B.yz - B.yy * B.xz;
        const double det = B.xx * c00 + B.xy * c01 + B.xz * c02;
        if (!(det > 0.02)) return {1, 0, 0, 1, 0, 1};
        return {c00 / det,
                c01 / det,
                c02 / det,
                (B.xx * B.zz - B.xz * B.xz) / det,
                (B.xz * B.xy - B.xx * B.yz) / det,
                (B.xx * B.yy - B.xy * B.xy) / det};
    }
}

/// Largest absolute row sum of a symmetric tensor (a Gershgorin bound of its eigenvalues).
inline double rowSumBound(const SymmTensor& B) {
    return std::max({std::abs(B.xx) + std::abs(B.xy) + std::abs(B.xz), std::abs(B.xy) + std::abs(B.yy) + std::abs(B.yz),
                     std::abs(B.xz) + std::abs(B.yz) + std::abs(B.zz)});
}

/// The corrected momentum equation multiplies a particle's stress force by B^-1: where the support
/// is nearly empty (a particle thrown off the body) B^-1 grows without bound and, in a collapse,
/// made the step unstable. B^-1 is drawn towards I so that its row-sum bound is at most
/// `maxCorrection` (4: a free surface gives about 1.5, a corner about 2, which stay as they are).
constexpr double maxCorrection = 4.0;
inline SymmTensor limitCorrection(const SymmTensor& Binv) {
    const double lambda = rowSumBound(Binv);
    if (!(lambda > maxCorrection)) return Binv;
    const double s = (maxCorrection - 1.0) / (lambda - 1.0);
    const SymmTensor I = SymmTensor::identity();
    return I + s * (Binv - I);
}

/// Binv[i] for the soil particles of each thread range; the walls count as their boundary
/// models say (a ghost with the soil particle's density, a repulsive particle not at all). With
/// weight (a pair-stress weight table) also meanWeight[i] = c_i. Without `inverse` only
/// meanWeight is made (it needs tr B alone: the mean-field artificial stress without `full`).
template <int D> void correctionMatrices(const ParticleFields& f, const std::vector<PackedParticle<D>>& p,
                                         const NeighbourList& nl, const std::vector<long>& ranges,
                                         const KernelTable& kernelF, const WallContacts& walls,
                                         std::vector<SymmTensor>& Binv, const KernelTable* weight = nullptr,
                                         std::vector<double>* meanWeight = nullptr, bool inverse = true) {
    const long wallBegin = static_cast<long>(f.nSoil), wallEnd = static_cast<long>(f.nSoil + f.nWall);
    const PackedParticle<D>* pk = p.data();
    std::vector<WallBuffers> buffers(threadCount(ranges));
    forEachCentre<D>(
        nl, ranges, [pk](long j) -> const PackedParticle<D>& { return pk[j]; }, kernelF.rc2, wallBegin, wallEnd,
        [&](long i, const PairRanges& nb) {
            const PackedParticle<D>& a = pk[i];
            double Bxx = 0, Bxy = 0, Bxz = 0, Byy = 0, Byz = 0, Bzz = 0, trC = 0;
            auto add = [&](int q, double vol) {
                const PackedParticle<D>& b = pk[nb.j[q]];
                const double r2 = nb.r2[q];
                const double rx = a.x - b.x, ry = a.y - b.y;
                double rz = 0.0;
                if constexpr (D == 3) rz = a.z - b.z;
                const double s = -vol * kernelF(r2); // -vol r (x) F r
                if (weight) trC += s * r2 * (*weight)(r2);
                if (!inverse) { // tr B only
                    Bxx += s * r2;
                    return;
                }
                Bxx += s * rx * rx;
                Bxy += s * rx * ry;
                Byy += s * ry * ry;
                if constexpr (D == 3) {
                    Bxz += s * rx * rz;
                    Byz += s * ry * rz;
                    Bzz += s * rz * rz;
                }
            };
            for (int q = 0; q < nb.soilEnd; ++q) add(q, pk[nb.j[q]].vol);
            if (nb.wallEnd > nb.soilEnd) {
                ContactCentre c;
                c.x = a.pos();
                c.v = a.vel();
                c.rho = a.rho;
                c.c = a.c;
                c.needStress = false; // volumes only
                c.needPushes = false;
                WallBuffers& buf = buffers[nb.thread];
                gatherWallContacts(walls, c, nb, buf);
                for (int q = nb.soilEnd; q < nb.wallEnd; ++q)
                    if (buf.acts[q - nb.soilEnd] & WallBuffers::partner) add(q, buf.partners[q - nb.soilEnd].vol);
            }
            for (int q = nb.wallEnd; q < nb.n; ++q) add(q, pk[nb.j[q]].vol);
            if (inverse) Binv[i] = limitCorrection(inverseCorrection<D>({Bxx, Bxy, Bxz, Byy, Byz, Bzz}));
            const double trB = Bxx + Byy + Bzz;
            if (meanWeight) (*meanWeight)[i] = trB > 0 ? trC / trB : 0.0;
        });
}

} // namespace sgf
