#include "submodels/constitutiveModels/viscoplasticDruckerPrager/ViscoplasticDruckerPrager.H"
#include "submodels/constitutiveModels/linearElastic/LinearElastic.H"

#include <algorithm>
#include <cmath>

namespace sgf {

ReturnResult viscoplasticReturn(const SymmTensor& trial, double K, double G, const DruckerPragerConstants& dp,
                                const SofteningLaw& law, double epsP0, double dt, double gamma1, double gamma2,
                                int* iterations) {
    if (iterations) *iterations = 0;
    if (!(gamma1 > 0) || !(dt > 0)) return druckerPragerReturn(trial, K, G, dp, law, epsP0, iterations);
    ReturnResult r;
    const double p = trial.tr() / 3.0;
    const SymmTensor s = dev(trial);
    const double sqrtJ2 = std::sqrt(0.5 * ddot(s, s));
    const double f = sqrtJ2 + 3.0 * dp.alpha * p - dp.kappa * law.c(epsP0);
    if (f <= 0.0) {
        r.sigma = trial;
        return r;
    }
    const double Ge = G + 9.0 * dp.alpha * K * dp.alphaPsi;
    const double q0 = sqrtJ2 + 3.0 * dp.alpha * p; // > kappa c >= 0 here
    // Eq. 3-41 and its derivative (docs/theory.md Eq. 6.2, 6.3)
    auto F = [&](double x, double& dF) {
        const double q = q0 - Ge * x;
        const double den = gamma1 * x + dt;
        const double rg = std::pow(dt / den, gamma2);
        dF = -Ge * rg - q * gamma2 * gamma1 * rg / den - dp.kappa * dp.kappa * law.Hp(epsP0 + dp.kappa * x);
        return q * rg - dp.kappa * law.c(epsP0 + dp.kappa * x);
    };
    double lo = 0.0, hi = q0 / Ge; // F(0) = f > 0; F(hi) = -kappa c <= 0
    double x = 0.0, dF = 0.0, Fx = F(x, dF);
    const double tol = 1e-12 * q0;
    int it = 0;
    for (; it < 200 && std::abs(Fx) > tol; ++it) {
        if (Fx > 0)
            lo = x;
        else
            hi = x;
        double xn = dF < 0 ? x - Fx / dF : -1.0;
        if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
        x = xn;
        Fx = F(x, dF);
        if (hi - lo < 1e-15 * std::max(hi, 1e-300)) break;
    }
    if (iterations) *iterations = it;
    if (sqrtJ2 - G * x < 0.0 && dp.alpha > 0.0) // past the apex: the rate-independent apex
        return druckerPragerReturn(trial, K, G, dp, law.c(epsP0 + dp.kappa * x));
    return coneReturn(s, p, sqrtJ2, x, K, G, dp);
}

ViscoplasticDruckerPrager::ViscoplasticDruckerPrager(const Dictionary& d, int dim)
    : DruckerPrager(d, dim, {"gamma1", "gamma2"}), gamma1_(d.get<double>("gamma1")), gamma2_(d.get<double>("gamma2")),
      constant_(cohesion()) {
    if (gamma1_ < 0) d.error("gamma1", "the viscosity time must be >= 0 (0: rate independent)");
    if (!(gamma2_ > 0)) d.error("gamma2", "the rate exponent must be > 0");
}

void ViscoplasticDruckerPrager::correctStress(ParticleFields& f, const std::vector<int>& members, double dt) {
    auto& epsP = f.scalarState.at("epsilonP");
    const double K = el_.K;
    const DruckerPragerConstants& dp = constants();
    const SofteningLaw& law = softening() ? *softening() : static_cast<const SofteningLaw&>(constant_);
    const MkzModulus::State ms = mkzState(f);
    for (const int i : members) {
        const double Gi = shearModulus(ms, f, i, dt, law.c(epsP[i]));
        const SymmTensor trial = elasticTrial(f.sigma[i], f.strainRate[i], f.spin[i], dt, K, Gi);
        const ReturnResult r = viscoplasticReturn(trial, K, Gi, dp, law, epsP[i], dt, gamma1_, gamma2_);
        f.sigma[i] = r.sigma;
        epsP[i] += r.dEpsP;
    }
}

SGF_REGISTER(ConstitutiveModel, ViscoplasticDruckerPrager, "viscoplasticDruckerPrager",
             "Drucker-Prager with Peirce viscoplasticity and strain softening (Chen 2013)")

} // namespace sgf
