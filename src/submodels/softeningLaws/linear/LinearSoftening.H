#pragma once
/*---------------------------------------------------------------------------*\
Description
    Linear softening (the three-point relation of Chen 2013 Fig. 4-16):
        c(epsP) = max(cResidual, cPeak + Hp epsP)

Usage
    softening { type linear; cPeak 69e3; Hp -1e7; cResidual 15e3; }

    | keyword   | meaning                          | units | default |
    | cPeak     | peak cohesion c_f                | Pa    | -       |
    | Hp        | slope dc/depsP (<= 0)            | Pa    | -       |
    | cResidual | residual floor c_r (<= cPeak)    | Pa    | 0       |
\*---------------------------------------------------------------------------*/
#include "submodels/softeningLaws/SofteningLaw.H"

#include <algorithm>

namespace sgf {

class LinearSoftening : public SofteningLaw {
public:
    explicit LinearSoftening(const Dictionary& d)
        : cf_(d.get<double>("cPeak")), hp_(d.get<double>("Hp")), cr_(d.getOrDefault<double>("cResidual", 0.0)) {
        d.checkKeywords({"type", "cPeak", "Hp", "cResidual"});
        if (cf_ < 0) d.error("cPeak", "the peak cohesion must be >= 0");
        if (hp_ > 0) d.error("Hp", "a softening slope must be <= 0 (hardening is not supported)");
        if (cr_ < 0 || cr_ > cf_) d.error("cResidual", "the residual cohesion must lie in [0, cPeak]");
    }
    double c(double e) const override { return std::max(cr_, cf_ + hp_ * e); }
    double Hp(double e) const override { return cf_ + hp_ * e > cr_ ? hp_ : 0.0; }

private:
    double cf_, hp_, cr_;
};

} // namespace sgf
