#include "submodels/constitutiveModels/druckerPrager/DruckerPrager.H"
#include "submodels/constitutiveModels/linearElastic/LinearElastic.H"

#include <cmath>
#include <tuple>
#include <utility>

namespace sgf {

DruckerPragerConstants DruckerPragerConstants::fromAngles(double phiDeg, double psiDeg, const std::string& matching) {
    auto coefficients = [&](double angDeg) { // (alpha, kappa) of the cone for an angle
        double a = 0, k = 0;
        const double ph = angDeg * M_PI / 180.0, t = std::tan(ph), s = std::sin(ph);
        if (matching == "planeStrain") {
            const double q = std::sqrt(9.0 + 12.0 * t * t);
            a = t / q;
            k = 3.0 / q;
        } else if (matching == "outerCone") {
            a = 2.0 * s / (std::sqrt(3.0) * (3.0 - s));
            k = 6.0 * std::cos(ph) / (std::sqrt(3.0) * (3.0 - s));
        } else if (matching == "innerCone") {
            a = 2.0 * s / (std::sqrt(3.0) * (3.0 + s));
            k = 6.0 * std::cos(ph) / (std::sqrt(3.0) * (3.0 + s));
        } else { // shear: kappa = 1, alpha from the plane-strain ratio alpha/kappa = tan(phi)/3
            a = t / 3.0;
            k = 1.0;
        }
        return std::make_pair(a, k);
    };
    DruckerPragerConstants c;
    std::tie(c.alpha, c.kappa) = coefficients(phiDeg);
    c.alphaPsi = coefficients(psiDeg).first; // the potential's kappa is a constant: no part of its gradient
    return c;
}

ReturnResult coneReturn(const SymmTensor& s, double p, double sqrtJ2, double dgamma, double K, double G,
                        const DruckerPragerConstants& dp) {
    ReturnResult r;
    const double scale = sqrtJ2 > 0 ? 1.0 - G * dgamma / sqrtJ2 : 0.0;
    const double pNew = p - 3.0 * K * dp.alphaPsi * dgamma;
    r.sigma = scale * s;
    r.sigma.xx += pNew;
    r.sigma.yy += pNew;
    r.sigma.zz += pNew;
    r.dEpsP = dp.kappa * dgamma;
    r.mode = 1;
    return r;
}

ReturnResult druckerPragerReturn(const SymmTensor& trial, double K, double G, const DruckerPragerConstants& dp,
                                 double c) {
    ReturnResult r;
    const double p = trial.tr() / 3.0;
    const SymmTensor s = dev(trial);
    const double sqrtJ2 = std::sqrt(0.5 * ddot(s, s));
    const double f = sqrtJ2 + 3.0 * dp.alpha * p - dp.kappa * c;
    if (f <= 0.0) {
        r.sigma = trial;
        return r;
    }
    const double dgamma = f / (G + 9.0 * dp.alpha * K * dp.alphaPsi);
    if (sqrtJ2 - G * dgamma >= 0.0 || dp.alpha <= 0.0) return coneReturn(s, p, sqrtJ2, dgamma, K, G, dp);
    // apex: hydrostatic stress at the cone tip
    const double pApex = dp.kappa * c / (3.0 * dp.alpha);
    r.sigma = SymmTensor(pApex, 0, 0, pApex, 0, pApex);
    r.dEpsP = dp.kappa * (sqrtJ2 / G + std::abs(p - pApex) / (3.0 * K)); // (alpha > 0 here)
    r.mode = 2;
    return r;
}

ReturnResult druckerPragerReturn(const SymmTensor& trial, double K, double G, const DruckerPragerConstants& dp,
                                 const SofteningLaw& law, double epsP0, int* iterations) {
    ReturnResult r;
    const double p = trial.tr() / 3.0;
    const SymmTensor s = dev(trial);
    const double sqrtJ2 = std::sqrt(0.5 * ddot(s, s));
    const double c0 = law.c(epsP0);
    const double f = sqrtJ2 + 3.0 * dp.alpha * p - dp.kappa * c0;
    if (iterations) *iterations = 0;
    if (f <= 0.0) {
        r.sigma = trial;
        return r;
    }
    const double Ge = G + 9.0 * dp.alpha * K * dp.alphaPsi;
    auto g = [&](double x) { return sqrtJ2 - Ge * x + 3.0 * dp.alpha * p - dp.kappa * law.c(epsP0 + dp.kappa * x); };
    // bracket: g(0) = f > 0; c >= 0 gives g <= 0 at hi
    double lo = 0.0, hi = (sqrtJ2 + std::max(3.0 * dp.alpha * p, 0.0)) / Ge;
    double x = f / Ge, gx = g(x); // the perfectly plastic step as the first guess
    const double tol = 1e-12 * (sqrtJ2 + dp.kappa * c0 + std::abs(3.0 * dp.alpha * p));
    int it = 0;
    for (; it < 100 && std::abs(gx) > tol; ++it) {
        if (gx > 0)
            lo = x;
        else
            hi = x;
        const double dg = -Ge - dp.kappa * dp.kappa * law.Hp(epsP0 + dp.kappa * x);
        double xn = dg < 0 ? x - gx / dg : -1.0;
        if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi); // Newton left the bracket: bisect
        x = xn;
        gx = g(x);
        if (hi - lo < 1e-15 * std::max(hi, 1e-300)) break;
    }
    if (iterations) *iterations = it;
    if (sqrtJ2 - G * x >= 0.0 || dp.alpha <= 0.0) return coneReturn(s, p, sqrtJ2, x, K, G, dp);
    // apex, with the cohesion the cone step reached
    return druckerPragerReturn(trial, K, G, dp, law.c(epsP0 + dp.kappa * x));
}

