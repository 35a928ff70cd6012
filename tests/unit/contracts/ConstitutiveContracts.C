// Contract tests over every registered constitutive model (ConstitutiveModel::Registry), one test
// line per model and contract, so that a new model is tested the day it registers:
//   ElasticBelowYield    a small step inside the yield surface is the elastic increment of Eq. 4.1
//                        (the MKZ tangent of Eq. 7.3 for a material with mkz { })
//   OnTheYieldSurfaceAfterAReturn  large steps end on (not outside) the model's yield surface:
//                        Eq. 4.2 for druckerPrager, the rate-dependent surface of Eq. 6.2 for the
//                        Peirce model; skipped, with the reason, for a model without one
//   SpinKeepsInvariants  a pure spin keeps I1 to round-off; J2 grows, each step, by no more than
//                        the second-order term of the explicit Jaumann update (Eq. 2.5)
//   SpinRotatesTheStress a quarter turn by spin gives R sigma0 R^T within the first-order bound
//   FrameIndifferent     the update in a rotated frame is the rotated update (stress and state)
// Each registered model needs an entry in samples() below; a registered model without one fails
// every test, saying so. The yield functions and the MKZ tangent are written here again from
// docs/theory.md, not taken from the models.
#include "contracts/RegistryContract.H"
#include "submodels/constitutiveModels/ConstitutiveModel.H"

#include <array>
#include <cmath>
#include <functional>
#include <gtest/gtest.h>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

using namespace sgf;

namespace {

// ---- 3x3 algebra of the rotations (the spin convention of jaumannIncrement) ----
using Mat3 = std::array<std::array<double, 3>, 3>;
Mat3 full(const SymmTensor& s) {
    Mat3 m{};
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) m[a][b] = s(a, b);
    return m;
}
Mat3 mul(const Mat3& p, const Mat3& q) {
    Mat3 m{};
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
            for (int k = 0; k < 3; ++k) m[a][b] += p[a][k] * q[k][b];
    return m;
}
Mat3 transpose(const Mat3& p) {
    Mat3 m{};
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) m[a][b] = p[b][a];
    return m;
}
/// W from the spin (w_yz, w_xz, w_xy): W = [[0,wxy,wxz],[-wxy,0,wyz],[-wxz,-wyz,0]] (ConstitutiveModel.H).
Mat3 spinMatrix(const Vec3& w) { return {{{0, w.z, w.y}, {-w.z, 0, w.x}, {-w.y, -w.x, 0}}}; }
Vec3 spinOf(const Mat3& W) { return {W[1][2], W[0][2], W[0][1]}; }
/// R M R^T (M symmetric or antisymmetric).
Mat3 conjugate(const Mat3& R, const Mat3& M) { return mul(mul(R, M), transpose(R)); }
SymmTensor rotated(const Mat3& R, const SymmTensor& s) {
    const Mat3 m = conjugate(R, full(s));
    return {m[0][0], m[0][1], m[0][2], m[1][1], m[1][2], m[2][2]};
}
/// exp(A) by its Taylor series (|A| of order 1 here: 40 terms reach round-off).
Mat3 expm(const Mat3& A) {
    Mat3 term{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, sum = term;
    for (int k = 1; k < 40; ++k) {
        term = mul(term, A);
        for (auto& row : term)
            for (double& x : row) x /= k;
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) sum[a][b] += term[a][b];
    }
    return sum;
}
/// The rotation by `angle` about the axis `n` (any length).
Mat3 rotation(const Vec3& n, double angle) {
    const Vec3 u = (angle / mag(n)) * n;
    return expm({{{0, -u.z, u.y}, {u.z, 0, -u.x}, {-u.y, u.x, 0}}});
}

double norm(const SymmTensor& s) { return std::sqrt(ddot(s, s)); }
double J2(const SymmTensor& s) {
    const SymmTensor d = dev(s);
    return 0.5 * ddot(d, d);
}
constexpr double eps = std::numeric_limits<double>::epsilon();

