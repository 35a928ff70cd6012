#pragma once
/*---------------------------------------------------------------------------*\
Description
    Exponential softening towards the residual cohesion:
        c(epsP) = cResidual + (cPeak - cResidual) exp(-eta epsP)

Usage
    softening { type exponential; cPeak 69e3; cResidual 15e3; eta 20; }

    | keyword   | meaning                          | units | default |
    | cPeak     | peak cohesion                    | Pa    | -       |
    | cResidual | residual cohesion (<= cPeak)     | Pa    | 0       |
    | eta       | decay rate (epsP of 1/e: 1/eta)  | -     | -       |
\*---------------------------------------------------------------------------*/
#include "submodels/softeningLaws/SofteningLaw.H"

#include <cmath>

namespace sgf {

class ExponentialSoftening : public SofteningLaw {
public:
    explicit ExponentialSoftening(const Dictionary& d)
        : cf_(d.get<double>("cPeak")), cr_(d.getOrDefault<double>("cResidual", 0.0)), eta_(d.get<double>("eta")) {
        d.checkKeywords({"type", "cPeak", "cResidual", "eta"});
        if (cf_ < 0) d.error("cPeak", "the peak cohesion must be >= 0");
        if (cr_ < 0 || cr_ > cf_) d.error("cResidual", "the residual cohesion must lie in [0, cPeak]");
        if (eta_ < 0) d.error("eta", "the decay rate must be >= 0");
    }
    double c(double e) const override { return cr_ + (cf_ - cr_) * std::exp(-eta_ * e); }
    double Hp(double e) const override { return -eta_ * (cf_ - cr_) * std::exp(-eta_ * e); }

private:
    double cf_, cr_, eta_;
};

} // namespace sgf
