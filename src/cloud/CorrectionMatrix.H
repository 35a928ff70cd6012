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
    take a pass of their own: one sweep of the pairs inside the support with
    positions and volumes only. A ghost wall particle counts with the soil
    particle's density, as in the pair loop; a repulsive wall particle does not
    count. Images take their source's matrix, mapped.

    The same pass gives the mean artificial-stress weight of each particle
    for `artificialStress { removeMeanField yes; }` (ArtificialStress.H):
        c_i = sum_j V_j f_ij^n r_ij^2 F_ij / sum_j V_j r_ij^2 F_ij = tr C / tr B.
\*---------------------------------------------------------------------------*/
#include "cloud/PackedState.H"
#include "particles/NeighbourList.H"
#include "particles/ParticleFields.H"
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

/// Binv[i] for the soil particles of each thread range; `repulsiveWall[w]` marks the walls whose
/// particles do not count. With asF (the f^n table) also asMean[i] = c_i. Without `inverse` only
/// asMean is made (it needs tr B alone: the mean-field artificial stress without `full`).
template <int D> void correctionMatrices(const ParticleFields& f, const std::vector<PackedParticle<D>>& p,
                                         const NeighbourList& nl, const std::vector<long>& ranges,
                                         const KernelTable& kernelF, const std::vector<char>& repulsiveWall,
                                         std::vector<SymmTensor>& Binv, const KernelTable* asF = nullptr,
                                         std::vector<double>* asMean = nullptr, bool inverse = true) {
    const int nSoil = static_cast<int>(f.nSoil), wallEnd = static_cast<int>(f.nSoil + f.nWall);
    const auto& off = nl.offsets();
    const int* cand = nl.candidates().data();
    const double rc2 = kernelF.rc2;
    const int nThreads = static_cast<int>(ranges.size()) - 1;
#pragma omp parallel num_threads(nThreads)
    for (int t = omp_get_thread_num(); t < nThreads; t += omp_get_num_threads())
        for (long i = ranges[t]; i < ranges[t + 1]; ++i) {
            const PackedParticle<D>& a = p[i];
            double Bxx = 0, Bxy = 0, Bxz = 0, Byy = 0, Byz = 0, Bzz = 0, trC = 0;
            for (std::size_t k = off[i]; k < off[i + 1]; ++k) {
                const int j = cand[k];
                const PackedParticle<D>& b = p[j];
                const double rx = a.x - b.x, ry = a.y - b.y;
                double rz = 0.0, r2 = rx * rx + ry * ry;
                if constexpr (D == 3) {
                    rz = a.z - b.z;
                    r2 += rz * rz;
                }
                if (!(r2 < rc2)) continue;
                double vol = b.vol;
                if (j >= nSoil && j < wallEnd) {
                    if (repulsiveWall[f.material[j]]) continue;
                    vol = b.m / a.rho;
                }
                const double s = -vol * kernelF(r2); // -vol r (x) F r
                if (asF) trC += s * r2 * (*asF)(r2);
                if (!inverse) {
                    Bxx += s * r2;
                    continue;
                } // tr B only
                Bxx += s * rx * rx;
                Bxy += s * rx * ry;
                Byy += s * ry * ry;
                if constexpr (D == 3) {
                    Bxz += s * rx * rz;
                    Byz += s * ry * rz;
                    Bzz += s * rz * rz;
                }
            }
            if (inverse) Binv[i] = limitCorrection(inverseCorrection<D>({Bxx, Bxy, Bxz, Byy, Byz, Bzz}));
            const double trB = Bxx + Byy + Bzz;
            if (asMean) (*asMean)[i] = trB > 0 ? trC / trB : 0.0;
        }
}

} // namespace sgf