// ---- what the test knows of the models, from docs/theory.md ----
struct Cone {
    double alpha, kappa;
};
/// The Drucker-Prager cone matched to Mohr-Coulomb, docs/theory.md Eq. 4.3.
Cone cone(double phiDeg, const std::string& matching) {
    const double ph = phiDeg * M_PI / 180, t = std::tan(ph), s = std::sin(ph), c = std::cos(ph);
    if (matching == "planeStrain") return {t / std::sqrt(9 + 12 * t * t), 3 / std::sqrt(9 + 12 * t * t)};
    if (matching == "outerCone") return {2 * s / (std::sqrt(3.0) * (3 - s)), 6 * c / (std::sqrt(3.0) * (3 - s))};
    if (matching == "innerCone") return {2 * s / (std::sqrt(3.0) * (3 + s)), 6 * c / (std::sqrt(3.0) * (3 + s))};
    return {t / 3, 1.0}; // shear
}
using Cohesion = std::function<double(double epsP)>;
Cohesion constant(double c) {
    return [c](double) { return c; };
}
Cohesion linearSoftening(double cPeak, double Hp, double cResidual) { // Eq. 5.1
    return [=](double e) { return std::max(cResidual, cPeak + Hp * e); };
}

/// A yield function at the end of a step: <= 0 admissible, 0 on the surface. Arguments: the
/// stress, the plastic strain after the step, its increment over the step, the step.
using Yield = std::function<double(const SymmTensor&, double, double, double)>;
/// f = sqrt(J2) + alpha I1 - kappa c(epsP), docs/theory.md Eq. 4.2.
Yield druckerPragerSurface(Cone k, Cohesion c) {
    return [=](const SymmTensor& s, double epsP, double, double) {
        return std::sqrt(J2(s)) + k.alpha * s.tr() - k.kappa * c(epsP);
    };
}
/// The Peirce model's surface at the end of a step, docs/theory.md Eq. 6.2: the stress after the
/// return has q = q* - G_e dgamma, so F = q (dt / (gamma1 dgamma + dt))^gamma2 - kappa c(epsP)
/// with dgamma = dEpsP / kappa (Eq. 4.9). The static f of Eq. 4.2 is then >= 0: an overstress.
Yield peirceSurface(Cone k, Cohesion c, double gamma1, double gamma2) {
    return [=](const SymmTensor& s, double epsP, double dEpsP, double dt) {
        const double q = std::sqrt(J2(s)) + k.alpha * s.tr();
        return q * std::pow(dt / (gamma1 * dEpsP / k.kappa + dt), gamma2) - k.kappa * c(epsP);
    };
}

/// Shear modulus of the elastic predictor of a fresh particle for the step dEps from sigma0.
using PredictorG = std::function<double(const SymmTensor& sigma0, const SymmTensor& dEps, double G0)>;
/// The MKZ tangent, docs/theory.md Eq. 7.3, 7.4, on first loading (n = 1, no reversal yet, no
/// softening yet so G0* = G0 by Eq. 7.5), x from the octahedral strain at the step's midpoint.
PredictorG mkzTangent(double a, double b, Cone k, double c0) {
    return [=](const SymmTensor& sigma0, const SymmTensor& dEps, double G0) {
        const double tauF = std::sqrt(2.0 / 3.0) * (k.kappa * c0 - k.alpha * sigma0.tr());
        const SymmTensor mid = dev(0.5 * dEps);
        const double x = 2 * std::sqrt(ddot(mid, mid) / 3) / (tauF / G0), xb = std::pow(x, b);
        return G0 * (1 + a * (1 - b) * xb) / ((1 + a * xb) * (1 + a * xb));
    };
}

struct Sample {
    std::string label;
    int dim; ///< 2: plane strain (strain rates, spins and rotations in the x-y plane)
    std::string dict; ///< the material dictionary
    Yield yield; ///< empty: the model has no yield surface ...
    std::string noYieldSurface; ///< ... for this reason
    PredictorG predictorG; ///< empty: the elastic G
};

