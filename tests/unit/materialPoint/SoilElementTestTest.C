// The material-point driver against closed forms: an elastic material keeps G/Gmax = 1 and no
// damping; an elastic-perfectly-plastic one (druckerPrager, phi = 0, shear matching: tau_y = c)
// has G_sec = c/ga and xi = (2/pi)(1 - c/(G ga)) once it yields; monotonic shear ends at c.
#include "materialPoint/SoilElementTest.H"
#include "core/error/Error.H"

#include <cmath>
#include <gtest/gtest.h>

using namespace sgf;

namespace {
ElementTestResult run(const std::string& material, const std::string& test) {
    return runSoilElementTest(
        Dictionary::fromString("dimension 3; material { " + material + " } test { " + test + " }"));
}
const std::string kEPP = "type druckerPrager; rho 1800; K 50e6; nu 0.3; phi 0; c 10e3; matching shear;"; // G = 23 MPa
} // namespace

TEST(SoilElementTest, ElasticMaterialHasFullModulusAndNoDamping) {
    auto r = run("type linearElastic; rho 1800; K 5e6; nu 0.3;",
                 "type cyclicSimpleShear; amplitudes (1e-5 1e-3); cycles 2; rate 0.01; stepsPerCycle 400;");
    ASSERT_EQ(r.loops.size(), 2u);
    for (const auto& l : r.loops) {
        EXPECT_NEAR(l.GsecOverGmax, 1.0, 1e-4) << l.gammaA;
        EXPECT_NEAR(l.damping, 0.0, 1e-4) << l.gammaA;
    }
}

TEST(SoilElementTest, ElasticPerfectlyPlasticLoopMatchesTheClosedForm) {
    auto r = run(kEPP, "type cyclicSimpleShear; amplitudes (1e-3 2e-3 5e-3); cycles 2; rate 0.01; stepsPerCycle 2000;");
    const double c = 10e3, G = r.Gmax; // G from K and nu
    for (const auto& l : r.loops) {
        const double ga = l.gammaA;
        ASSERT_GT(G * ga, c); // each amplitude yields
        EXPECT_NEAR(l.Gsec, c / ga, 0.01 * c / ga) << ga;
        EXPECT_NEAR(l.damping, 2.0 / M_PI * (1.0 - c / (G * ga)), 0.01) << ga;
    }
}

TEST(SoilElementTest, MonotonicShearEndsAtTheStrength) {
    auto r = run(kEPP, "type monotonicSimpleShear; gammaMax 0.01; rate 0.01; steps 1000;");
    ASSERT_EQ(r.curves.size(), 1u);
    EXPECT_NEAR(r.curves[0].back().tau, 10e3, 10.0);
    EXPECT_NEAR(r.curves[0].back().gamma, 0.01, 1e-12);
    EXPECT_GT(r.curves[0].back().epsP, 0.0);
    // a viscoplastic clay is stronger at a higher rate
    const std::string vp = "type viscoplasticDruckerPrager; rho 1800; K 50e6; nu 0.3; phi 0; c 10e3; matching shear;"
                           " gamma1 100; gamma2 0.07;";
    const double slow =
        run(vp, "type monotonicSimpleShear; gammaMax 0.01; rate 1e-3; steps 1000;").curves[0].back().tau;
    const double fast =
        run(vp, "type monotonicSimpleShear; gammaMax 0.01; rate 1e-1; steps 1000;").curves[0].back().tau;
    EXPECT_GT(slow, 10e3);
    EXPECT_GT(fast, slow);
}

TEST(SoilElementTest, BadInputNamesTheKeyword) {
    try {
        run(kEPP, "type cyclicSimpleShear; amplitudes (1e-3); rate 0.01; stepsPerCycle 401;");
        FAIL() << "expected an error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("stepsPerCycle"), std::string::npos) << e.what();
    }
    try {
        run(kEPP, "type triaxial; rate 0.01;");
        FAIL() << "expected an error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("cyclicSimpleShear"), std::string::npos) << e.what();
    }
}
