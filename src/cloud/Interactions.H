#pragma once
/*---------------------------------------------------------------------------*\
Description
    The one SPH interaction loop (docs/theory.md §2), compiled per scene: the
    dimension and the terms a case switches on are template parameters, so an
    inviscid scene has no viscosity code and a scene without ghost or repulsive
    walls has no wall branch in the loop that runs.
        drho_i/dt = sum_j m_j (v_i - v_j) . grad_i W_ij
        dv_i/dt   = sum_j m_j (sigma_i/rho_i^2 + sigma_j/rho_j^2 - Pi_ij I
                               + f_ij^n (R_i + R_j)) . grad_i W_ij + g
        L_i       = sum_j (m_j/rho_j) (v_j - v_i) (x) grad_i W_ij
        strain rate = sym(L), spin = skew(L)
    With the kernel gradient correction (Bonet & Lok 1999; Randles & Libersky
    1996) L is multiplied by B^-1, B = -sum_j (m_j/rho_j) r_ij (x) grad_i W_ij,
    which makes the velocity gradient exact for a linear field also where the
    support is cut (free surfaces): the outer fibres of a bent beam then take
    their full strain. The momentum equation stays in its conservative form,
    unless `kernelGradientCorrection full` asks for the corrected one
    (CorrectionMatrix.H): then the stress term is
        sum_j m_j (P_i B_i^-1 + P_j B_j^-1) . grad_i W_ij
    with the matrices of a pass before the loop; artificial stress and
    viscosity stay uncorrected. The same pass gives the mean weight c_i that
    `artificialStress { removeMeanField yes; }` subtracts from f_ij^n.
    For a (soil i, ghost j) pair the ghost carries i's stress and density and
    Zhu's velocity (GhostParticles.H); a repulsive wall particle only pushes.

    Each centre is done in two passes: the Verlet candidates are first reduced
    to the pairs inside the support (a branch-free compaction: no mispredicted
    branch per rejected candidate), then the pairs are summed. Neighbour data
    come from one packed record per particle (PackedState.H).
\*---------------------------------------------------------------------------*/
#include "cloud/CorrectionMatrix.H"
#include "cloud/PackedState.H"
#include "particles/NeighbourList.H"
#include "particles/ParticleFields.H"
#include "submodels/artificialViscosity/ArtificialViscosity.H"
#include "submodels/boundaryModels/ghostParticles/GhostParticles.H"
#include "submodels/boundaryModels/repulsive/Repulsive.H"
#include "submodels/kernels/Kernel.H"

#include "cloud/RangeClaims.H"

#include <omp.h>
#include <vector>

