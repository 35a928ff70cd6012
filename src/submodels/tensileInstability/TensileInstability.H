#pragma once
/*---------------------------------------------------------------------------*\
Description
    Remedies for the tensile instability of SPH in solids (docs/theory.md §2.2, §2.3;
    study App. B): under tension, particles clump. Selected once per cloud:

    `none`                  nothing (the default): no code in the pair loop.
    `artificialStress`      Monaghan (2000), Gray, Monaghan & Swift (2001): a
                            repulsive term f_ij^n (R_i + R_j) in the momentum
                            equation, R from the tensile principal stresses
                            (artificialStress/ArtificialStress.H).
    `conservativeSmoothing` Randles & Libersky (1996): velocity and density
                            relaxed towards their neighbour average each step
                            (conservativeSmoothing/ConservativeSmoothing.H).

Usage (constant/cloudProperties)
    tensileInstability { type artificialStress; epsilon 0.3; n 4; }
    tensileInstability { type conservativeSmoothing; alpha 0.05; }
    tensileInstability { type none; }
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "core/selection/Registry.H"

#include <memory>

namespace sgf {

class TensileInstability {
public:
    using Registry = sgf::Registry<TensileInstability, const Dictionary&>;
    enum class Kind { none, artificialStress, conservativeSmoothing };
    static std::unique_ptr<TensileInstability> New(const Dictionary& d);
    virtual ~TensileInstability() = default;
    virtual Kind kind() const = 0;
    virtual std::string describe() const = 0;
};

} // namespace sgf
