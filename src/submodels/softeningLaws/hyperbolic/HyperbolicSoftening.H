#pragma once
/*---------------------------------------------------------------------------*\
Description
    Hyperbolic softening (Lo 1972, as we read the study: docs/theory.md Eq. 5.2):
        c(epsP) = max(cResidual, cPeak - epsP / (k1 + k2 epsP))
    The initial slope is -1/k1. The study quotes k1 = 0.12, k2 = 0.39 with c in kPa
    (units 1/kPa); in SI (c in Pa) that is k1 = 1.2e-4, k2 = 3.9e-4 [1/Pa].

Usage
    softening { type hyperbolic; cPeak 2.68e3; k1 1.2e-4; k2 3.9e-4; cResidual 1.4e3; }

    | keyword   | meaning                          | units | default |
    | cPeak     | peak cohesion c_f                | Pa    | -       |
    | k1        | initial compliance (slope -1/k1) | 1/Pa  | -       |
    | k2        | asymptote: c -> cPeak - 1/k2     | 1/Pa  | -       |
    | cResidual | residual floor (<= cPeak)        | Pa    | 0       |
\*---------------------------------------------------------------------------*/
#include "submodels/softeningLaws/SofteningLaw.H"

#include <algorithm>

namespace sgf {

class HyperbolicSoftening : public SofteningLaw {
public:
    explicit HyperbolicSoftening(const Dictionary& d)
        : cf_(d.get<double>("cPeak")), k1_(d.get<double>("k1")), k2_(d.get<double>("k2")),
          cr_(d.getOrDefault<double>("cResidual", 0.0)) {
        d.checkKeywords({"type", "cPeak", "k1", "k2", "cResidual"});
        if (cf_ < 0) d.error("cPeak", "the peak cohesion must be >= 0");
        if (!(k1_ > 0)) d.error("k1", "k1 must be > 0 (the initial slope is -1/k1)");
        if (k2_ < 0) d.error("k2", "k2 must be >= 0");
        if (cr_ < 0 || cr_ > cf_) d.error("cResidual", "the residual cohesion must lie in [0, cPeak]");
    }
    double c(double e) const override { return std::max(cr_, raw(e)); }
    double Hp(double e) const override {
        const double q = k1_ + k2_ * e;
        return raw(e) > cr_ ? -k1_ / (q * q) : 0.0;
    }

private:
    double raw(double e) const { return cf_ - e / (k1_ + k2_ * e); }
    double cf_, k1_, k2_, cr_;
};

} // namespace sgf
