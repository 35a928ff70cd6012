// Under a rigid rotation (zero strain rate, constant spin) the Jaumann update rotates the stress
// with the body: sigma(t) = R sigma0 R^T, invariants unchanged.
#include "submodels/constitutiveModels/linearElastic/LinearElastic.H"

#include <cmath>
#include <gtest/gtest.h>

using namespace sgf;

TEST(JaumannObjectivity, RigidRotationRotatesStress) {
    LinearElastic model(Dictionary::fromString("type linearElastic; rho 1000; E 1e7; nu 0.3;"), 2);
    ParticleFields f;
    f.nSoil = 1;
    f.resize(1);
    const SymmTensor s0(-100, 30, 0, -40, 0, -70);
    f.sigma[0] = s0;
    const double Omega = 2.0; // rad/s about z: v = Omega x (-y, x); L = [[0,-W],[W,0]]
    f.spin[0] = {0, 0, 0.5 * (-Omega - Omega)}; // w_xy = (L_xy - L_yx)/2
    const double T = M_PI / (2 * Omega); // a quarter turn
    const int n = 20000;
    const std::vector<int> members{0};
    for (int k = 0; k < n; ++k) model.correctStress(f, members, T / n);
    const double th = Omega * T, c = std::cos(th), s = std::sin(th);
    // R s0 R^T in the x-y plane
    const double xx = c * c * s0.xx - 2 * c * s * s0.xy + s * s * s0.yy;
    const double yy = s * s * s0.xx + 2 * c * s * s0.xy + c * c * s0.yy;
    const double xy = c * s * (s0.xx - s0.yy) + (c * c - s * s) * s0.xy;
    const SymmTensor& r = f.sigma[0];
    EXPECT_NEAR(r.xx, xx, 0.2); // explicit rotation: O(dt) error; no rotation would give xx = -40
    EXPECT_NEAR(r.yy, yy, 0.2);
    EXPECT_NEAR(r.xy, xy, 0.2);
    EXPECT_NEAR(r.zz, s0.zz, 1e-12);
    EXPECT_NEAR(r.tr(), s0.tr(), 1e-9);
    const SymmTensor d0 = dev(s0), d1 = dev(r);
    EXPECT_NEAR(ddot(d1, d1) / ddot(d0, d0), 1.0, 1e-3); // J2 kept to O(dt)
}

TEST(JaumannObjectivity, ElasticUniaxialStrainIncrement) {
    LinearElastic model(Dictionary::fromString("type linearElastic; rho 1000; K 5e6; G 3e6;"), 2);
    ParticleFields f;
    f.nSoil = 1;
    f.resize(1);
    f.strainRate[0] = {-1e-3, 0, 0, 0, 0, 0};
    model.correctStress(f, {0}, 1.0);
    EXPECT_NEAR(f.sigma[0].xx, -(5e6 + 4 * 3e6 / 3) * 1e-3, 1e-6);
    EXPECT_NEAR(f.sigma[0].yy, -(5e6 - 2 * 3e6 / 3) * 1e-3, 1e-6);
    EXPECT_NEAR(f.sigma[0].zz, f.sigma[0].yy, 1e-9); // plane strain keeps sigma_zz
}
