#pragma once
/*---------------------------------------------------------------------------*\
Description
    Cyclic nonlinearity inside the yield surface (docs/theory.md §7; Chen 2013
    Section 3.3.3; Matasovic & Vucetic 1993): the shear modulus of the elastic
    predictor follows the modified Kondner-Zelasko backbone with Masing
    unloading and reloading,
        tau = tau_rev + G0* (g - g_rev) / (1 + a (|g - g_rev| / (n g_r))^b),
    n = 1 on first loading, n = 2 after the first reversal, through its
    tangent modulus
        G = G0* [1 + a (1 - b) x^b] / [1 + a x^b]^2,  x = |g - g_rev| / (n g_r),
    in the octahedral 3-D form: g = gamma_oct = 2 sqrt(e:e/3) of the deviatoric
    strain since the reversal point, g_r = tau_f,oct / G0*,
    tau_f,oct = sqrt(2/3) (kappa c - alpha I1). Backbone degradation with
    softening: G0* = G0 (c(epsP) / c(0))^d.

    Load reversal (documented rule): at each step the octahedral distance of
    the strain from the last reversal point is compared with the previous
    step's; when it decreases, the previous strain becomes the reversal point
    and n = 2 from then on. The midpoint of the step's distance enters x.

    State per particle (written with each time folder, restored on restart):
        mkzStrain    accumulated strain (tensor)
        mkzReversal  strain at the last reversal (tensor)
        mkzBranch    1 before the first reversal, 2 after
        mkzDistance  octahedral distance from the reversal point at the last step

Usage (inside a druckerPrager or viscoplasticDruckerPrager material)
    mkz { a 1.1; b 0.65; d 1.5; }

    | keyword | meaning                                   | default |
    | a       | MKZ curvature coefficient                 | -       |
    | b       | MKZ exponent                              | -       |
    | d       | backbone degradation exponent with c      | 0       |
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "particles/ParticleFields.H"

namespace sgf {

class MkzModulus {
public:
    explicit MkzModulus(const Dictionary& d);
    void addState(ParticleFields& f) const;
    /// The model's per-particle state arrays, looked up once per update (not per particle).
    struct State {
        SymmTensor* strain = nullptr;
        SymmTensor* reversal = nullptr;
        double* branch = nullptr;
        double* distance = nullptr;
    };
    State state(ParticleFields& f) const;
    /// Tangent shear modulus of particle i for the coming step of length dt (strain rate
    /// f.strainRate[i]); advances its strain, reversal point and branch. G0 elastic modulus,
    /// cRatio = c(epsP)/c(0), tauF = tau_f,oct at the current stress.
    double step(const State& s, const ParticleFields& f, int i, double dt, double G0, double cRatio, double tauF) const;
    double a() const { return a_; }
    double b() const { return b_; }

private:
    double a_, b_, d_;
};

} // namespace sgf
