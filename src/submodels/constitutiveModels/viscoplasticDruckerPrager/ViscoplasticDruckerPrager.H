#pragma once
/*---------------------------------------------------------------------------*\
Description
    Drucker-Prager with Peirce viscoplasticity (Chen 2013 Section 3.3.2,
    docs/theory.md §6): outside the yield surface the plastic multiplier rate is
        lambdaDot = (1/gamma1) [ (q(sigma)/sigmaY)^(1/gamma2) - 1 ],
        q = sqrt(J2) + alpha I1,  sigmaY = kappa c(epsP),
    so the stress may exceed the static strength by an amount that grows with
    the strain rate. The increment solves Eq. 3-41,
        F(dg) = [sqrt(J2*) - G dg + 3 alpha (p* - 3 K alphaPsi dg)] (dt/(gamma1 dg + dt))^gamma2
                - kappa c(epsP_n + kappa dg) = 0,
    by Newton with the derivative of docs/theory.md Eq. 6.3, safeguarded by
    bisection (F is steep near dg = 0: docs/theory.md §6). gamma1 -> 0 is the
    rate-independent model (druckerPrager), to round-off. The cohesion is
    constant (c) or softens (softening { ... }, SofteningLaw.H); the
    viscosity regularises softening, so results converge with the spacing.

Usage
    materials
    {
        clay
        {
            type viscoplasticDruckerPrager; rho 1800; K 5e6; nu 0.45; phi 0; matching shear;
            softening { type linear; cPeak 69e3; Hp -1e7; cResidual 15e3; }
            gamma1 100; gamma2 0.07;
        }
    }

    | keyword   | meaning                                        | units | default |
    | gamma1    | viscosity time (0: rate independent)           | s     | -       |
    | gamma2    | rate exponent                                  | -     | -       |
    | (others)  | as druckerPrager: phi psi c softening matching mkz | - | -     |

References
    Peirce, Shih & Needleman (1984); Chen (2013) Eq. 3-38…3-42.
\*---------------------------------------------------------------------------*/
#include "submodels/constitutiveModels/druckerPrager/DruckerPrager.H"

namespace sgf {

/// One viscoplastic return over dt from epsP0 (Eq. 3-41); `iterations` receives the count.
ReturnResult viscoplasticReturn(const SymmTensor& trial, double K, double G, const DruckerPragerConstants& dp,
                                const SofteningLaw& law, double epsP0, double dt, double gamma1, double gamma2,
                                int* iterations = nullptr);

class ViscoplasticDruckerPrager : public DruckerPrager {
public:
    ViscoplasticDruckerPrager(const Dictionary& d, int dim);
    void correctStress(ParticleFields& f, const std::vector<int>& members, double dt) override;
    double gamma1() const { return gamma1_; }
    double gamma2() const { return gamma2_; }

private:
    double gamma1_, gamma2_;
    ConstantCohesion constant_;
};

} // namespace sgf
