// Conservative smoothing (Randles & Libersky 1996); see ConservativeSmoothing.H.
#include "submodels/tensileInstability/conservativeSmoothing/ConservativeSmoothing.H"

#include <omp.h>
#include <sstream>

namespace sgf {

ConservativeSmoothing::ConservativeSmoothing(const Dictionary& d) {
    d.checkKeywords({"type", "alpha", "linearCorrection"});
    alpha_ = d.getOrDefault<double>("alpha", 0.05);
    linear_ = d.getOrDefault<bool>("linearCorrection", false);
    if (!(alpha_ > 0 && alpha_ < 1)) d.error("alpha", "expected a coefficient in (0, 1) (Randles & Libersky: < 0.5)");
}

std::string ConservativeSmoothing::describe() const {
    std::ostringstream s;
    s << "conservativeSmoothing (alpha " << alpha_ << (linear_ ? ", linear part kept" : "") << ")";
    return s.str();
}

Vec3 ConservativeSmoothing::gradientTimes(const ParticleFields& f, int i, int j, const Vec3& d) {
    // 1/2 (L_i + L_j) d with L = D + W from the last evaluation (W_xy = spin.z, W_xz = spin.y,
    // W_yz = spin.x, as jaumannIncrement reads them)
    const SymmTensor D = 0.5 * (f.strainRate[i] + f.strainRate[j]);
    const Vec3 w = 0.5 * (f.spin[i] + f.spin[j]);
    return {D.xx * d.x + (D.xy + w.z) * d.y + (D.xz + w.y) * d.z, (D.xy - w.z) * d.x + D.yy * d.y + (D.yz + w.x) * d.z,
            (D.xz - w.y) * d.x + (D.yz - w.x) * d.y + D.zz * d.z};
}

void ConservativeSmoothing::apply(ParticleFields& f, const NeighbourList& nl, const KernelTable& W,
                                  const std::vector<long>& ranges, const InteractionInput& in) {
    const long nSoil = static_cast<long>(f.nSoil);
    const int wallBegin = static_cast<int>(f.nSoil), wallEnd = static_cast<int>(f.nSoil + f.nWall);
    dv_.assign(nSoil, Vec3{});
    drho_.assign(nSoil, 0.0);
    const auto& off = nl.offsets();
    const auto& cand = nl.candidates();
    const int T = static_cast<int>(ranges.size()) - 1;
#pragma omp parallel num_threads(T)
    for (int t = omp_get_thread_num(); t < T; t += omp_get_num_threads())
        for (long i = ranges[t]; i < ranges[t + 1]; ++i) {
            Vec3 dv;
            double dr = 0;
            for (std::size_t k = off[i]; k < off[i + 1]; ++k) {
                const int j = cand[k];
                const Vec3 r = f.x[i] - f.x[j];
                const double r2 = mag2(r);
                if (r2 >= W.rc2) continue;
                if (j >= wallBegin && j < wallEnd) {
                    const WallPairParams& w = (*in.walls)[f.material[j]];
                    if (w.kind != BoundaryKind::ghost) continue; // a repulsive wall only pushes
                    const Vec3& n = (*in.wallNormal)[j - wallBegin];
                    const double dB = (*in.wallDistance)[j - wallBegin];
                    const Vec3 vg = GhostParticles::ghostVelocity(f.v[i], f.v[j], n, dot(r, n) - dB, dB, w.betaMax,
                                                                  w.noSlip, in.dMin);
                    Vec3 e = vg - f.v[i];
                    if (linear_) e -= gradientTimes(f, i, i, -1.0 * r);
                    dv += (f.m[j] / f.rho[i] * W(r2)) * e;
                    continue;
                }
                const double w = 2.0 * f.m[j] / (f.rho[i] + f.rho[j]) * W(r2);
                Vec3 e = f.v[j] - f.v[i];
                // 1/2 (L_i + L_j)(x_j - x_i), antisymmetric (images carry their source's mapped rates)
                if (linear_) e -= gradientTimes(f, i, j, -1.0 * r);
                dv += w * e;
                dr += w * (f.rho[j] - f.rho[i]);
            }
            dv_[i] = alpha_ * dv;
            drho_[i] = alpha_ * dr;
        }
        // applied once every increment is known (the sums read the neighbours' old values),
        // each thread on its own range as everywhere else
#pragma omp parallel num_threads(T)
    for (int t = omp_get_thread_num(); t < T; t += omp_get_num_threads())
        for (long i = ranges[t]; i < ranges[t + 1]; ++i) {
            f.v[i] += dv_[i];
            f.rho[i] += drho_[i];
        }
}

SGF_REGISTER(TensileInstability, ConservativeSmoothing, "conservativeSmoothing",
             "conservative smoothing of velocity and density (Randles & Libersky 1996)")

} // namespace sgf