/// One or more sample materials per registered model name. A new model: add its entry here.
const test::SampleTable<Sample>& samples() {
    static const test::SampleTable<Sample> m = {
        {"linearElastic",
         {{"steel 3-D", 3, "type linearElastic; rho 8000; E 1.92e8; nu 0.3;", nullptr,
           "linear elasticity has no yield surface to return to", nullptr}}},
        {"druckerPrager",
         {{"dilatant sand, plane strain", 2,
           "type druckerPrager; rho 2650; K 5e6; nu 0.3; phi 30; psi 10; c 20e3; matching planeStrain;",
           druckerPragerSurface(cone(30, "planeStrain"), constant(20e3)), "", nullptr},
          {"sand, outer cone 3-D", 3, "type druckerPrager; rho 2650; K 0.7e6; nu 0.3; phi 19.8; c 5e3;",
           druckerPragerSurface(cone(19.8, "outerCone"), constant(5e3)), "", nullptr},
          {"softening clay, shear matching", 2,
           "type druckerPrager; rho 1800; K 5e6; nu 0.45; phi 0; matching shear;"
           " softening { type linear; cPeak 69e3; Hp -1e7; cResidual 15e3; }",
           druckerPragerSurface(cone(0, "shear"), linearSoftening(69e3, -1e7, 15e3)), "", nullptr},
          {"MKZ clay 3-D", 3,
           "type druckerPrager; rho 1800; K 5e6; nu 0.3; phi 25; c 20e3; matching outerCone;"
           " mkz { a 1.1; b 0.65; d 1.5; }",
           druckerPragerSurface(cone(25, "outerCone"), constant(20e3)), "",
           mkzTangent(1.1, 0.65, cone(25, "outerCone"), 20e3)}}},
        {"viscoplasticDruckerPrager",
         {{"softening clay (the study's gamma1, gamma2)", 2,
           "type viscoplasticDruckerPrager; rho 1800; K 5e6; nu 0.45; phi 0; matching shear;"
           " softening { type linear; cPeak 69e3; Hp -1e7; cResidual 15e3; } gamma1 100; gamma2 0.07;",
           peirceSurface(cone(0, "shear"), linearSoftening(69e3, -1e7, 15e3), 100, 0.07), "", nullptr},
          {"frictional, MKZ, 3-D", 3,
           "type viscoplasticDruckerPrager; rho 2000; K 5e6; nu 0.3; phi 15; c 20e3; matching innerCone;"
           " gamma1 5; gamma2 0.2; mkz { a 1.1; b 0.65; }",
           peirceSurface(cone(15, "innerCone"), constant(20e3), 5, 0.2), "",
           mkzTangent(1.1, 0.65, cone(15, "innerCone"), 20e3)}}},
    };
    return m;
}

// ---- loading of the samples (2-D variants stay in the x-y plane) ----
SymmTensor insideStress(int dim) { // well inside every sample's yield surface
    return dim == 2 ? SymmTensor(-100e3, 5e3, 0, -80e3, 0, -90e3) : SymmTensor(-100e3, 5e3, 2e3, -80e3, -3e3, -90e3);
}
SymmTensor smallRate(int dim) { // with dt = 1e-3: strain increments of 1e-6
    return dim == 2 ? SymmTensor(2e-3, -1e-3, 0, -1.5e-3, 0, 0)
                    : SymmTensor(2e-3, -1e-3, 0.5e-3, -1.5e-3, 0.7e-3, 0.8e-3);
}
/// A shear-dominated rate whose step dt adds 1e5 Pa of shear stress to the elastic trial (G the
/// elastic modulus): past the yield surface of every sample from the first step on (an MKZ
/// predictor, softer, gets there a step or two later).
SymmTensor largeRate(int dim, double G, double dt) {
    const double r = 5e4 / (G * dt);
    return dim == 2 ? SymmTensor(0.2 * r, r, 0, -0.2 * r, 0, 0) : SymmTensor(0.2 * r, r, 0.3 * r, -0.2 * r, 0.2 * r, 0);
}
Vec3 spinAxis(int dim) { return dim == 2 ? Vec3{0, 0, 1} : Vec3{0.3, -0.5, 0.8}; } // (w_yz, w_xz, w_xy)
/// A quarter turn by the constant spin w in n steps of dt.
struct QuarterTurn {
    explicit QuarterTurn(int dim) : w(spinAxis(dim)), dt(theta / (mag(w) * n)) {}
    static constexpr int n = 2000;
    const double theta = 0.5 * M_PI;
    const Vec3 w;
    const double dt;
};
Mat3 frameRotation(int dim) { return rotation(dim == 2 ? Vec3{0, 0, 1} : Vec3{1, 2, 3}, 0.7); }

