#pragma once
/*---------------------------------------------------------------------------*\
Description
    Monaghan (1992) artificial viscosity, docs/theory.md Eq. 2.6:
        Pi_ij = (-alpha cbar phi + beta phi^2) / rhobar   if v_ij . r_ij < 0, else 0
        phi   = h v_ij . r_ij / (|r_ij|^2 + 0.01 h^2)
    With alpha = beta = 0 the term is compiled out of the sums.

Usage
    artificialViscosity { type monaghan; alpha 0.1; beta 0; }

    | keyword | meaning                                  | default |
    | alpha   | linear coefficient (>= 0)                | 1.0     |
    | beta    | quadratic coefficient (>= 0)             | 0       |
\*---------------------------------------------------------------------------*/
#include "submodels/artificialViscosity/ViscosityModel.H"

#include <algorithm>

namespace sgf {

struct MonaghanFormula {
    static constexpr bool active = true;
    double alpha = 1.0, beta = 0.0;
    /// Branch-free (zero when the pair separates) with one division.
    double operator()(double vr, double r2, double h, double cbar, double rhobar) const {
        const double hv = h * std::min(vr, 0.0), q = r2 + 0.01 * h * h;
        // (-alpha cbar phi + beta phi^2) / rhobar with phi = hv / q
        return hv * (beta * hv - alpha * cbar * q) / (q * q * rhobar);
    }
};

class Monaghan : public ViscosityModel<MonaghanFormula> {
public:
    explicit Monaghan(const Dictionary& d);
    bool active() const override { return f_.alpha > 0 || f_.beta > 0; }
    MonaghanFormula formula() const override { return f_; }

private:
    MonaghanFormula f_;
};

} // namespace sgf
