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

void ConservativeSmoothing::beforeStep(const NeighbourPass& pass) {
    if (pass.dim == 3)
        smooth<3>(pass);
    else
        smooth<2>(pass);
}

template <int D> void ConservativeSmoothing::smooth(const NeighbourPass& pass) {
    ParticleFields& f = pass.f;
    const KernelTable& W = pass.kernel.valueTable();
    const long nSoil = static_cast<long>(f.nSoil);
    dv_.assign(nSoil, Vec3{});
    drho_.assign(nSoil, 0.0);
    const Vec3* x = f.x.data();
    std::vector<WallBuffers> buffers(threadCount(pass.ranges));
    forEachCentre<D>(
        pass.nl, pass.ranges, [x](long j) -> const Vec3& { return x[j]; }, W.rc2, nSoil,
        static_cast<long>(f.nSoil + f.nWall),
        [&](long i, const PairRanges& nb) {
            Vec3 dv;
            double dr = 0;
            auto particle = [&](int q) {
                const int j = nb.j[q];
                const Vec3 r = f.x[i] - f.x[j];
                const double w = 2.0 * f.m[j] / (f.rho[i] + f.rho[j]) * W(nb.r2[q]);
                Vec3 e = f.v[j] - f.v[i];
                // 1/2 (L_i + L_j)(x_j - x_i), antisymmetric (images carry their source's mapped rates)
                if (linear_) e -= gradientTimes(f, i, j, -1.0 * r);
                dv += w * e;
                dr += w * (f.rho[j] - f.rho[i]);
            };
            for (int q = 0; q < nb.soilEnd; ++q) particle(q);
            if (nb.wallEnd > nb.soilEnd) {
                // a wall partner has the centre's density (no density difference) and the
                // centre's velocity gradient
                ContactCentre c;
                c.x = f.x[i];
                c.v = f.v[i];
                c.rho = f.rho[i];
                c.needStress = false;
                c.needPushes = false; // a push is not smoothed
                WallBuffers& buf = buffers[nb.thread];
                gatherWallContacts(pass.walls, c, nb, buf);
                for (int q = nb.soilEnd; q < nb.wallEnd; ++q) {
                    const int k = q - nb.soilEnd;
                    if (!(buf.acts[k] & WallBuffers::partner)) continue;
                    const Vec3 r = f.x[i] - f.x[nb.j[q]];
                    Vec3 e = buf.partners[k].vViscous - f.v[i];
                    if (linear_) e -= gradientTimes(f, i, i, -1.0 * r);
                    dv += (buf.partners[k].vol * W(nb.r2[q])) * e;
                }
            }
            for (int q = nb.wallEnd; q < nb.n; ++q) particle(q);
            dv_[i] = alpha_ * dv;
            drho_[i] = alpha_ * dr;
        });
    // applied once every increment is known (the sums read the neighbours' old values),
    // each thread on its own range as everywhere else
    const int T = static_cast<int>(pass.ranges.size()) - 1;
#pragma omp parallel num_threads(T)
    for (int t = omp_get_thread_num(); t < T; t += omp_get_num_threads())
        for (long i = pass.ranges[t]; i < pass.ranges[t + 1]; ++i) {
            f.v[i] += dv_[i];
            f.rho[i] += drho_[i];
        }
}

SGF_REGISTER(TensileInstability, ConservativeSmoothing, "conservativeSmoothing",
             "conservative smoothing of velocity and density (Randles & Libersky 1996)")

} // namespace sgf
