#pragma once
/*---------------------------------------------------------------------------*\
Description
    Strain-softening family (docs/theory.md §5; Chen 2013
    Sections 3.5.2, 4.4.1): the cohesion as a function of the accumulated
    equivalent plastic strain, c(epsP), and the plastic modulus
    Hp = dc/depsP (negative while softening, 0 on the residual floor).
    Selected by a `softening { type ...; }` sub-dictionary of a material;
    the Drucker-Prager return mapping then solves its consistency equation
    by Newton (DruckerPrager.H).

Usage
    softening { type linear; cPeak 69e3; Hp -1e7; cResidual 15e3; }
    softening { type hyperbolic; cPeak 2.68e3; k1 1.2e-4; k2 3.9e-4; cResidual 1.4e3; }
    softening { type exponential; cPeak 69e3; cResidual 15e3; eta 20; }
    softening { type table; epsilonP (0 0.05 0.2); c (69e3 30e3 15e3); }

    (each law's own header, e.g. linear/LinearSoftening.H, has its keyword table)
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "core/selection/Registry.H"

#include <memory>

namespace sgf {

class SofteningLaw {
public:
    using Registry = sgf::Registry<SofteningLaw, const Dictionary&>;
    /// Build from a `softening { type ...; }` dictionary.
    static std::unique_ptr<SofteningLaw> New(const Dictionary& d);
    virtual ~SofteningLaw() = default;
    /// Cohesion [Pa] at accumulated equivalent plastic strain epsP >= 0.
    virtual double c(double epsP) const = 0;
    /// Plastic modulus dc/depsP [Pa] at epsP (one-sided, towards larger epsP).
    virtual double Hp(double epsP) const = 0;
};

/// A cohesion that does not change (models use it where no softening law is given).
class ConstantCohesion : public SofteningLaw {
public:
    explicit ConstantCohesion(double c) : c_(c) {}
    double c(double) const override { return c_; }
    double Hp(double) const override { return 0.0; }

private:
    double c_;
};

} // namespace sgf