/// One material point of a sample: the model and a single-particle ParticleFields.
struct Point {
    std::unique_ptr<ConstitutiveModel> model;
    ParticleFields f;
    Point(const Sample& s, const SymmTensor& sigma0)
        : model(ConstitutiveModel::New(Dictionary::fromString(s.dict), s.dim)) {
        f.nSoil = 1;
        f.resize(1);
        f.rho[0] = model->rho0();
        f.sigma[0] = sigma0;
        model->addState(f);
    }
    double epsP() const {
        auto it = f.scalarState.find("epsilonP");
        return it == f.scalarState.end() ? 0.0 : it->second[0];
    }
    void step(const SymmTensor& rate, const Vec3& spin, double dt) {
        f.strainRate[0] = rate;
        f.spin[0] = spin;
        model->correctStress(f, {0}, dt);
    }
    const SymmTensor& sigma() const { return f.sigma[0]; }
};

/// The elastic increment of Eq. 4.1 (no spin): 2G dev(dEps) + K tr(dEps) I.
SymmTensor elasticIncrement(const SymmTensor& dEps, double K, double G) {
    SymmTensor d = 2 * G * dev(dEps);
    const double dp = K * dEps.tr();
    d.xx += dp;
    d.yy += dp;
    d.zz += dp;
    return d;
}

class ContractConstitutive : public test::RegistryContract<Sample> {
protected:
    ContractConstitutive() : RegistryContract(samples(), "ConstitutiveContracts.C") {}
};

} // namespace

TEST_P(ContractConstitutive, ElasticBelowYield) {
    // From a stress well inside the surface, strain increments of 1e-6 (a few Pa to a few hundred
    // Pa of stress) must give exactly d sigma = 2G dev(d eps) + K tr(d eps) I (Eq. 4.1, no spin).
    // Tolerance: 1e-12 |sigma0| (the subtraction sigma1 - sigma0 alone loses ~eps |sigma0|, 2e-11
    // Pa) plus 1e-9 of the increment: a wrong modulus, or G0 in place of the MKZ tangent (which
    // differs by 3.5e-3 and 4.9e-3 at these strains), is caught by orders of magnitude.
    for (const Sample& s : all()) {
        SCOPED_TRACE(GetParam() + ": " + s.label);
        const SymmTensor sigma0 = insideStress(s.dim), rate = smallRate(s.dim);
        const double dt = 1e-3;
        Point p(s, sigma0);
        const double K = p.model->elastic().K, G0 = p.model->elastic().G;
        const SymmTensor dEps = dt * rate;
        const SymmTensor expected = elasticIncrement(dEps, K, s.predictorG ? s.predictorG(sigma0, dEps, G0) : G0);
        if (s.yield) {
            ASSERT_LT(s.yield(sigma0, 0, 0, dt), -0.1 * norm(sigma0)) << "the sample stress is not well inside";
        }
        p.step(rate, {0, 0, 0}, dt);
        const SymmTensor got = p.sigma() - sigma0;
        EXPECT_LE(norm(got - expected), 1e-12 * norm(sigma0) + 1e-9 * norm(expected))
            << "increment xx " << got.xx << " xy " << got.xy << ", elastic " << expected.xx << " " << expected.xy;
        EXPECT_EQ(p.epsP(), 0.0) << "plastic strain inside the yield surface";
    }
}

