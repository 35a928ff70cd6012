#pragma once
/*---------------------------------------------------------------------------*\
Description
    The base of an artificial-viscosity model with the pair formula `Formula`
    (ArtificialViscosity.H): it runs the momentum sums (sph/MomentumSums.H)
    compiled with the formula inlined, or without the term while the model
    is not active. The sums are instantiated in the model's own .C file.
\*---------------------------------------------------------------------------*/
#include "sph/MomentumSums.H"
#include "submodels/artificialViscosity/ArtificialViscosity.H"

namespace sgf {

template <class Formula> class ViscosityModel : public ArtificialViscosity {
public:
    /// The formula with this model's coefficients.
    virtual Formula formula() const = 0;
    void momentumSums(const MomentumInput& in) const override {
        if (active())
            runMomentumSums(formula(), in);
        else
            runMomentumSums(NoViscosityFormula{}, in);
    }
};

} // namespace sgf
