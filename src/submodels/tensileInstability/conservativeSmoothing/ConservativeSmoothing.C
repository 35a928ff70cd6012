// Conservative smoothing (Randles & Libersky 1996); see ConservativeSmoothing.H.
#include "submodels/tensileInstability/conservativeSmoothing/ConservativeSmoothing.H"

#include <omp.h>
#include <sstream>

namespace sgf {

ConservativeSmoothing::ConservativeSmoothing(const Dictionary& d) {
    d.checkKeywords({"type", "alpha"});
    alpha_ = d.getOrDefault<double>("alpha", 0.05);
    if (!(alpha_ > 0 && alpha_ < 1)) d.error("alpha", "expected a coefficient in (0, 1) (Randles & Libersky: < 0.5)");
}

std::string ConservativeSmoothing::describe() const {
    std::ostringstream s;
    s << "conservativeSmoothing (alpha " << alpha_ << ")";
    return s.str();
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
                    const Vec3 vg = GhostParticles::ghostVelocity(f.v[i], f.v[j], n, dot(r, n) - dB, dB,
                                                                  w.betaMax, w.noSlip, in.dMin);
                    dv += (f.m[j] / f.rho[i] * W(r2)) * (vg - f.v[i]);
                    continue;
                }
                const double w = 2.0 * f.m[j] / (f.rho[i] + f.rho[j]) * W(r2);
                dv += w * (f.v[j] - f.v[i]);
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

SGF_REGISTER(TensileInstability, ConservativeSmoothing, "conservativeSmoothing")

} // namespace sgf