TEST_P(ContractConstitutive, OnTheYieldSurfaceAfterAReturn) {
    // 20 shear increments, each adding 1e5 Pa of shear to the trial stress (softening the clays to
    // their residual). After every step the state is not outside the surface, F <= tol, and after
    // every plastic step (epsilonP grew) it is on it, |F| <= tol; tol = 1e-9 |sigma*|, the size of
    // the elastic trial stress (the returns solve their equations to 1e-12 of it, the closed-form
    // return is exact to round-off: a margin of 1000). With the elastic G the first trial is far
    // outside, so the first step must be plastic; the MKZ predictor's tangent falls with the
    // strain (Eq. 7.3), so such a material reaches the surface a few steps later, but must.
    // (each sample's steps run in a lambda, so that its first failure ends it, not the others)
    std::string skipped;
    int checked = 0;
    for (const Sample& s : all()) {
        SCOPED_TRACE(GetParam() + ": " + s.label);
        if (!s.yield) {
            skipped += s.label + ": " + s.noYieldSurface + "; ";
            continue;
        }
        ++checked;
        [&] {
            const double dt = 1e-2;
            Point p(s, insideStress(s.dim));
            const double K = p.model->elastic().K, G = p.model->elastic().G;
            const SymmTensor rate = largeRate(s.dim, G, dt);
            int plastic = 0;
            bool last = false;
            for (int k = 0; k < 20; ++k) {
                const double e0 = p.epsP();
                const SymmTensor trial = p.sigma() + elasticIncrement(dt * rate, K, G);
                const double tol = 1e-9 * norm(trial);
                p.step(rate, {0, 0, 0}, dt);
                const double dEpsP = p.epsP() - e0;
                const double F = s.yield(p.sigma(), p.epsP(), dEpsP, dt);
                ASSERT_LE(F, tol) << "step " << k << ": outside the yield surface";
                last = dEpsP > 0;
                plastic += last;
                if (last) { ASSERT_GE(F, -tol) << "step " << k << ": inside the yield surface after a plastic step"; }
                if (k == 0 && !s.predictorG) {
                    ASSERT_TRUE(last) << "the first trial is outside (f* = " << s.yield(trial, e0, 0, dt)
                                      << " Pa), yet the step made no plastic strain";
                }
            }
            EXPECT_TRUE(last) << "the loading never reached the yield surface (" << plastic << " plastic steps of 20)";
        }();
    }
    if (checked == 0) GTEST_SKIP() << skipped;
}

TEST_P(ContractConstitutive, SpinKeepsInvariants) {
    // A quarter turn by spin in 2000 steps, strain rate zero, from a stress inside the surface.
    // I1: the rotation increment is traceless, so |dI1| <= 64 eps |sigma| a step (round-off of
    // the components and of the traces). J2 cannot stay to round-off: the explicit update of
    // Eq. 2.5, sigma + dt C with C = W s - s W, is not a rotation, and since s:C = 0 it raises
    // J2 by exactly dt^2 C:C / 2 a step (~4 theta w dt = 5e-3 over the turn). So each step's
    // change must lie in [0, dt^2 C:C / 2] (C from the stress the model was given; 0 for an
    // exactly objective rotation, the upper end for the explicit one) to 64 eps sigma:sigma.
    for (const Sample& s : all()) {
        SCOPED_TRACE(GetParam() + ": " + s.label);
        const SymmTensor sigma0 = insideStress(s.dim);
        const QuarterTurn turn(s.dim);
        const Vec3 w = turn.w;
        const int n = turn.n;
        const double dt = turn.dt;
        const Mat3 W = spinMatrix(w);
        Point p(s, sigma0);
        [&] { // the first failing step ends this sample
            for (int k = 0; k < n; ++k) {
                const SymmTensor before = p.sigma();
                const Mat3 sW = mul(full(before), W), Ws = mul(W, full(before));
                double CC = 0;
                for (int a = 0; a < 3; ++a)
                    for (int b = 0; b < 3; ++b) CC += (Ws[a][b] - sW[a][b]) * (Ws[a][b] - sW[a][b]);
                p.step({}, w, dt);
                const double tol = 64 * eps * ddot(p.sigma(), p.sigma());
                ASSERT_NEAR(p.sigma().tr(), before.tr(), 64 * eps * norm(before)) << "step " << k;
                const double dJ2 = J2(p.sigma()) - J2(before);
                ASSERT_GE(dJ2, -tol) << "step " << k;
                ASSERT_LE(dJ2, 0.5 * dt * dt * CC + tol) << "step " << k;
            }
        }();
        EXPECT_NEAR(p.sigma().tr(), sigma0.tr(), 64 * n * eps * norm(sigma0));
        const double bound = std::pow(1 + 4 * dt * dt * mag2(w), n) - 1; // |C| <= 2 |w| |s|
        EXPECT_GE(J2(p.sigma()) / J2(sigma0) - 1, -1e-12);
        EXPECT_LE(J2(p.sigma()) / J2(sigma0) - 1, bound * (1 + 1e-9)); // reached in the plane: |C| = 2|w||s|
        EXPECT_EQ(p.epsP(), 0.0);
    }
}

