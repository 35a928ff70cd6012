#pragma once
/*---------------------------------------------------------------------------*\
Description
    The SPH sums of every soil particle (docs/theory.md §2), in one pass over
    its neighbours, compiled per scene: the dimension, the viscosity formula
    and the terms a case switches on are template parameters, so an inviscid
    scene has no viscosity code in the loop that runs.
        drho_i/dt = sum_j m_j (v_i - v_j) . grad_i W_ij
        dv_i/dt   = sum_j m_j (sigma_i/rho_i^2 + sigma_j/rho_j^2 - Pi_ij I
                               + w_ij (R_i + R_j)) . grad_i W_ij + g + pushes
        L_i       = sum_j (m_j/rho_j) (v_j - v_i) (x) grad_i W_ij
        strain rate = sym(L), spin = skew(L)
    Pi_ij is the artificial viscosity's pair formula (ArtificialViscosity.H),
    w_ij (R_i + R_j) the pair-stress term of a tensile-instability remedy
    (TensileInstability.H: the artificial stress, w = f^n), and the pushes
    the forces of walls outside the sums (a repulsive wall).

    With the kernel gradient correction (Bonet & Lok 1999; Randles & Libersky
    1996) L is multiplied by B^-1, B = -sum_j (m_j/rho_j) r_ij (x) grad_i W_ij,
    which makes the velocity gradient exact for a linear field also where the
    support is cut (free surfaces). The momentum equation stays in its
    conservative form, unless `kernelGradientCorrection full` asks for the
    corrected one (CorrectionMatrix.H): then the stress term is
        sum_j m_j (P_i B_i^-1 + P_j B_j^-1) . grad_i W_ij
    with the matrices of a pass before the loop; the pair-stress term and
    viscosity stay uncorrected. The same pass gives the mean weight c_i that
    a remedy that removes the mean weight subtracts from w_ij.

    A two-pass integrator (kickDriftKick) asks for a part: the velocity
    gradient (drho/dt, L) at the step's middle, or the force (dv/dt) at its
    end; each pass leaves the other rates as they were, and the gradient pass
    is compiled without the viscosity and the stress terms.

    One pair formula serves every partner (particles/PairLoop.H: soil, then
    walls, then images, in candidate order): a soil or image partner brings
    its packed record (PackedState.H), a wall particle the partner its
    boundary model makes of it for this centre (WallContacts.H), with its own
    velocity for the viscosity (a ghost's extrapolated one, GhostParticles.H).
\*---------------------------------------------------------------------------*/
#include "core/primitives/Dispatch.H"
#include "particles/NeighbourList.H"
#include "particles/PairLoop.H"
#include "particles/ParticleFields.H"
#include "sph/CorrectionMatrix.H"
#include "sph/PackedState.H"
#include "sph/WallContacts.H"
#include "submodels/kernels/Kernel.H"

#include <vector>