DruckerPrager::DruckerPrager(const Dictionary& d, int dim) : DruckerPrager(d, dim, {}) {}

DruckerPrager::DruckerPrager(const Dictionary& d, int dim, const std::vector<std::string>& extraKeywords)
    : ConstitutiveModel(d, dim) {
    auto kw = commonKeywords();
    kw.insert(kw.end(), {"phi", "psi", "c", "matching", "softening", "mkz"});
    kw.insert(kw.end(), extraKeywords.begin(), extraKeywords.end());
    d.checkKeywords(kw);
    const double phi = d.get<double>("phi");
    const double psi = d.getOrDefault<double>("psi", 0.0);
    if (phi < 0 || phi >= 90) d.error("phi", "friction angle must lie in [0, 90) degrees");
    if (psi < 0 || psi > phi) d.error("psi", "dilation angle must lie in [0, phi]");
    c_ = d.getOrDefault<double>("c", 0.0);
    if (c_ < 0) d.error("c", "cohesion must be >= 0");
    if (d.found("softening")) {
        if (d.found("c")) d.error("softening", "give either a constant c or a softening law, not both");
        if (!d.isDict("softening")) d.error("softening", "expected a sub-dictionary softening { type ...; }");
        softening_ = SofteningLaw::New(d.subDict("softening"));
        c_ = softening_->c(0.0);
    }
    const std::string matching = d.getWordOrDefault("matching", {"planeStrain", "outerCone", "innerCone", "shear"},
                                                    dim == 2 ? "planeStrain" : "outerCone");
    dp_ = DruckerPragerConstants::fromAngles(phi, psi, matching);
    if (d.found("mkz")) {
        if (!d.isDict("mkz")) d.error("mkz", "expected a sub-dictionary mkz { a ...; b ...; d ...; }");
        mkz_ = std::make_unique<MkzModulus>(d.subDict("mkz"));
    }
}

double DruckerPrager::shearModulus(const MkzModulus::State& ms, const ParticleFields& f, int i, double dt,
                                   double cNow) const {
    if (!mkz_) return el_.G;
    const double tauF = std::sqrt(2.0 / 3.0) * (dp_.kappa * cNow - dp_.alpha * f.sigma[i].tr());
    return mkz_->step(ms, f, i, dt, el_.G, c_ > 0 ? cNow / c_ : 1.0, tauF);
}

void DruckerPrager::addState(ParticleFields& f) {
    f.addScalar("epsilonP");
    if (mkz_) mkz_->addState(f);
}

void DruckerPrager::correctStress(ParticleFields& f, const std::vector<int>& members, double dt) {
    auto& epsP = f.scalarState.at("epsilonP");
    const long n = static_cast<long>(members.size());
    const double K = el_.K, G = el_.G, c = c_;
    const DruckerPragerConstants dp = dp_;
    if (softening_ || mkz_) {
        const ConstantCohesion constant(c);
        const SofteningLaw& law = softening_ ? *softening_ : static_cast<const SofteningLaw&>(constant);
        const MkzModulus::State ms = mkzState(f);
        for (long k = 0; k < n; ++k) {
            const int i = members[k];
            const double Gi = shearModulus(ms, f, i, dt, law.c(epsP[i]));
            const SymmTensor trial = elasticTrial(f.sigma[i], f.strainRate[i], f.spin[i], dt, K, Gi);
            const ReturnResult r = druckerPragerReturn(trial, K, Gi, dp, law, epsP[i]);
            f.sigma[i] = r.sigma;
            epsP[i] += r.dEpsP;
        }
        return;
    }
    for (long k = 0; k < n; ++k) {
        const int i = members[k];
        const SymmTensor trial = elasticTrial(f.sigma[i], f.strainRate[i], f.spin[i], dt, K, G);
        const ReturnResult r = druckerPragerReturn(trial, K, G, dp, c);
        f.sigma[i] = r.sigma;
        epsP[i] += r.dEpsP;
    }
}

SGF_REGISTER(ConstitutiveModel, DruckerPrager, "druckerPrager",
             "non-associated Drucker-Prager, perfectly plastic or softening, return mapping")

} // namespace sgf
