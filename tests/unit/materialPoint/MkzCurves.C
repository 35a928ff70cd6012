// MKZ backbone and Masing loops (docs/theory.md §7, Section 3.3.3) through the material-point driver:
// in simple shear the octahedral form reduces to tau = G0 g / (1 + a (g/g_r)^b) with g_r = c/G0
// (phi = 0, shear matching); after a reversal the branch is the backbone scaled by n = 2. The
// secant modulus and the damping of the driver's loop are compared with the closed-form loop.
#include "materialPoint/SoilElementTest.H"
#include "submodels/constitutiveModels/druckerPrager/DruckerPrager.H"

#include <cmath>
#include <gtest/gtest.h>
#include <vector>

using namespace sgf;

namespace {
const double c = 10e3, a = 1.1, b = 0.65;
const std::string kClay = "type druckerPrager; rho 1800; K 50e6; nu 0.3; phi 0; c 10e3; matching shear;"
                          " mkz { a 1.1; b 0.65; d 1.5; }";
double backbone(double g, double G0, double n = 1) { // tau of a branch at strain g from its start
    const double gr = c / G0;
    return G0 * g / (1 + a * std::pow(std::abs(g) / (n * gr), b));
}
ElementTestResult run(const std::string& test) {
    return runSoilElementTest(Dictionary::fromString("dimension 3; material { " + kClay + " } test { " + test + " }"));
}
} // namespace

TEST(MkzCurves, FirstLoadingFollowsTheBackbone) {
    auto r = run("type monotonicSimpleShear; gammaMax 8.6e-4; rate 1e-3; steps 4000;"); // 2 g_r
    const double G0 = r.Gmax;
    for (const auto& p : r.curves[0]) {
        if (p.gamma < 1e-6) continue;
        EXPECT_NEAR(p.tau, backbone(p.gamma, G0), 0.005 * backbone(p.gamma, G0)) << p.gamma;
    }
    EXPECT_EQ(r.curves[0].back().epsP, 0.0); // inside the yield surface all the way
}

TEST(MkzCurves, MasingLoopModulusAndDampingMatchTheClosedForm) {
    for (double ratio : {0.3, 1.0, 2.0}) {
        const double G0 = 50e6 * 3 * (1 - 2 * 0.3) / (2 * (1 + 0.3)); // from K and nu
        const double ga = ratio * c / G0;
        auto r = run("type cyclicSimpleShear; amplitudes (" + std::to_string(ga) +
                     "); cycles 2; rate 1e-3; stepsPerCycle 8000;");
        ASSERT_EQ(r.loops.size(), 1u);
        // closed form: secant on the backbone; loop of two Masing branches (n = 2)
        const double ta = backbone(ga, G0);
        const int m = 20000;
        // descending branch tau_d = ta - f2(ga - g), f2 the n = 2 backbone; the ascending one is
        // its mirror, tau_u(g) = -tau_d(-g), and lies above it (the stiff start of each branch),
        // so the loop area is integral(tau_u - tau_d) = -2 * integral of tau_d over [-ga, ga]
        double integral = 0;
        for (int k = 0; k < m; ++k) {
            const double u0 = 2 * ga * k / m, u1 = 2 * ga * (k + 1) / m;
            integral += 0.5 * ((ta - backbone(u0, G0, 2)) + (ta - backbone(u1, G0, 2))) * (u1 - u0);
        }
        const double A = -2.0 * integral;
        const double xi = A / (2 * M_PI * ta * ga);
        EXPECT_NEAR(r.loops[0].GsecOverGmax, ta / (G0 * ga), 0.01 * ta / (G0 * ga)) << ratio;
        EXPECT_NEAR(r.loops[0].damping, xi, 0.02 * xi + 1e-4) << ratio;
        EXPECT_NEAR(ta / (G0 * ga), 1.0 / (1 + a * std::pow(ratio, b)), 1e-12);
    }
}
