#pragma once
/*---------------------------------------------------------------------------*\
Description
    Artificial-viscosity family (docs/theory.md Eq. 2.6). `monaghan` (Monaghan 1992):
        Pi_ij = (-alpha cbar phi + beta phi^2) / rhobar   if v_ij . r_ij < 0
        phi   = h v_ij . r_ij / (|r_ij|^2 + 0.01 h^2)
    `none` compiles the term out of the interaction loop.

Usage
    artificialViscosity { type monaghan; alpha 0.1; beta 0; }   // or { type none; }

    | keyword | meaning            | default |
    | alpha   | linear coefficient | 1.0     |
    | beta    | quadratic one      | 0       |
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "core/selection/Registry.H"

#include <algorithm>
#include <memory>

namespace sgf {

class ArtificialViscosity {
public:
    using Registry = sgf::Registry<ArtificialViscosity, const Dictionary&>;
    static std::unique_ptr<ArtificialViscosity> New(const Dictionary& d);
    virtual ~ArtificialViscosity() = default;
    virtual bool active() const = 0;
    double alpha() const { return alpha_; }
    double beta() const { return beta_; }

    /// Pi_ij for one pair (vr = v_ij . r_ij, r2 = |r_ij|^2).
    /// Branch-free (zero when the pair separates) with one division, for the pair loop.
    static double pi(double vr, double r2, double h, double cbar, double rhobar, double alpha, double beta) {
        const double hv = h * std::min(vr, 0.0), q = r2 + 0.01 * h * h;
        // (-alpha cbar phi + beta phi^2) / rhobar with phi = hv / q
        return hv * (beta * hv - alpha * cbar * q) / (q * q * rhobar);
    }

protected:
    double alpha_ = 0, beta_ = 0;
};

} // namespace sgf
