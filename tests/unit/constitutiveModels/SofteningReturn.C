// Strain-softening laws (c(epsP), Hp = dc/depsP) and the Drucker-Prager return mapping with a
// softening cohesion: ends on the softened yield surface (consistency residual ~ 0), recovers
// perfect plasticity for a flat law, converges where the plain Newton slope changes sign.
#include "submodels/constitutiveModels/druckerPrager/DruckerPrager.H"
#include "submodels/softeningLaws/SofteningLaw.H"

#include <cmath>
#include <gtest/gtest.h>

using namespace sgf;

namespace {
std::unique_ptr<SofteningLaw> law(const std::string& text) { return SofteningLaw::New(Dictionary::fromString(text)); }
double yieldF(const SymmTensor& s, const DruckerPragerConstants& dp, double c) {
    const SymmTensor d = dev(s);
    return std::sqrt(0.5 * ddot(d, d)) + dp.alpha * s.tr() - dp.kappa * c;
}
const char* kLaws[] = {
    "type linear; cPeak 69e3; Hp -1e7; cResidual 15e3;",
    "type hyperbolic; cPeak 2.68e3; k1 1.2e-4; k2 3.9e-4; cResidual 1.4e3;",
    "type exponential; cPeak 69e3; cResidual 15e3; eta 20;",
    "type table; epsilonP (0 0.002 0.01); c (69e3 40e3 15e3);",
};
} // namespace

TEST(SofteningLaws, PeakFloorAndSlopeAgreeWithTheirFormulas) {
    auto lin = law(kLaws[0]);
    EXPECT_DOUBLE_EQ(lin->c(0), 69e3);
    EXPECT_DOUBLE_EQ(lin->c(0.002), 69e3 - 2e4);
    EXPECT_DOUBLE_EQ(lin->c(1.0), 15e3); // floor
    EXPECT_DOUBLE_EQ(lin->Hp(0.001), -1e7);
    EXPECT_DOUBLE_EQ(lin->Hp(1.0), 0.0);
    auto hyp = law(kLaws[1]);
    EXPECT_NEAR(hyp->Hp(0), -1.0 / 1.2e-4, 1e-6); // initial slope -1/k1 (docs/theory.md Eq. 5.2: -8.3 kPa)
    EXPECT_NEAR(hyp->c(0.1), 2.68e3 - 0.1 / (1.2e-4 + 3.9e-4 * 0.1), 1e-9);
    auto tab = law(kLaws[3]);
    EXPECT_DOUBLE_EQ(tab->c(0.001), 0.5 * (69e3 + 40e3));
    EXPECT_DOUBLE_EQ(tab->c(0.5), 15e3);
    EXPECT_DOUBLE_EQ(tab->Hp(0.001), (40e3 - 69e3) / 0.002);
    // every law: Hp is the derivative of c (central differences away from the kinks)
    for (const char* t : kLaws) {
        auto l = law(t);
        for (double e : {1e-4, 7e-4, 3e-3}) {
            const double h = 1e-8;
            EXPECT_NEAR(l->Hp(e), (l->c(e + h) - l->c(e - h)) / (2 * h), 1e-4 * std::abs(l->Hp(e)) + 1e-3) << t;
        }
        EXPECT_GE(l->c(10.0), 0.0) << t;
    }
}

TEST(SofteningLaws, BadInputNamesTheKeyword) {
    auto expectError = [](const std::string& text, const std::string& what) {
        try {
            law(text);
            ADD_FAILURE() << "expected an error for: " << text;
        } catch (const InputError& e) { EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what(); }
    };
    expectError("type linear; cPeak 10e3; Hp 5e6;", "Hp");
    expectError("type linear; cPeak 10e3; Hp -5e6; cResidual 20e3;", "cResidual");
    expectError("type table; epsilonP (0 0.1 0.05); c (3 2 1);", "increase");
    expectError("type table; epsilonP (0 0.1); c (3 2 1);", "one per epsilonP point");
    expectError("type linera; cPeak 1; Hp -1;", "did you mean 'linear'");
}

TEST(DruckerPragerSoftening, EndsOnTheSoftenedYieldSurface) {
    const double K = 5e6, G = 2e6;
    for (const char* t : kLaws) {
        auto l = law(t);
        for (double phi : {0.0, 20.0}) {
            auto dp = DruckerPragerConstants::fromAngles(phi, 0, "planeStrain");
            for (double epsP0 : {0.0, 0.003}) {
                const SymmTensor trial(-150e3, 120e3, 0, -60e3, 0, -100e3); // far outside
                int it = 0;
                auto r = druckerPragerReturn(trial, K, G, dp, *l, epsP0, &it);
                ASSERT_EQ(r.mode, 1) << t;
                EXPECT_GT(r.dEpsP, 0.0);
                const double c = l->c(epsP0 + r.dEpsP);
                EXPECT_NEAR(yieldF(r.sigma, dp, c), 0.0, 1e-8 * 120e3) << t << " phi " << phi;
                EXPECT_LT(it, 60) << t;
                EXPECT_NEAR(r.sigma.tr(), trial.tr(), 1e-6); // zero dilation keeps the pressure
            }
        }
    }
}

TEST(DruckerPragerSoftening, FlatLawIsPerfectPlasticity) {
    auto flat = law("type linear; cPeak 30e3; Hp 0;");
    auto dp = DruckerPragerConstants::fromAngles(25, 5, "planeStrain");
    const SymmTensor trial(-150e3, 80e3, 0, -60e3, 0, -100e3);
    auto a = druckerPragerReturn(trial, 5e6, 2e6, dp, 30e3);
    auto b = druckerPragerReturn(trial, 5e6, 2e6, dp, *flat, 0.0);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(a.sigma(i, j), b.sigma(i, j), 1e-9 * 150e3);
    EXPECT_NEAR(a.dEpsP, b.dEpsP, 1e-14);
}

TEST(DruckerPragerSoftening, SteepSofteningStillConverges) {
    // kappa^2 |Hp| > G: the Newton slope changes sign, the bracket keeps the iteration safe
    auto steep = law("type linear; cPeak 69e3; Hp -5e7; cResidual 15e3;");
    auto dp = DruckerPragerConstants::fromAngles(0, 0, "shear");
    const SymmTensor trial(0, 90e3, 0, 0, 0, 0);
    int it = 0;
    auto r = druckerPragerReturn(trial, 5e6, 2e6, dp, *steep, 0.0, &it);
    const double c = steep->c(r.dEpsP);
    EXPECT_NEAR(yieldF(r.sigma, dp, c), 0.0, 1e-6);
    EXPECT_LT(it, 100);
}

TEST(DruckerPragerSoftening, MaterialDictionaryTakesALawOrACohesionNotBoth) {
    const auto ok = Dictionary::fromString("type druckerPrager; rho 1800; K 5e6; nu 0.45; phi 0; matching shear;"
                                           "softening { type linear; cPeak 69e3; Hp -1e7; cResidual 15e3; }");
    DruckerPrager m(ok, 2);
    ASSERT_NE(m.softening(), nullptr);
    EXPECT_DOUBLE_EQ(m.cohesion(), 69e3);
    const auto both = Dictionary::fromString("type druckerPrager; rho 1800; K 5e6; nu 0.45; phi 0; c 10e3;"
                                             "softening { type linear; cPeak 69e3; Hp -1e7; }");
    try {
        DruckerPrager bad(both, 2);
        FAIL() << "expected an error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("either a constant c or a softening law"), std::string::npos) << e.what();
    }
}
