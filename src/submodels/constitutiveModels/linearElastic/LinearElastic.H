#pragma once
/*---------------------------------------------------------------------------*\
Description
    Hypoelastic linear elasticity in rate form (docs/theory.md Eq. 4.1):
        sigma_o = 2G e_dot + K eps_v_dot I,  e_dot = eps_dot - eps_v_dot I/3
    plus the Jaumann rotation. Plane strain keeps sigma_zz (eps_zz_dot = 0).

Usage
    materials { steel { type linearElastic; rho 8000; E 1.92e8; nu 0.3; } }

    | keyword | meaning                         | units  | default |
    | rho     | reference (initial) density     | kg/m^3 | -       |
    | E, nu, K, G | any two elastic constants   | Pa, -  | -       |
\*---------------------------------------------------------------------------*/
#include "submodels/constitutiveModels/ConstitutiveModel.H"

namespace sgf {

class LinearElastic : public ConstitutiveModel {
public:
    LinearElastic(const Dictionary& d, int dim);
    void correctStress(ParticleFields& f, const std::vector<int>& members, double dt) override;
};

/// Elastic trial stress: sigma + Jaumann rotation + 2G de + K dev I over dt.
inline SymmTensor elasticTrial(const SymmTensor& s, const SymmTensor& d, const Vec3& w, double dt, double K, double G) {
    SymmTensor t = s + jaumannIncrement(s, w, dt);
    const double dv = d.tr() * dt, g2 = 2.0 * G * dt, lam = K * dv - g2 * d.tr() / 3.0;
    t.xx += g2 * d.xx + lam;
    t.yy += g2 * d.yy + lam;
    t.zz += g2 * d.zz + lam;
    t.xy += g2 * d.xy;
    t.xz += g2 * d.xz;
    t.yz += g2 * d.yz;
    return t;
}

} // namespace sgf
