#pragma once
/*---------------------------------------------------------------------------*\
Description
    The one SPH interaction loop (theory.md §1), compiled per scene: the
    dimension and the terms a case switches on are template parameters, so an
    inviscid scene has no viscosity code and a scene without ghost or repulsive
    walls has no wall branch in the loop that runs.
        drho_i/dt = sum_j m_j (v_i - v_j) . grad_i W_ij
        dv_i/dt   = sum_j m_j (sigma_i/rho_i^2 + sigma_j/rho_j^2 - Pi_ij I) . grad_i W_ij + g
        L_i       = sum_j (m_j/rho_j) (v_j - v_i) (x) grad_i W_ij
        strain rate = sym(L), spin = skew(L)
    For a (soil i, ghost j) pair the ghost carries i's stress and density and
    Zhu's velocity (GhostParticles.H); a repulsive wall particle only pushes.
\*---------------------------------------------------------------------------*/
#include "particles/NeighbourList.H"
#include "particles/ParticleFields.H"
#include "submodels/artificialViscosity/ArtificialViscosity.H"
#include "submodels/boundaryModels/ghostParticles/GhostParticles.H"
#include "submodels/boundaryModels/repulsive/Repulsive.H"
#include "submodels/kernels/Kernel.H"

#include <vector>

namespace sgf {

/// Per-wall parameters the loop needs, indexed by wall id.
struct WallPairParams {
    BoundaryKind kind = BoundaryKind::ghost;
    bool noSlip = true;
    double betaMax = 1.5;
    Vec3 velocity;
    double D = 0, r0 = 0;
    int p1 = 12, p2 = 4;
};

struct InteractionInput {
    const KernelTable* kernel = nullptr; ///< F(r^2) = (dW/dr)/r
    double h = 0;
    double avAlpha = 0, avBeta = 0;
    Vec3 gravity;
    const std::vector<double>* soundSpeed = nullptr;   ///< per material
    const std::vector<SymmTensor>* P = nullptr;        ///< sigma/rho^2 per particle
    const std::vector<WallPairParams>* walls = nullptr;///< per wall id
    const std::vector<Vec3>* wallNormal = nullptr;     ///< per wall particle (index - nSoil)
    const std::vector<double>* wallDistance = nullptr; ///< per wall particle
    double dMin = 0;                                   ///< floor of dA (0.5 particle spacing)
};

template <int D, bool AV, bool Ghost, bool Repulsive>
void interact(ParticleFields& f, const NeighbourList& nl, const InteractionInput& in) {
    const long nSoil = static_cast<long>(f.nSoil);
    const long wallEnd = static_cast<long>(f.nSoil + f.nWall);
    const auto& off = nl.offsets();
    const auto& cand = nl.candidates();
    const KernelTable& kernelF = *in.kernel;
    const double rc2 = kernelF.rc2;
    const auto& P = *in.P;
    const auto& cMat = *in.soundSpeed;
    const double h = in.h;
#pragma omp parallel for schedule(static)
    for (long i = 0; i < nSoil; ++i) {
        const Vec3 xi = f.x[i], vi = f.v[i];
        const double rhoi = f.rho[i];
        const SymmTensor Pi = P[i];
        const double ci = cMat[f.material[i]];
        double ax = 0, ay = 0, az = 0, drho = 0;
        double Lxx = 0, Lxy = 0, Lxz = 0, Lyx = 0, Lyy = 0, Lyz = 0, Lzx = 0, Lzy = 0, Lzz = 0;
        for (std::size_t k = off[i]; k < off[i + 1]; ++k) {
            const int j = cand[k];
            const double rx = xi.x - f.x[j].x, ry = xi.y - f.x[j].y;
            const double rz = D == 3 ? xi.z - f.x[j].z : 0.0;
            const double r2 = rx * rx + ry * ry + rz * rz;
            if (r2 >= rc2) continue; // a Verlet candidate outside the support this step
            const double F = kernelF(r2);
            Vec3 vj;
            double rhoj, cj;
            SymmTensor Pj;
            if ((Ghost || Repulsive) && j >= nSoil && j < wallEnd) {
                const WallPairParams& w = (*in.walls)[f.material[j]];
                if (Repulsive && w.kind == BoundaryKind::repulsive) {
                    const double rm = std::sqrt(r2);
                    const Vec3 a = Repulsive::force({rx, ry, rz}, rm, w.D, w.r0, w.p1, w.p2);
                    ax += a.x; ay += a.y; az += a.z;
                    continue;
                }
                if constexpr (Ghost) {
                    const Vec3& n = (*in.wallNormal)[j - nSoil];
                    const double dB = (*in.wallDistance)[j - nSoil];
                    const double dA = rx * n.x + ry * n.y + rz * n.z - dB;
                    vj = GhostParticles::ghostVelocity(vi, w.velocity, n, dA, dB, w.betaMax, w.noSlip, in.dMin);
                    rhoj = rhoi; cj = ci;
                    Pj = w.noSlip ? Pi : mirror(Pi, n);
                }
            } else {
                vj = f.v[j]; rhoj = f.rho[j]; cj = cMat[f.material[j]]; Pj = P[j];
            }
            const double mj = f.m[j];
            const double gx = F * rx, gy = F * ry, gz = D == 3 ? F * rz : 0.0;
            const double vx = vi.x - vj.x, vy = vi.y - vj.y, vz = D == 3 ? vi.z - vj.z : 0.0;
            drho += mj * (vx * gx + vy * gy + (D == 3 ? vz * gz : 0.0));
            double pi = 0.0;
            if constexpr (AV) {
                const double vr = vx * rx + vy * ry + (D == 3 ? vz * rz : 0.0);
                if (vr < 0.0)
                    pi = ArtificialViscosity::pi(vr, r2, h, 0.5 * (ci + cj),
                                                 0.5 * (rhoi + rhoj), in.avAlpha, in.avBeta);
            }
            const double Sxx = Pi.xx + Pj.xx - pi, Sxy = Pi.xy + Pj.xy, Syy = Pi.yy + Pj.yy - pi;
            if constexpr (D == 3) {
                const double Sxz = Pi.xz + Pj.xz, Syz = Pi.yz + Pj.yz, Szz = Pi.zz + Pj.zz - pi;
                ax += mj * (Sxx * gx + Sxy * gy + Sxz * gz);
                ay += mj * (Sxy * gx + Syy * gy + Syz * gz);
                az += mj * (Sxz * gx + Syz * gy + Szz * gz);
            } else {
                ax += mj * (Sxx * gx + Sxy * gy);
                ay += mj * (Sxy * gx + Syy * gy);
            }
            const double vol = mj / rhoj;
            // L^{ab} += vol (v_j - v_i)^a g^b = -vol v_ij^a g^b
            Lxx -= vol * vx * gx; Lxy -= vol * vx * gy;
            Lyx -= vol * vy * gx; Lyy -= vol * vy * gy;
            if constexpr (D == 3) {
                Lxz -= vol * vx * gz; Lyz -= vol * vy * gz;
                Lzx -= vol * vz * gx; Lzy -= vol * vz * gy; Lzz -= vol * vz * gz;
            }
        }
        f.dvdt[i] = {ax + in.gravity.x, ay + in.gravity.y, D == 3 ? az + in.gravity.z : 0.0};
        f.drhodt[i] = drho;
        f.strainRate[i] = {Lxx, 0.5 * (Lxy + Lyx), 0.5 * (Lxz + Lzx), Lyy, 0.5 * (Lyz + Lzy), Lzz};
        f.spin[i] = {0.5 * (Lyz - Lzy), 0.5 * (Lxz - Lzx), 0.5 * (Lxy - Lyx)};
    }
}

} // namespace sgf
