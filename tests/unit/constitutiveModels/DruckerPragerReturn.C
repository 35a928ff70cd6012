// Return mapping of druckerPrager: elastic below the yield surface, on the surface after a
// plastic step, apex treatment, pressure kept with zero dilation, matching constants.
#include "submodels/constitutiveModels/druckerPrager/DruckerPrager.H"

#include <cmath>
#include <gtest/gtest.h>

using namespace sgf;

namespace {
double yieldF(const SymmTensor& s, const DruckerPragerConstants& dp, double c) {
    const SymmTensor d = dev(s);
    return std::sqrt(0.5 * ddot(d, d)) + dp.alpha * s.tr() - dp.kappa * c;
}
} // namespace

TEST(DruckerPragerReturn, MatchingConstants) {
    const double t = std::tan(M_PI / 6), s = 0.5;
    auto ps = DruckerPragerConstants::fromAngles(30, 0, "planeStrain");
    EXPECT_NEAR(ps.alpha, t / std::sqrt(9 + 12 * t * t), 1e-14);
    EXPECT_NEAR(ps.kappa, 3 / std::sqrt(9 + 12 * t * t), 1e-14);
    EXPECT_NEAR(ps.alpha, 0.160128153805087, 1e-12);
    auto oc = DruckerPragerConstants::fromAngles(30, 0, "outerCone");
    EXPECT_NEAR(oc.alpha, 2 * s / (std::sqrt(3.0) * (3 - s)), 1e-14);
    EXPECT_NEAR(oc.kappa, 1.2, 1e-12); // 6 cos30 / (sqrt3 * 2.5)
    auto sh = DruckerPragerConstants::fromAngles(0, 0, "shear");
    EXPECT_EQ(sh.alpha, 0.0);
    EXPECT_EQ(sh.kappa, 1.0);
    auto ps0 = DruckerPragerConstants::fromAngles(0, 0, "outerCone");
    EXPECT_NEAR(ps0.kappa, 2 / std::sqrt(3.0), 1e-14); // 1.155 c in pure shear (docs/theory.md Eq. 4.3)
    auto dil = DruckerPragerConstants::fromAngles(30, 10, "planeStrain");
    EXPECT_GT(dil.alphaPsi, 0.0);
    EXPECT_LT(dil.alphaPsi, dil.alpha);
}

TEST(DruckerPragerReturn, ElasticBelowYield) {
    auto dp = DruckerPragerConstants::fromAngles(30, 0, "planeStrain");
    const SymmTensor s(-100e3, 5e3, 0, -80e3, 0, -90e3);
    ASSERT_LT(yieldF(s, dp, 0), 0);
    auto r = druckerPragerReturn(s, 5e6, 2e6, dp, 0);
    EXPECT_EQ(r.mode, 0);
    EXPECT_EQ(r.dEpsP, 0.0);
    EXPECT_EQ(r.sigma.xy, s.xy);
}

TEST(DruckerPragerReturn, EndsOnTheYieldSurfaceKeepingPressure) {
    for (double phi : {0.0, 19.8, 30.0})
        for (double c : {0.0, 10e3}) {
            if (phi == 0 && c == 0) continue;
            auto dp = DruckerPragerConstants::fromAngles(phi, 0, "planeStrain");
            const SymmTensor s(-100e3, 80e3, 10e3, -50e3, -20e3, -90e3);
            ASSERT_GT(yieldF(s, dp, c), 0) << phi;
            auto r = druckerPragerReturn(s, 5e6, 2e6, dp, c);
            EXPECT_EQ(r.mode, 1);
            EXPECT_NEAR(yieldF(r.sigma, dp, c), 0.0, 1e-9 * 100e3) << "phi " << phi << " c " << c;
            EXPECT_NEAR(r.sigma.tr(), s.tr(), 1e-9 * 100e3); // psi = 0: no volumetric plastic flow
            EXPECT_GT(r.dEpsP, 0.0);
            // deviatoric direction is kept (radial return)
            const SymmTensor d0 = dev(s), d1 = dev(r.sigma);
            EXPECT_NEAR(d1.xy / d0.xy, d1.xx / d0.xx, 1e-9);
        }
}

TEST(DruckerPragerReturn, PlasticStrainIsKappaTimesMultiplier) {
    auto dp = DruckerPragerConstants::fromAngles(25, 0, "planeStrain");
    const double G = 2e6, K = 5e6;
    const SymmTensor s(-10e3, 30e3, 0, -10e3, 0, -10e3);
    const double f = yieldF(s, dp, 0);
    auto r = druckerPragerReturn(s, K, G, dp, 0);
    EXPECT_NEAR(r.dEpsP, dp.kappa * f / G, 1e-15); // Eq. 3-42 with dgamma = f/G (psi = 0)
}

TEST(DruckerPragerReturn, ApexForCohesionlessTension) {
    auto dp = DruckerPragerConstants::fromAngles(30, 0, "planeStrain");
    const SymmTensor s(20e3, 1e3, 0, 10e3, 0, 15e3); // tension
    auto r = druckerPragerReturn(s, 5e6, 2e6, dp, 0);
    EXPECT_EQ(r.mode, 2);
    EXPECT_EQ(r.sigma.xx, 0.0);
    EXPECT_EQ(r.sigma.xy, 0.0);
    EXPECT_EQ(r.sigma.tr(), 0.0);
    // with cohesion: the cone tip p = kappa c / (3 alpha)
    const double c = 5e3;
    auto rc = druckerPragerReturn(SymmTensor(50e3, 0, 0, 50e3, 0, 50e3), 5e6, 2e6, dp, c);
    EXPECT_EQ(rc.mode, 2);
    EXPECT_NEAR(rc.sigma.xx, dp.kappa * c / (3 * dp.alpha), 1e-6);
    EXPECT_NEAR(yieldF(rc.sigma, dp, c), 0.0, 1e-6);
}

TEST(DruckerPragerReturn, BadInputNamesKeyword) {
    try {
        DruckerPrager m(Dictionary::fromString("type druckerPrager; rho 2000; E 1e6; nu 0.3; phi 30; phii 3;"), 2);
        FAIL();
    } catch (const InputError& e) { EXPECT_NE(std::string(e.what()).find("phii"), std::string::npos) << e.what(); }
    try {
        DruckerPrager m(Dictionary::fromString("type druckerPrager; rho 2000; E 1e6; phi 30;"), 2);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("exactly two elastic constants"), std::string::npos) << e.what();
    }
}
