#pragma once
/*---------------------------------------------------------------------------*\
Description
    Monaghan (1992) artificial viscosity, the pair term of the momentum
    equation (formula in ArtificialViscosity.H):
        Pi_ij = (-alpha cbar phi + beta phi^2) / rhobar   if v_ij . r_ij < 0, else 0

Usage
    artificialViscosity { type monaghan; alpha 0.1; beta 0; }

    | keyword | meaning                                  | default |
    | alpha   | linear coefficient (>= 0)                | 1.0     |
    | beta    | quadratic coefficient (>= 0)             | 0       |
\*---------------------------------------------------------------------------*/
#include "submodels/artificialViscosity/ArtificialViscosity.H"

namespace sgf {

class Monaghan : public ArtificialViscosity {
public:
    explicit Monaghan(const Dictionary& d) {
        d.checkKeywords({"type", "alpha", "beta"});
        alpha_ = d.getOrDefault<double>("alpha", 1.0);
        beta_ = d.getOrDefault<double>("beta", 0.0);
        if (alpha_ < 0 || beta_ < 0) d.error("alpha", "alpha and beta must be >= 0");
    }
    bool active() const override { return alpha_ > 0 || beta_ > 0; }
};

} // namespace sgf