TEST_P(ContractConstitutive, SpinRotatesTheStress) {
    // The quarter turn of SpinKeepsInvariants against the exact R sigma0 R^T, R = exp(W t): the
    // forward-Euler rotation errs by at most (2 w dt)^2 |s| / 2 a step (and is an isometry to
    // that order), so |sigma - R sigma0 R^T| <= 2.1 theta w dt |s| (41-43 Pa here; the explicit
    // update comes to 38-39 Pa, the bound being nearly sharp in the plane; no rotation at all
    // would be off by ~|s| = 1.7e4 Pa).
    for (const Sample& s : all()) {
        SCOPED_TRACE(GetParam() + ": " + s.label);
        const SymmTensor sigma0 = insideStress(s.dim);
        const QuarterTurn turn(s.dim);
        Point p(s, sigma0);
        for (int k = 0; k < turn.n; ++k) p.step({}, turn.w, turn.dt);
        Mat3 Wt = spinMatrix(turn.w);
        for (auto& row : Wt)
            for (double& x : row) x *= turn.n * turn.dt;
        const SymmTensor exact = rotated(expm(Wt), sigma0);
        EXPECT_LE(norm(p.sigma() - exact), 2.1 * turn.theta * mag(turn.w) * turn.dt * norm(dev(sigma0)));
        EXPECT_GT(norm(sigma0 - exact), 0.5 * norm(dev(sigma0))); // the turn is a real one
    }
}

TEST_P(ContractConstitutive, FrameIndifferent) {
    // The same history (one elastic step, then 10 large plastic steps with spin) computed in a
    // frame rotated by R gives R sigma R^T, the same scalar state (epsilonP, MKZ branch and
    // distance are invariants) and rotated tensor state (MKZ strains), to 1e-9 of their size
    // (round-off, and the returns' iterations stopping at 1e-12 in either frame).
    for (const Sample& s : all()) {
        SCOPED_TRACE(GetParam() + ": " + s.label);
        const Mat3 R = frameRotation(s.dim);
        const Vec3 w = 0.3 * spinAxis(s.dim);
        const Vec3 wR = spinOf(conjugate(R, spinMatrix(w)));
        Point a(s, insideStress(s.dim)), b(s, rotated(R, insideStress(s.dim)));
        const SymmTensor large = largeRate(s.dim, a.model->elastic().G, 1e-2);
        a.step(smallRate(s.dim), {0, 0, 0}, 1e-3);
        b.step(rotated(R, smallRate(s.dim)), {0, 0, 0}, 1e-3);
        for (int k = 0; k < 10; ++k) {
            a.step(large, w, 1e-2);
            b.step(rotated(R, large), wR, 1e-2);
        }
        EXPECT_LE(norm(b.sigma() - rotated(R, a.sigma())), 1e-9 * norm(a.sigma()));
        for (const auto& [name, v] : a.f.scalarState)
            EXPECT_NEAR(b.f.scalarState.at(name)[0], v[0], 1e-9 * std::abs(v[0]) + 1e-15) << name;
        for (const auto& [name, v] : a.f.tensorState)
            EXPECT_LE(norm(b.f.tensorState.at(name)[0] - rotated(R, v[0])), 1e-9 * norm(v[0]) + 1e-15) << name;
    }
}

INSTANTIATE_TEST_SUITE_P(, ContractConstitutive, ::testing::ValuesIn(ConstitutiveModel::Registry::names()),
                         test::registryParamName);

TEST(ContractConstitutiveSamples, EverySampleIsARegisteredModel) {
    test::expectEverySampleRegistered(samples(), ConstitutiveModel::Registry::names(), "ConstitutiveContracts.C");
}
