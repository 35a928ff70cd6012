// Peirce viscoplastic Drucker-Prager (Eq. 3-41): the increment satisfies the viscoplastic
// consistency equation, gamma1 -> 0 is the rate-independent return, and a faster loading
// (the same strain increment in a shorter step) mobilises a higher stress.
#include "submodels/constitutiveModels/viscoplasticDruckerPrager/ViscoplasticDruckerPrager.H"

#include <cmath>
#include <vector>
#include <gtest/gtest.h>

using namespace sgf;

namespace {
double q(const SymmTensor& s, const DruckerPragerConstants& dp) {
    const SymmTensor d = dev(s);
    return std::sqrt(0.5 * ddot(d, d)) + dp.alpha * s.tr();
}
const double K = 5e6, G = 2e6;
} // namespace

TEST(ViscoplasticReturn, SatisfiesTheViscoplasticConsistencyEquation) {
    const ConstantCohesion c69(69e3);
    auto soft = SofteningLaw::New(Dictionary::fromString("type linear; cPeak 69e3; Hp -1e7; cResidual 15e3;"));
    const std::vector<const SofteningLaw*> laws{&c69, soft.get()};
    for (const SofteningLaw* law : laws)
        for (double phi : {0.0, 15.0})
            for (double dt : {1e-5, 1e-3}) {
                auto dp = DruckerPragerConstants::fromAngles(phi, 0, "planeStrain");
                const SymmTensor trial(-50e3, 110e3, 0, -20e3, 0, -35e3);
                int it = 0;
                auto r = viscoplasticReturn(trial, K, G, dp, *law, 0.0, dt, 100.0, 0.07, &it);
                ASSERT_EQ(r.mode, 1);
                const double dg = r.dEpsP / dp.kappa;
                const double rate = std::pow(dt / (100.0 * dg + dt), 0.07);
                EXPECT_NEAR(q(r.sigma, dp) * rate, dp.kappa * law->c(r.dEpsP), 1e-8 * 110e3)
                    << "phi " << phi << " dt " << dt;
                EXPECT_GT(q(r.sigma, dp), dp.kappa * law->c(r.dEpsP)); // an overstress
                EXPECT_LT(it, 100);
            }
}

TEST(ViscoplasticReturn, VanishingViscosityIsTheRateIndependentReturn) {
    auto soft = SofteningLaw::New(Dictionary::fromString("type linear; cPeak 69e3; Hp -1e7; cResidual 15e3;"));
    auto dp = DruckerPragerConstants::fromAngles(10, 0, "planeStrain");
    const SymmTensor trial(-50e3, 110e3, 0, -20e3, 0, -35e3);
    const auto ri = druckerPragerReturn(trial, K, G, dp, *soft, 0.002);
    const auto vp = viscoplasticReturn(trial, K, G, dp, *soft, 0.002, 1e-4, 1e-14, 0.07);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(vp.sigma(i, j), ri.sigma(i, j), 1e-9 * 110e3);
    EXPECT_NEAR(vp.dEpsP, ri.dEpsP, 1e-12);
    const auto zero = viscoplasticReturn(trial, K, G, dp, *soft, 0.002, 1e-4, 0.0, 0.07);
    EXPECT_EQ(zero.sigma.xy, ri.sigma.xy); // gamma1 = 0: the same code path, the same bits
}

TEST(ViscoplasticReturn, FasterLoadingMobilisesMoreStrength) {
    // the same shear strain increment applied over shorter and shorter steps
    const ConstantCohesion c(10e3);
    auto dp = DruckerPragerConstants::fromAngles(0, 0, "shear");
    const double dgam = 0.02; // engineering shear strain increment
    double last = 0;
    for (double dt : {1.0, 1e-2, 1e-4}) {
        const SymmTensor trial(0, G * dgam, 0, 0, 0, 0);
        const auto r = viscoplasticReturn(trial, K, G, dp, c, 0.0, dt, 100.0, 0.07);
        const double tau = r.sigma.xy;
        EXPECT_GT(tau, 10e3);
        EXPECT_GT(tau, last) << "dt " << dt;
        last = tau;
    }
}

TEST(ViscoplasticReturn, MaterialNeedsTheViscosityConstants) {
    try {
        ViscoplasticDruckerPrager m(
            Dictionary::fromString(
                "type viscoplasticDruckerPrager; rho 1800; K 5e6; nu 0.45; phi 0; c 10e3; gamma1 100; gamma2 0;"),
            2);
        FAIL() << "expected an error";
    } catch (const InputError& e) { EXPECT_NE(std::string(e.what()).find("gamma2"), std::string::npos) << e.what(); }
    ViscoplasticDruckerPrager ok(
        Dictionary::fromString(
            "type viscoplasticDruckerPrager; rho 1800; K 5e6; nu 0.45; phi 0; c 10e3; gamma1 100; gamma2 0.07;"),
        2);
    EXPECT_DOUBLE_EQ(ok.gamma1(), 100.0);
}
