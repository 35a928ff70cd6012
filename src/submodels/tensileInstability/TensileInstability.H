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

    A remedy acts through one or both of two hooks, and the cloud knows no
    remedy by name (a new one is a folder and one registration line):
      a pair-stress term   S_ij += w_ij (R_i + R_j) in the momentum sums
                           (sph/MomentumSums.H), w a kernel-shaped weight
                           (pairStressWeight), R per particle from its stress
                           (particleStress), optionally less the mean weight
                           of the neighbourhood (removesMeanWeight);
      a pass before a step over the soil's neighbours (beforeStep), with the
                           pair-loop driver and the walls' contacts.

Usage (constant/cloudProperties)
    tensileInstability { type artificialStress; epsilon 0.3; n 4; }
    tensileInstability { type conservativeSmoothing; alpha 0.05; }
    tensileInstability { type none; }
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "core/selection/Registry.H"
#include "particles/NeighbourList.H"
#include "particles/ParticleFields.H"
#include "sph/WallContacts.H"
#include "submodels/kernels/Kernel.H"

#include <memory>
#include <string>
#include <vector>

namespace sgf {

/// What a pass over the soil's neighbours before a step gets (TensileInstability::beforeStep).
struct NeighbourPass {
    ParticleFields& f;
    const NeighbourList& nl;
    const std::vector<long>& ranges; ///< the thread ranges of the soil
    const Kernel& kernel;
    const WallContacts& walls;
    int dim;
};

class TensileInstability {
public:
    using Registry = sgf::Registry<TensileInstability, const Dictionary&>;
    static std::unique_ptr<TensileInstability> New(const Dictionary& d);
    virtual ~TensileInstability() = default;
    virtual std::string describe() const = 0;
    /// Made once the cloud's kernel and particle spacing are known.
    virtual void setup(const Kernel& kernel, double dx) {}

    // ---- a pair-stress term ----
    /// The weight w against r^2, or null: no pair-stress term.
    virtual const KernelTable* pairStressWeight() const { return nullptr; }
    /// R of a particle of stress sigma and density rho; false (and R = 0) when it has none.
    virtual bool particleStress(const SymmTensor& sigma, double rho, SymmTensor& R) const { return false; }
    /// Subtract the mean weight of each particle's neighbourhood from w_ij (sph/CorrectionMatrix.H).
    virtual bool removesMeanWeight() const { return false; }

    // ---- a pass before each step ----
    /// True when the remedy has a pass before each step.
    virtual bool passesBeforeStep() const { return false; }
    virtual void beforeStep(const NeighbourPass& pass) {}
};

} // namespace sgf
