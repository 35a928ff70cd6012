#pragma once
/*---------------------------------------------------------------------------*\
Description
    Artificial-viscosity family (docs/theory.md Eq. 2.6): the pair term Pi_ij
    of the momentum sums (sph/MomentumSums.H). A model is a pair formula, a
    small value type
        struct Formula {
            static constexpr bool active = true;   // false: no term at all
            double operator()(double vr, double r2, double h, double cbar, double rhobar) const;
        };
    (vr = v_ij . r_ij, r2 = |r_ij|^2, cbar and rhobar the pair's mean sound
    speed and density), and a class derived from ViscosityModel<Formula>
    (ViscosityModel.H), which compiles the momentum sums with the formula
    inlined: a new model is its folder and one registration line, and pays
    no call per pair.

Usage
    artificialViscosity { type monaghan; alpha 0.1; beta 0; }   // or { type none; }
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "core/selection/Registry.H"

#include <memory>
#include <string>

namespace sgf {

struct MomentumInput;

class ArtificialViscosity {
public:
    using Registry = sgf::Registry<ArtificialViscosity, const Dictionary&>;
    static std::unique_ptr<ArtificialViscosity> New(const Dictionary& d);
    virtual ~ArtificialViscosity() = default;
    /// False when the term vanishes (then the sums are compiled without it).
    virtual bool active() const = 0;
    /// The momentum sums with this model's pair formula (ViscosityModel.H).
    virtual void momentumSums(const MomentumInput& in) const = 0;
};

} // namespace sgf