namespace sgf {

/// Per-wall parameters the loop needs, indexed by wall id.
struct WallPairParams {
    BoundaryKind kind = BoundaryKind::ghost;
    bool noSlip = true;
    double betaMax = 1.5;
    Vec3 velocity; ///< translation
    bool rotates = false; ///< rigid rotation omega about the axis through origin
    bool planeless = false; ///< particles without a wall plane (walls made from regions)
    Vec3 omega, origin;
    double D = 0, r0 = 0;
    int p1 = 12, p2 = 4;
};

struct InteractionInput {
    const KernelTable* kernel = nullptr; ///< F(r^2) = (dW/dr)/r
    double h = 0;
    double avAlpha = 0, avBeta = 0;
    Vec3 gravity;
    const std::vector<WallPairParams>* walls = nullptr; ///< per wall id
    const std::vector<Vec3>* wallNormal = nullptr; ///< per wall particle (index - nSoil)
    const std::vector<double>* wallDistance = nullptr; ///< per wall particle
    double dMin = 0; ///< floor of dA (0.5 particle spacing)
    const KernelTable* artificialStressF = nullptr; ///< f^n = (W(r)/W(dx))^n against r^2
    const SymmTensor* R = nullptr; ///< artificial stress per particle (walls: 0)
    const double* asMean = nullptr; ///< mean-field f^n per particle (or null)
    const SymmTensor* Binv = nullptr; ///< B^-1 per particle (K == 2; walls: unused)
    std::vector<double>* threadBusy = nullptr; ///< seconds each thread spent in the loop
    const double* costPrefix = nullptr; ///< pairCostPrefix of the list (or null: a unit per centre)
    std::vector<double>* threadWork =
        nullptr; ///< modelled work each thread did (its own chunks and those it took over)
};

/// Modelled work of each centre, as a prefix sum (prefix[i] = work of centres before i): one
/// unit per candidate, two per wall candidate (a ghost's velocity and stress are made on the
/// fly), one per centre.
inline std::vector<double> pairCostPrefix(const NeighbourList& nl, long wallBegin, long wallEnd) {
    const auto& off = nl.offsets();
    const auto& cand = nl.candidates();
    const long n = static_cast<long>(nl.nCentres());
    std::vector<double> prefix(n + 1, 0.0);
    for (long i = 0; i < n; ++i) {
        double c = 1.0;
        for (std::size_t k = off[i]; k < off[i + 1]; ++k) c += (cand[k] >= wallBegin && cand[k] < wallEnd) ? 2.0 : 1.0;
        prefix[i + 1] = prefix[i] + c;
    }
    return prefix;
}

/// Contiguous ranges of centres, one per thread, of equal work: the modelled work of each
/// centre times the measured cost per unit (`scale`) of the thread that has it now (`owners`,
/// the current ranges), so the split follows what the threads really took: a region of the
/// scene that costs more than modelled, or a slower core. Each thread keeps to its own
/// particles in every loop; the results do not depend on the split.
inline std::vector<long> splitByCost(const std::vector<double>& prefix, const std::vector<long>& owners,
                                     const std::vector<double>& scale, int nThreads) {
    const long n = static_cast<long>(prefix.size()) - 1;
    const bool useScale = owners.size() == scale.size() + 1 && owners.back() == n;
    std::vector<double> w(n + 1, 0.0);
    std::size_t t = 0;
    for (long i = 0; i < n; ++i) {
        double s = 1.0;
        if (useScale) {
            while (t + 2 < owners.size() && i >= owners[t + 1]) ++t;
            s = scale[t];
        }
        w[i + 1] = w[i] + s * (prefix[i + 1] - prefix[i]);
    }
    std::vector<long> r(nThreads + 1, n);
    r[0] = 0;
    long i = 0;
    for (int k = 1; k < nThreads; ++k) {
        const double target = w[n] * k / nThreads;
        while (i < n && w[i] < target) ++i;
        r[k] = i;
    }
    return r;
}

/// L <- L B^-1 in the first D rows and columns (B^-1 from inverseCorrection, CorrectionMatrix.H:
/// the identity where B is nearly singular, so L is then left as it is).
template <int D> inline void multiplyByInverse(double (&L)[3][3], const SymmTensor& Binv) {
    double out[3][3] = {};
    for (int r = 0; r < D; ++r)
        for (int c = 0; c < D; ++c)
            for (int q = 0; q < D; ++q) out[r][c] += L[r][q] * Binv(q, c);
    for (int r = 0; r < D; ++r)
        for (int c = 0; c < D; ++c) L[r][c] = out[r][c];
}

/// K: the kernel gradient correction, 0 none, 1 the velocity gradient, 2 also the momentum equation.
template <int D, bool AV, bool Ghost, bool Repulsive, bool AS, int K>
void interact(ParticleFields& f, const std::vector<PackedParticle<D>>& p, const NeighbourList& nl,
              const std::vector<long>& ranges, const InteractionInput& in) {
    const int nSoilI = static_cast<int>(f.nSoil);
    const int wallEnd = static_cast<int>(f.nSoil + f.nWall);
    const auto& off = nl.offsets();
    const int* cand = nl.candidates().data();
    const KernelTable& kernelF = *in.kernel;
    const double rc2 = kernelF.rc2;
    const double h = in.h;
    const PackedParticle<D>* pk = p.data();
    const int nThreads = static_cast<int>(ranges.size()) - 1;
    RangeClaims claims(ranges); // a centre writes only its own rates: any thread may do it
#pragma omp parallel num_threads(nThreads)
    {
        std::vector<int> active(nl.maxCandidates() + 1);
        std::vector<double> activeR2(nl.maxCandidates() + 1);
        const double tStart = omp_get_wtime();
        double work = 0;
        // (a team smaller than asked for still covers every range)
        claims.run(omp_get_thread_num(), omp_get_num_threads(), [&](long cb, long ce) {
            work += in.costPrefix ? in.costPrefix[ce] - in.costPrefix[cb] : static_cast<double>(ce - cb);
            for (long i = cb; i < ce; ++i) {
                const PackedParticle<D>& a = pk[i];
                // pass 1: the candidates inside the support, without a branch per candidate
                int nA = 0;
                for (std::size_t k = off[i]; k < off[i + 1]; ++k) {
                    const int j = cand[k];
                    const double rx = a.x - pk[j].x, ry = a.y - pk[j].y;
                    double r2 = rx * rx + ry * ry;
                    if constexpr (D == 3) {
                        const double rz = a.z - pk[j].z;
                        r2 += rz * rz;
                    }
                    active[nA] = j;
                    activeR2[nA] = r2;
                    nA += r2 < rc2;
                }
                // pass 2: the pair sums
                double ax = 0, ay = 0, az = 0, drho = 0;
                double Lxx = 0, Lxy = 0, Lxz = 0, Lyx = 0, Lyy = 0, Lyz = 0, Lzx = 0, Lzy = 0, Lzz = 0;
                double Bxx = 0, Bxy = 0, Bxz = 0, Byy = 0, Byz = 0, Bzz = 0; // B is symmetric: r (x) F r
                SymmTensor Bi; // K == 2: B_i^-1 and P_i
                const SymmTensor Pi0 = a.P();
                if constexpr (K == 2) Bi = in.Binv[i];
                for (int q = 0; q < nA; ++q) {
                    const int j = active[q];
                    const double r2 = activeR2[q];
                    const PackedParticle<D>& b = pk[j];
                    const double rx = a.x - b.x, ry = a.y - b.y;
                    double rz = 0.0;
                    if constexpr (D == 3) rz = a.z - b.z;
                    const double F = kernelF(r2);
                    double vjx = b.vx, vjy = b.vy, vjz = 0.0, rhoj = b.rho, cj = b.c, vol = b.vol;
                    if constexpr (D == 3) vjz = b.vz;
                    // S = P_i + P_j (a ghost's P_j is set below), plus the stabilising terms; with
                    // K == 2 the stress term is apart (P_i B_i^-1 + P_j B_j^-1) and S starts at zero
                    double Sxx = 0, Sxy = 0, Syy = 0, Sxz = 0, Syz = 0, Szz = 0;
                    SymmTensor Pj, Bj;
                    if constexpr (K == 2) {
                        Pj = b.P();
                        Bj = in.Binv[j];
                    } else {
                        Sxx = a.Pxx + b.Pxx;
                        Sxy = a.Pxy + b.Pxy;
                        Syy = a.Pyy + b.Pyy;
                        if constexpr (D == 3) {
                            Sxz = a.Pxz + b.Pxz;
                            Syz = a.Pyz + b.Pyz;
                            Szz = a.Pzz + b.Pzz;
                        }
                    }
                    SymmTensor Rj; // artificial stress of j (a ghost's is set below)
                    if constexpr (AS) Rj = in.R[j];
                    if constexpr (Ghost || Repulsive) {
                        if (j >= nSoilI && j < wallEnd) {
                            const WallPairParams& w = (*in.walls)[f.material[j]];
                            if (Repulsive && w.kind == BoundaryKind::repulsive) {
                                const double rm = std::sqrt(r2);
                                const Vec3 fr = Repulsive::force({rx, ry, rz}, rm, w.D, w.r0, w.p1, w.p2);
                                ax += fr.x;
                                ay += fr.y;
                                az += fr.z;
                                continue;
                            }
                            if constexpr (Ghost) {
                                const Vec3& n = (*in.wallNormal)[j - nSoilI];
                                const double dB = (*in.wallDistance)[j - nSoilI];
                                const double dA = rx * n.x + ry * n.y + rz * n.z - dB;
                                // the wall particle's own velocity: the wall's, or omega x r on a rotating one
                                const Vec3 vg = GhostParticles::ghostVelocity(a.vel(), b.vel(), n, dA, dB, w.betaMax,
                                                                              w.noSlip, in.dMin);
                                vjx = vg.x;
                                vjy = vg.y;
                                vjz = vg.z;
                                rhoj = a.rho;
                                cj = a.c;
                                vol = b.m / a.rho;
                                const SymmTensor Pi = a.P();
                                const SymmTensor Pj_ = w.noSlip ? Pi : mirror(Pi, n);
                                if constexpr (K == 2) {
                                    Pj = Pj_;
                                    Bj = w.noSlip ? Bi : mirror(Bi, n);
                                } else {
                                    Sxx = Pi.xx + Pj_.xx;
                                    Sxy = Pi.xy + Pj_.xy;
                                    Syy = Pi.yy + Pj_.yy;
                                    if constexpr (D == 3) {
                                        Sxz = Pi.xz + Pj_.xz;
                                        Syz = Pi.yz + Pj_.yz;
                                        Szz = Pi.zz + Pj_.zz;
                                    }
                                }
                                if constexpr (AS) Rj = w.noSlip ? in.R[i] : mirror(in.R[i], n);
                            }
                        }
                    }
                    if constexpr (AS) {
                        const SymmTensor& Ri = in.R[i];
                        double fn = (*in.artificialStressF)(r2);
                        if (in.asMean) { // removeMeanField: a wall particle takes i's c
                            const bool wall = j >= nSoilI && j < wallEnd;
                            fn -= 0.5 * (in.asMean[i] + in.asMean[wall ? i : j]);
                        }
                        Sxx += fn * (Ri.xx + Rj.xx);
                        Sxy += fn * (Ri.xy + Rj.xy);
                        Syy += fn * (Ri.yy + Rj.yy);
                        if constexpr (D == 3) {
                            Sxz += fn * (Ri.xz + Rj.xz);
                            Syz += fn * (Ri.yz + Rj.yz);
                            Szz += fn * (Ri.zz + Rj.zz);
                        }
                    }
                    const double mj = b.m;
                    const double gx = F * rx, gy = F * ry, gz = F * rz;
                    const double vx = a.vx - vjx, vy = a.vy - vjy;
                    double vz = 0.0;
                    if constexpr (D == 3) vz = a.vz - vjz;
                    drho += mj * (vx * gx + vy * gy + (D == 3 ? vz * gz : 0.0));
                    if constexpr (AV) {
                        const double vr = vx * rx + vy * ry + (D == 3 ? vz * rz : 0.0);
                        const double pi = ArtificialViscosity::pi(vr, r2, h, 0.5 * (a.c + cj), 0.5 * (a.rho + rhoj),
                                                                  in.avAlpha, in.avBeta);
                        Sxx -= pi;
                        Syy -= pi;
                        Szz -= pi;
                    }
                    if constexpr (D == 3) {
                        ax += mj * (Sxx * gx + Sxy * gy + Sxz * gz);
                        ay += mj * (Sxy * gx + Syy * gy + Syz * gz);
                        az += mj * (Sxz * gx + Syz * gy + Szz * gz);
                    } else {
                        ax += mj * (Sxx * gx + Sxy * gy);
                        ay += mj * (Sxy * gx + Syy * gy);
                    }
                    if constexpr (K == 2) { // P_i B_i^-1 g + P_j B_j^-1 g
                        const Vec3 g{gx, gy, gz};
                        const Vec3 fi = dot(Pi0, dot(Bi, g)), fj = dot(Pj, dot(Bj, g));
                        ax += mj * (fi.x + fj.x);
                        ay += mj * (fi.y + fj.y);
                        if constexpr (D == 3) az += mj * (fi.z + fj.z);
                    }
                    if constexpr (K == 1) {
                        Bxx -= vol * rx * gx;
                        Bxy -= vol * rx * gy;
                        Byy -= vol * ry * gy;
                        if constexpr (D == 3) {
                            Bxz -= vol * rx * gz;
                            Byz -= vol * ry * gz;
                            Bzz -= vol * rz * gz;
                        }
                    }
                    // L^{ab} += vol (v_j - v_i)^a g^b = -vol v_ij^a g^b
                    Lxx -= vol * vx * gx;
                    Lxy -= vol * vx * gy;
                    Lyx -= vol * vy * gx;
                    Lyy -= vol * vy * gy;
                    if constexpr (D == 3) {
                        Lxz -= vol * vx * gz;
                        Lyz -= vol * vy * gz;
                        Lzx -= vol * vz * gx;
                        Lzy -= vol * vz * gy;
                        Lzz -= vol * vz * gz;
                    }
                }
                if constexpr (K > 0) { // L B^-1: B from this loop (K == 1) or from the pass before it
                    double L[3][3] = {{Lxx, Lxy, Lxz}, {Lyx, Lyy, Lyz}, {Lzx, Lzy, Lzz}};
                    if constexpr (K == 2)
                        multiplyByInverse<D>(L, Bi);
                    else
                        multiplyByInverse<D>(L, inverseCorrection<D>({Bxx, Bxy, Bxz, Byy, Byz, Bzz}));
                    Lxx = L[0][0];
                    Lxy = L[0][1];
                    Lxz = L[0][2];
                    Lyx = L[1][0];
                    Lyy = L[1][1];
                    Lyz = L[1][2];
                    Lzx = L[2][0];
                    Lzy = L[2][1];
                    Lzz = L[2][2];
                }
                f.dvdt[i] = {ax + in.gravity.x, ay + in.gravity.y, D == 3 ? az + in.gravity.z : 0.0};
                f.drhodt[i] = drho;
                f.strainRate[i] = {Lxx, 0.5 * (Lxy + Lyx), 0.5 * (Lxz + Lzx), Lyy, 0.5 * (Lyz + Lzy), Lzz};
                f.spin[i] = {0.5 * (Lyz - Lzy), 0.5 * (Lxz - Lzx), 0.5 * (Lxy - Lyx)};
            }
        });
        const int me = omp_get_thread_num();
        if (in.threadBusy && me < static_cast<int>(in.threadBusy->size()))
            (*in.threadBusy)[me] += omp_get_wtime() - tStart;
        if (in.threadWork && me < static_cast<int>(in.threadWork->size())) (*in.threadWork)[me] += work;
    }
}

} // namespace sgf
