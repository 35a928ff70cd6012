#include "submodels/constitutiveModels/mkz/MkzModulus.H"

#include <cmath>

namespace sgf {

namespace {
double octahedral(const SymmTensor& e) { // gamma_oct = 2 sqrt(dev(e):dev(e)/3)
    const SymmTensor d = dev(e);
    return 2.0 * std::sqrt(ddot(d, d) / 3.0);
}
} // namespace

MkzModulus::MkzModulus(const Dictionary& d)
    : a_(d.get<double>("a")), b_(d.get<double>("b")), d_(d.getOrDefault<double>("d", 0.0)) {
    d.checkKeywords({"a", "b", "d"});
    if (a_ < 0) d.error("a", "expected a >= 0");
    if (!(b_ > 0 && b_ <= 1)) d.error("b", "expected 0 < b <= 1");
    if (d_ < 0) d.error("d", "expected d >= 0");
}

void MkzModulus::addState(ParticleFields& f) const {
    f.addSymmTensor("mkzStrain");
    f.addSymmTensor("mkzReversal");
    f.addScalar("mkzBranch", 1.0);
    f.addScalar("mkzDistance", 0.0);
}

MkzModulus::State MkzModulus::state(ParticleFields& f) const {
    return {f.tensorState.at("mkzStrain").data(), f.tensorState.at("mkzReversal").data(),
            f.scalarState.at("mkzBranch").data(), f.scalarState.at("mkzDistance").data()};
}

double MkzModulus::step(const State& s, const ParticleFields& f, int i, double dt, double G0, double cRatio,
                        double tauF) const {
    SymmTensor& e = s.strain[i];
    SymmTensor& rev = s.reversal[i];
    double& branch = s.branch[i];
    double& last = s.distance[i];
    const SymmTensor de = dt * f.strainRate[i];
    const SymmTensor eNew = e + de;
    double dNew = octahedral(eNew - rev);
    if (dNew < last) { // the strain turned back: reversal at the previous strain
        rev = e;
        branch = 2.0;
        dNew = octahedral(eNew - rev);
    }
    const double dMid = octahedral(e + 0.5 * de - rev);
    e = eNew;
    last = dNew;
    const double G0s = G0 * (d_ > 0 && cRatio != 1.0 ? std::pow(std::max(cRatio, 0.0), d_) : 1.0);
    if (!(tauF > 0) || !(G0s > 0)) return G0s;
    const double gr = tauF / G0s;
    const double xb = std::pow(dMid / (branch * gr), b_);
    const double q = 1.0 + a_ * xb;
    return G0s * (1.0 + a_ * (1.0 - b_) * xb) / (q * q);
}

} // namespace sgf
