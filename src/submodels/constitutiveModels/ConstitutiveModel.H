#pragma once
/*---------------------------------------------------------------------------*\
Description
    Constitutive-model family: advances the stress of one material's particles
    over dt from their strain rate and spin. Every model applies the Jaumann
    rotation explicitly (docs/theory.md Eq. 2.5: dsigma/dt = sigma_o + w.sigma - sigma.w)
    and its own material part (elastic predictor / return mapping).
    Elastic constants: any two of E, nu, K, G.

Usage (one entry per material in constant/cloudProperties)
    materials
    {
        sand { type druckerPrager; rho 2650; E 1.8e6; nu 0.3; phi 19.8; }
    }
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "core/selection/Registry.H"
#include "particles/ParticleFields.H"

#include <memory>
#include <string>
#include <vector>

namespace sgf {

struct ElasticConstants {
    double K = 0, G = 0;
    /// Read any two of E, nu, K, G from d (error names the keywords when not exactly two).
    static ElasticConstants read(const Dictionary& d);
    double E() const { return 9 * K * G / (3 * K + G); }
    double nu() const { return (3 * K - 2 * G) / (2 * (3 * K + G)); }
};

class ConstitutiveModel {
public:
    /// Constructor arguments: material dictionary, spatial dimension (2 = plane strain).
    using Registry = sgf::Registry<ConstitutiveModel, const Dictionary&, int>;
    static std::unique_ptr<ConstitutiveModel> New(const Dictionary& d, int dim);

    ConstitutiveModel(const Dictionary& d, int dim);
    virtual ~ConstitutiveModel() = default;

    /// Advance sigma of particles `members` over dt. Serial: the cloud calls it from each
    /// thread with the members in that thread's particle range (see SphCloud::updateStress).
    virtual void correctStress(ParticleFields& f, const std::vector<int>& members, double dt) = 0;
    /// Declare per-particle state fields this model needs (called once, before use).
    virtual void addState(ParticleFields& f) {}
    /// P-wave speed sqrt((K + 4G/3)/rho) for the time step and artificial viscosity.
    double waveSpeed(double rho) const { return std::sqrt((el_.K + 4.0 * el_.G / 3.0) / rho); }
    const ElasticConstants& elastic() const { return el_; }
    double rho0() const { return rho0_; }
    int dim() const { return dim_; }

    /// Keywords every material accepts (type, rho, elastic constants).
    static std::vector<std::string> commonKeywords();

protected:
    ElasticConstants el_;
    double rho0_;
    int dim_;
};

/// The explicit Jaumann rotation increment dt (W.sigma - sigma.W), W from the spin (w_yz, w_xz, w_xy).
inline SymmTensor jaumannIncrement(const SymmTensor& s, const Vec3& w, double dt) {
    const double wyz = w.x, wxz = w.y, wxy = w.z;
    // A = W.sigma with W = [[0,wxy,wxz],[-wxy,0,wyz],[-wxz,-wyz,0]]; increment = A + A^T
    const double a00 = wxy * s.xy + wxz * s.xz, a01 = wxy * s.yy + wxz * s.yz, a02 = wxy * s.yz + wxz * s.zz;
    const double a10 = -wxy * s.xx + wyz * s.xz, a11 = -wxy * s.xy + wyz * s.yz, a12 = -wxy * s.xz + wyz * s.zz;
    const double a20 = -wxz * s.xx - wyz * s.xy, a21 = -wxz * s.xy - wyz * s.yy, a22 = -wxz * s.xz - wyz * s.yz;
    return {dt * 2 * a00, dt * (a01 + a10), dt * (a02 + a20), dt * 2 * a11, dt * (a12 + a21), dt * 2 * a22};
}

} // namespace sgf
