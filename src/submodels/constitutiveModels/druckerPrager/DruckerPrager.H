#pragma once
/*---------------------------------------------------------------------------*\
Description
    Drucker-Prager elastoplasticity, non-associated, perfectly plastic or with
    a strain-softening cohesion c(epsP) (docs/theory.md §4; de Souza Neto, Peric &
    Owen 2008 §8.3):
        f   = sqrt(J2) + alpha I1 - kappa c
        Phi = sqrt(J2) + alphaPsi I1
    Return mapping: trial s*, p*; if f* > 0,
        dgamma = f* / (G + 9 alpha K alphaPsi),
        s = (1 - G dgamma / sqrt(J2*)) s*,  p = p* - 3 K alphaPsi dgamma;
    with softening, dgamma solves the consistency equation (docs/theory.md Eq. 4.7)
        sqrt(J2*) - G dgamma + 3 alpha (p* - 3 K alphaPsi dgamma) - kappa c(epsP_n + kappa dgamma) = 0
    by a Newton iteration safeguarded by bisection (the slope -G - 9 alpha K alphaPsi
    - kappa^2 Hp can vanish for steep softening);
    if the cone return passes the apex (sqrt(J2*) < G dgamma) the stress is put
    on the apex, p = kappa c / (3 alpha), s = 0 (for c = 0: sigma = 0, the
    "tension cracking" treatment of Bui et al. 2008).
    Accumulated equivalent plastic strain epsilonP += kappa dgamma (Eq. 3-42).
    Constants from the Mohr-Coulomb angles (docs/theory.md Eq. 4.3):
        planeStrain: alpha = tan(phi)/sqrt(9 + 12 tan^2 phi), kappa = 3/sqrt(9 + 12 tan^2 phi)
        outerCone:   alpha = 2 sin(phi)/(sqrt3 (3 - sin phi)), kappa = 6 cos(phi)/(sqrt3 (3 - sin phi))
        innerCone:   alpha = 2 sin(phi)/(sqrt3 (3 + sin phi)), kappa = 6 cos(phi)/(sqrt3 (3 + sin phi))
        shear:       alpha = tan(phi)/3 ... with kappa = 1 (for phi = 0: sqrt(J2) <= c)

Usage
    materials
    {
        sand
        {
            type druckerPrager; rho 2650; K 0.7e6; nu 0.3;
            phi 19.8; psi 0; c 0; matching planeStrain;
        }
        clay
        {
            type druckerPrager; rho 1800; K 5e6; nu 0.45; phi 0; matching shear;
            softening { type linear; cPeak 69e3; Hp -1e7; cResidual 15e3; }
        }
    }

    | keyword  | meaning                                   | units | default            |
    | phi      | friction angle                            | deg   | -                  |
    | psi      | dilation angle                            | deg   | 0                  |
    | c        | cohesion (perfect plasticity)             | Pa    | 0                  |
    | softening| c(epsP) law instead of c (SofteningLaw.H) | -     | none               |
    | mkz      | cyclic nonlinearity inside the yield surface (mkz/MkzModulus.H) | - | none |
    | matching | planeStrain, outerCone, innerCone, shear  | -     | planeStrain (2-D), outerCone (3-D) |

References
    Bui, Fukagawa, Sako & Ohno (2008) Int J Numer Anal Meth Geomech 32:1537.
    Chen (2013) Eq. 2-8…2-12, 3-36…3-42.
\*---------------------------------------------------------------------------*/
#include "submodels/constitutiveModels/ConstitutiveModel.H"
#include "submodels/constitutiveModels/mkz/MkzModulus.H"
#include "submodels/softeningLaws/SofteningLaw.H"

#include <memory>

namespace sgf {

struct DruckerPragerConstants {
    double alpha = 0, kappa = 1, alphaPsi = 0;
    static DruckerPragerConstants fromAngles(double phiDeg, double psiDeg, const std::string& matching);
};

/// Result of one return mapping.
struct ReturnResult {
    SymmTensor sigma;
    double dEpsP = 0; ///< increment of the accumulated equivalent plastic strain
    int mode = 0; ///< 0 elastic, 1 cone, 2 apex
};

/// The smooth-cone return of the trial (deviator s, pressure p, sqrt(J2) of s) for the
/// multiplier dgamma: s scaled by 1 - G dgamma / sqrt(J2), p moved by the dilation.
ReturnResult coneReturn(const SymmTensor& s, double p, double sqrtJ2, double dgamma, double K, double G,
                        const DruckerPragerConstants& dp);

/// Rate-independent return mapping of a trial stress (perfect plasticity, cohesion c).
ReturnResult druckerPragerReturn(const SymmTensor& trial, double K, double G, const DruckerPragerConstants& dp,
                                 double c);

/// Rate-independent return mapping with a softening cohesion c(epsP) from epsP0;
/// `iterations` (if given) receives the Newton/bisection iteration count.
ReturnResult druckerPragerReturn(const SymmTensor& trial, double K, double G, const DruckerPragerConstants& dp,
                                 const SofteningLaw& law, double epsP0, int* iterations = nullptr);

class DruckerPrager : public ConstitutiveModel {
public:
    DruckerPrager(const Dictionary& d, int dim);
    void addState(ParticleFields& f) override;
    void correctStress(ParticleFields& f, const std::vector<int>& members, double dt) override;
    const DruckerPragerConstants& constants() const { return dp_; }
    double cohesion() const { return c_; }
    const SofteningLaw* softening() const { return softening_.get(); }
    const MkzModulus* mkz() const { return mkz_.get(); }

protected:
    /// For models built on this one: their own keywords are allowed besides these.
    DruckerPrager(const Dictionary& d, int dim, const std::vector<std::string>& extraKeywords);
    /// Shear modulus of particle i's elastic predictor over dt: G, or the MKZ tangent (which
    /// advances the MKZ state) when the material has one.
    /// The MKZ state arrays (empty without mkz), for shearModulus.
    MkzModulus::State mkzState(ParticleFields& f) const { return mkz_ ? mkz_->state(f) : MkzModulus::State{}; }
    double shearModulus(const MkzModulus::State& ms, const ParticleFields& f, int i, double dt, double cNow) const;

private:
    DruckerPragerConstants dp_;
    double c_;
    std::unique_ptr<SofteningLaw> softening_;
    std::unique_ptr<MkzModulus> mkz_;
};

} // namespace sgf