namespace sgf {

/// What the momentum sums read besides the particles.
struct MomentumInput {
    ParticleFields* f = nullptr;
    const std::vector<PackedParticle<2>>* pack2 = nullptr; ///< the records (dim 2) ...
    const std::vector<PackedParticle<3>>* pack3 = nullptr; ///< ... or (dim 3)
    const NeighbourList* nl = nullptr;
    const std::vector<long>* ranges = nullptr;
    int dim = 2;
    int kernelCorrection = 0; ///< 0 none, 1 the velocity gradient, 2 also the momentum equation
    const KernelTable* kernel = nullptr; ///< F(r^2) = (dW/dr)/r
    double h = 0;
    Vec3 gravity;
    const WallContacts* walls = nullptr;
    const KernelTable* pairStressWeight = nullptr; ///< w(r^2), or null: no pair-stress term this evaluation
    const SymmTensor* R = nullptr; ///< pair-stress tensor per particle (walls: unused)
    const double* meanWeight = nullptr; ///< mean w per particle to subtract (or null)
    const SymmTensor* Binv = nullptr; ///< B^-1 per particle (kernelCorrection 2; walls: unused)
    int part = 0; ///< the rates to sum: 0 all, 1 drho/dt and L only, 2 dv/dt only (ratesAll...)
    PairLoopTiming timing;
};

/// The pair formula of no viscosity (compiled out of the sums).
struct NoViscosityFormula {
    static constexpr bool active = false;
    double operator()(double, double, double, double, double) const { return 0.0; }
};

/// MomentumInput::part
constexpr int ratesAll = 0, ratesVelocityGradient = 1, ratesForce = 2;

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

/// AS: the pair-stress term; K: the kernel gradient correction (0, 1, 2); Visc: the viscosity's
/// pair formula (Visc::active false: none); P: the part (ratesAll, ratesVelocityGradient, ratesForce).
template <int D, class Visc, bool AS, int K, int P = ratesAll>
void momentumSums(const Visc& visc, const std::vector<PackedParticle<D>>& p, const MomentumInput& in) {
    constexpr bool force = P != ratesVelocityGradient, gradient = P != ratesForce;
    static_assert(force || (!Visc::active && !AS), "the gradient pass has no viscosity or pair-stress term");
    ParticleFields& f = *in.f;
    const KernelTable& kernelF = *in.kernel;
    const double h = in.h;
    const PackedParticle<D>* pk = p.data();
    const WallContacts& walls = *in.walls;
    const long wallBegin = static_cast<long>(f.nSoil), wallEnd = static_cast<long>(f.nSoil + f.nWall);
    std::vector<WallBuffers> buffers(threadCount(*in.ranges));
    forEachCentre<D>(
        *in.nl, *in.ranges, [pk](long j) -> const PackedParticle<D>& { return pk[j]; }, kernelF.rc2, wallBegin, wallEnd,
        [&](long i, const PairRanges& nb) __attribute__((always_inline)) {
            const PackedParticle<D>& a = pk[i];
            double ax = 0, ay = 0, az = 0, drho = 0;
            double Lxx = 0, Lxy = 0, Lxz = 0, Lyx = 0, Lyy = 0, Lyz = 0, Lzx = 0, Lzy = 0, Lzz = 0;
            double Bxx = 0, Bxy = 0, Bxz = 0, Byy = 0, Byz = 0, Bzz = 0; // B is symmetric: r (x) F r
            SymmTensor Bi; // K == 2: B_i^-1
            const SymmTensor Pi0 = a.P();
            if constexpr (K == 2) Bi = in.Binv[i];
            // the pair formula, for a partner of velocity vj (in the viscosity: uj), density rhoj,
            // sound speed cj, volume vol, P = sigma/rho^2 Pj, pair-stress tensor Rj, B^-1 Bj and
            // mean weight meanJ
            auto pair = [&](const PackedParticle<D>& b, double r2, double vjx, double vjy, double vjz, double ujx,
                            double ujy, double ujz, double rhoj, double cj, double vol, const SymmTensor& Pj,
                            const SymmTensor& Rj, const SymmTensor& Bj, double meanJ) __attribute__((always_inline)) {
                const double rx = a.x - b.x, ry = a.y - b.y;
                double rz = 0.0;
                if constexpr (D == 3) rz = a.z - b.z;
                const double F = kernelF(r2);
                // S = P_i + P_j plus the stabilising terms; with K == 2 the stress term is apart
                // (P_i B_i^-1 + P_j B_j^-1) and S starts at zero
                double Sxx = 0, Sxy = 0, Syy = 0, Sxz = 0, Syz = 0, Szz = 0;
                if constexpr (K != 2 && force) {
                    Sxx = Pi0.xx + Pj.xx;
                    Sxy = Pi0.xy + Pj.xy;
                    Syy = Pi0.yy + Pj.yy;
                    if constexpr (D == 3) {
                        Sxz = Pi0.xz + Pj.xz;
                        Syz = Pi0.yz + Pj.yz;
                        Szz = Pi0.zz + Pj.zz;
                    }
                }
                if constexpr (AS) {
                    const SymmTensor& Ri = in.R[i];
                    double fn = (*in.pairStressWeight)(r2);
                    if (in.meanWeight) fn -= 0.5 * (in.meanWeight[i] + meanJ);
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
                if constexpr (gradient) drho += mj * (vx * gx + vy * gy + (D == 3 ? vz * gz : 0.0));
                if constexpr (Visc::active) {
                    double vr = (a.vx - ujx) * rx + (a.vy - ujy) * ry;
                    if constexpr (D == 3) vr += (a.vz - ujz) * rz;
                    const double pi = visc(vr, r2, h, 0.5 * (a.c + cj), 0.5 * (a.rho + rhoj));
                    Sxx -= pi;
                    Syy -= pi;
                    Szz -= pi;
                }
                if constexpr (D == 3 && force) {
                    ax += mj * (Sxx * gx + Sxy * gy + Sxz * gz);
                    ay += mj * (Sxy * gx + Syy * gy + Syz * gz);
                    az += mj * (Sxz * gx + Syz * gy + Szz * gz);
                } else if constexpr (force) {
                    ax += mj * (Sxx * gx + Sxy * gy);
                    ay += mj * (Sxy * gx + Syy * gy);
                }
                if constexpr (K == 2 && force) { // P_i B_i^-1 g + P_j B_j^-1 g
                    const Vec3 g{gx, gy, gz};
                    const Vec3 fi = dot(Pi0, dot(Bi, g)), fj = dot(Pj, dot(Bj, g));
                    ax += mj * (fi.x + fj.x);
                    ay += mj * (fi.y + fj.y);
                    if constexpr (D == 3) az += mj * (fi.z + fj.z);
                }
                if constexpr (!gradient) return;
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
            };
            // a soil or image partner: its own record
            auto particle = [&](int q) __attribute__((always_inline)) {
                const int j = nb.j[q];
                const PackedParticle<D>& b = pk[j];
                double vjz = 0.0;
                if constexpr (D == 3) vjz = b.vz;
                SymmTensor Rj, Bj;
                if constexpr (AS) Rj = in.R[j];
                if constexpr (K == 2) Bj = in.Binv[j];
                pair(b, nb.r2[q], b.vx, b.vy, vjz, b.vx, b.vy, vjz, b.rho, b.c, b.vol, b.P(), Rj, Bj,
                     AS && in.meanWeight ? in.meanWeight[j] : 0.0);
            };
            for (int q = 0; q < nb.soilEnd; ++q) particle(q);
            if (nb.wallEnd > nb.soilEnd) { // wall particles: what their boundary model makes of them
                ContactCentre c;
                c.x = a.pos();
                c.v = a.vel();
                c.rho = a.rho;
                c.c = a.c;
                c.P = Pi0;
                if constexpr (AS) c.R = &in.R[i];
                if constexpr (K == 2) c.Binv = &in.Binv[i];
                WallBuffers& buf = buffers[nb.thread];
                gatherWallContacts(walls, c, nb, buf);
                // a wall particle takes the centre's mean weight
                const double meanJ = AS && in.meanWeight ? in.meanWeight[i] : 0.0;
                for (int q = nb.soilEnd; q < nb.wallEnd; ++q) {
                    const int k = q - nb.soilEnd;
                    if (buf.acts[k] & WallBuffers::partner) {
                        const WallPartner& s = buf.partners[k];
                        pair(pk[nb.j[q]], nb.r2[q], s.v.x, s.v.y, s.v.z, s.vViscous.x, s.vViscous.y, s.vViscous.z,
                             s.rho, s.c, s.vol, s.P, s.R, s.Binv, meanJ);
                    }
                    if (force && (buf.acts[k] & WallBuffers::push)) {
                        ax += buf.pushes[k].x;
                        ay += buf.pushes[k].y;
                        az += buf.pushes[k].z;
                    }
                }
            }
            for (int q = nb.wallEnd; q < nb.n; ++q) particle(q);
            if constexpr (force) f.dvdt[i] = {ax + in.gravity.x, ay + in.gravity.y, D == 3 ? az + in.gravity.z : 0.0};
            if constexpr (!gradient) return;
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
            f.drhodt[i] = drho;
            f.strainRate[i] = {Lxx, 0.5 * (Lxy + Lyx), 0.5 * (Lxz + Lzx), Lyy, 0.5 * (Lyz + Lzy), Lzz};
            f.spin[i] = {0.5 * (Lyz - Lzy), 0.5 * (Lxz - Lzx), 0.5 * (Lxy - Lyx)};
        },
        in.timing);
}

/// The sums with the viscosity formula `visc`, in the variant compiled for the case's terms and
/// the part asked for (the velocity gradient's pass: the variant without viscosity and stress).
template <class Visc> void runMomentumSums(const Visc& visc, const MomentumInput& in) {
    if (in.part == ratesVelocityGradient) {
        withConstants<2, 3>({in.dim == 3, in.kernelCorrection}, [&](auto is3, auto k) {
            if constexpr (is3())
                momentumSums<3, NoViscosityFormula, false, k(), ratesVelocityGradient>({}, *in.pack3, in);
            else
                momentumSums<2, NoViscosityFormula, false, k(), ratesVelocityGradient>({}, *in.pack2, in);
        });
        return;
    }
    const int as = in.pairStressWeight != nullptr, force = in.part == ratesForce;
    withConstants<2, 2, 3, 2>({in.dim == 3, as, in.kernelCorrection, force}, [&](auto is3, auto s, auto k, auto p) {
        constexpr int part = p() ? ratesForce : ratesAll;
        if constexpr (is3())
            momentumSums<3, Visc, s() == 1, k(), part>(visc, *in.pack3, in);
        else
            momentumSums<2, Visc, s() == 1, k(), part>(visc, *in.pack2, in);
    });
}

} // namespace sgf
