// The predictor-corrector's stress split (Eq. 3-57…3-59): the rotation part of the Jaumann rate
// is added after the return mapping, and the corrector rotates the predicted half-step stress
// (Eq. 3-59d). For a stress carried by a spin that changes in time, w(t) = w0 (1 + t/tau), the
// exact answer is the stress rotated by theta(t) = integral of w; the split converges at second
// order, where rotating the stress at n in the corrector (the unsplit update) is first order.
#include "LatticeCloud.H"
#include "cloud/SphCloud.H"
#include "submodels/constitutiveModels/ConstitutiveModel.H"
#include "submodels/integrators/Integrator.H"

#include <cmath>
#include <gtest/gtest.h>

using namespace sgf;

namespace {
const double w0 = 2.0, tau = 0.5;
SymmTensor rotated(const SymmTensor& s, double th) { // in-plane (z) rotation R s R^T
    const double c = std::cos(th), n = std::sin(th);
    const double xx = c * c * s.xx - 2 * c * n * s.xy + n * n * s.yy;
    const double yy = n * n * s.xx + 2 * c * n * s.xy + c * c * s.yy;
    const double xy = c * n * (s.xx - s.yy) + (c * c - n * n) * s.xy;
    return {xx, xy, 0, yy, 0, s.zz};
}
double mag(const SymmTensor& d) { return std::sqrt(ddot(d, d)); }

/// A material point spun at w(t) (time is its "position": drift advances it), stress only.
struct SpunPoint : IntegrableSystem {
    bool split;
    double t = 0, w = 0;
    SymmTensor sigma{3, 1, 0, -1, 0, 0.5}, saved, mid;
    explicit SpunPoint(bool s) : split(s) {}
    Vec3 spin() const { return {0, 0, w}; } // (w_yz, w_xz, w_xy)
    void computeRates() override { w = w0 * (1 + t / tau); }
    void kick(double) override {}
    void kickVelocity(double) override {}
    void advanceDensityStress(double dt) override { updateStress(dt); }
    void drift(double dt) override { t += dt; }
    void saveState() override { saved = sigma; }
    void restoreState() override { sigma = saved; }
    void updateStress(double dt) override { sigma += jaumannIncrement(sigma, spin(), dt); }
    void keepMidpointStress() override { mid = sigma; }
    void updateStressSplit(double dt, bool midpoint) override {
        if (!split) {
            updateStress(dt);
            return;
        }
        sigma += jaumannIncrement(midpoint ? mid : sigma, spin(), dt); // no strain: sigma~ = sigma
    }
};
double error(bool split, int nSteps) {
    auto pc = Integrator::New(Dictionary::fromString("type predictorCorrector;"));
    SpunPoint p(split);
    const double T = 0.8, dt = T / nSteps;
    const SymmTensor s0 = p.sigma;
    for (int k = 0; k < nSteps; ++k) pc->step(p, dt);
    // w = -dtheta/dt in this sign convention: W = [[0, w],[-w, 0]] turns x towards -y
    const double theta = -w0 * (T + T * T / (2 * tau));
    return mag(p.sigma - rotated(s0, theta));
}
} // namespace

TEST(StressRotationSplit, PredictorCorrectorRotatesAtSecondOrder) {
    const double e1 = error(true, 100), e2 = error(true, 200), e3 = error(true, 400);
    const double u1 = error(false, 100), u2 = error(false, 200);
    std::cout << "rotation error, split (Eq. 3-59d): " << e1 << " " << e2 << " " << e3 << "; rotating sigma^n: " << u1
              << " " << u2 << "\n";
    EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.2);
    EXPECT_NEAR(std::log2(e2 / e3), 2.0, 0.2);
    EXPECT_NEAR(std::log2(u1 / u2), 1.0, 0.2); // what the split improves on
    EXPECT_LT(e2, 0.1 * u2);
}

// The cloud does the same: the particles of a block driven in rigid rotation (their velocity set
// at every step), with a stress, no stiffness to speak of and a large inertia (so the stress
// neither changes by strain nor moves the block), carry their stress round with the block. Interior particles (the gradient correction makes the
// spin exact there) after a quarter turn: within 1e-3 of R sigma R^T with the split.
namespace {
double quarterTurnError(int nSteps) {
    const double dx = 0.01, w = 1.0;
    const int n = 12;
    const SymmTensor s0{3, 1, 0, -1, 0, 0.5};
    test::Lattice b = test::lattice2D(
        n, n, dx, 1e6,
        [&](const Vec3& x) {
            return Vec3{-w * x.y, w * x.x, 0};
        },
        Vec3{-0.5 * n * dx, -0.5 * n * dx, 0}); // rigid rotation, counter-clockwise
    b.soil.symmTensorFields = {{"sigma", std::vector<SymmTensor>(b.soil.size(), s0)}};
    const std::string props = R"(
        kernel { type cubicSpline; }
        smoothingLengthRatio 1.2;
        integrator { type predictorCorrector; }
        artificialViscosity { type none; }
        kernelGradientCorrection yes;
        materials { solid { type linearElastic; rho 1e6; E 1e-3; nu 0.3; } }
        gravity (0 0 0);
    )";
    SphCloud cloud("soil", Dictionary::fromString(props), b.geom, b.soil, nullptr);
    const double T = 0.5 * M_PI / w, dt = T / nSteps;
    for (int k = 0; k < nSteps; ++k) {
        auto& g = cloud.fields(); // driven: the velocity of a rigid rotation at every step
        for (std::size_t i = 0; i < g.nSoil; ++i) g.v[i] = {-w * g.x[i].y, w * g.x[i].x, 0};
        cloud.evolve(k * dt, dt);
    }
    const auto& f = cloud.fields();
    const SymmTensor exact = rotated(s0, w * T); // counter-clockwise by a quarter turn
    double worst = 0;
    for (std::size_t i = 0; i < f.nSoil; ++i) {
        const Vec3 x0 = f.x0[i];
        if (std::abs(x0.x) > 3 * dx || std::abs(x0.y) > 3 * dx) continue; // interior only
        worst = std::max(worst, mag(f.sigma[i] - exact) / mag(s0));
    }
    return worst;
}
} // namespace

TEST(StressRotationSplit, CloudCarriesStressRoundWithTheBlock) {
    const double e1 = quarterTurnError(100), e2 = quarterTurnError(200);
    std::cout << "quarter turn of a stressed block in 100 and 200 steps: worst interior stress error " << e1 << ", "
              << e2 << "\n";
    EXPECT_LT(e1, 1e-3);
    EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.25);
}
