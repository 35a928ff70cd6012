// Tensile-instability remedies (docs/theory.md §2.2, §2.3): the artificial stress R of Monaghan (2000) from
// the tensile principal stresses only; in a cloud, no term without tension, momentum conserved
// with it; conservative smoothing (Randles & Libersky 1996) conserves momentum and smooths.
#include "LatticeCloud.H"
#include "cloud/SphCloud.H"
#include "submodels/tensileInstability/artificialStress/ArtificialStress.H"

#include <cmath>
#include <gtest/gtest.h>

using namespace sgf;

namespace {

/// n n^T for a unit vector
SymmTensor outer(const Vec3& n) { return {n.x * n.x, n.x * n.y, n.x * n.z, n.y * n.y, n.y * n.z, n.z * n.z}; }

void expectNear(const SymmTensor& a, const SymmTensor& b, double tol) {
    EXPECT_NEAR(a.xx, b.xx, tol);
    EXPECT_NEAR(a.xy, b.xy, tol);
    EXPECT_NEAR(a.xz, b.xz, tol);
    EXPECT_NEAR(a.yy, b.yy, tol);
    EXPECT_NEAR(a.yz, b.yz, tol);
    EXPECT_NEAR(a.zz, b.zz, tol);
}

/// A free 2-D patch of nx x nx particles under a uniform stress.
struct Patch {
    CloudGeometry g;
    CloudData soil;
    Patch(int nx, const SymmTensor& sigma, double dx = 0.01) {
        g.dim = 2;
        g.spacing = dx;
        g.materialNames = {"m"};
        soil.name = "soil";
        std::vector<double> m, rho;
        std::vector<long> mat, ids;
        std::vector<Vec3> U;
        for (int j = 0; j < nx; ++j)
            for (int i = 0; i < nx; ++i) {
                soil.positions.push_back({(i + 0.5) * dx, (j + 0.5) * dx, 0});
                m.push_back(1000 * dx * dx);
                rho.push_back(1000);
                mat.push_back(0);
                ids.push_back(j * nx + i);
                // a smooth shear flow plus a wiggle, so that smoothing has something to do
                U.push_back({0.1 * j * dx + 0.01 * ((i + j) % 2), 0.0, 0.0});
            }
        soil.scalarFields = {{"mass", m}, {"rho", rho}};
        soil.labelFields = {{"material", mat}, {"origId", ids}};
        soil.vectorFields = {{"U", U}};
        soil.symmTensorFields = {{"sigma", std::vector<SymmTensor>(soil.size(), sigma)}};
    }
    SphCloud cloud(const std::string& tensile) const {
        const auto props = Dictionary::fromString(
            "kernel { type cubicSpline; } integrator { type leapFrog; } artificialViscosity { type none; }\n"
            "materials { m { type linearElastic; rho 1000; E 1e6; nu 0.3; } } gravity (0 0 0);\n"
            "tensileInstability { " +
            tensile + " }");
        return SphCloud("soil", props, g, soil, nullptr);
    }
};

} // namespace

TEST(ArtificialStress, ZeroWithoutTension) {
    SymmTensor R;
    EXPECT_FALSE(ArtificialStress::tensor({-10, 3, 0, -20, 0, -15}, 1000, 0.3, R));
    expectNear(R, {}, 0.0);
    EXPECT_FALSE(ArtificialStress::tensor({}, 1000, 0.3, R));
    // the Gershgorin bound is positive here but every principal stress is negative
    EXPECT_FALSE(ArtificialStress::tensor({-1, 2, 0, -10, 0, -1}, 1000, 0.3, R));
    expectNear(R, {}, 0.0);
}

TEST(ArtificialStress, UniaxialTensionInRotatedAxes) {
    const double s = 5e4, rho = 2000, eps = 0.3, a = 0.5236; // 30 degrees
    const Vec3 n{std::cos(a), std::sin(a), 0};
    SymmTensor R;
    ASSERT_TRUE(ArtificialStress::tensor(s * outer(n), rho, eps, R));
    expectNear(R, (-eps * s / (rho * rho)) * outer(n), 1e-12 * eps * s / (rho * rho));
}

TEST(ArtificialStress, OnlyTheTensilePrincipalPart) {
    // principal stresses +s along n1, -2s along n2, -s along z: only n1 gets R
    const double s = 1e4, rho = 1500, eps = 0.2, a = 1.1;
    const Vec3 n1{std::cos(a), std::sin(a), 0}, n2{-std::sin(a), std::cos(a), 0};
    SymmTensor sigma = s * outer(n1);
    sigma += (-2 * s) * outer(n2);
    sigma += (-s) * outer({0, 0, 1});
    SymmTensor R;
    ASSERT_TRUE(ArtificialStress::tensor(sigma, rho, eps, R));
    expectNear(R, (-eps * s / (rho * rho)) * outer(n1), 1e-12 * eps * s / (rho * rho));
}

TEST(ArtificialStress, NoTermInCompressionAndMomentumConservedInTension) {
    const Patch comp(12, {-2e4, 0, 0, -1e4, 0, -1e4});
    SphCloud plain = comp.cloud("type none;"), as = comp.cloud("type artificialStress; epsilon 0.3; n 4;");
    plain.computeRates();
    as.computeRates();
    EXPECT_EQ(as.nTensile(), 0);
    for (std::size_t i = 0; i < plain.fields().nSoil; ++i) {
        EXPECT_EQ(plain.fields().dvdt[i].x, as.fields().dvdt[i].x);
        EXPECT_EQ(plain.fields().dvdt[i].y, as.fields().dvdt[i].y);
    }
    const Patch tens(12, {2e4, 0, 0, 1e4, 0, 1e4});
    SphCloud plainT = tens.cloud("type none;"), asT = tens.cloud("type artificialStress; epsilon 0.3; n 4;");
    plainT.computeRates();
    asT.computeRates();
    EXPECT_EQ(asT.nTensile(), 144);
    double diff = 0, px = 0, py = 0, scale = 0;
    for (std::size_t i = 0; i < asT.fields().nSoil; ++i) {
        diff = std::max(diff, mag(asT.fields().dvdt[i] - plainT.fields().dvdt[i]));
        px += asT.fields().m[i] * asT.fields().dvdt[i].x;
        py += asT.fields().m[i] * asT.fields().dvdt[i].y;
        scale += asT.fields().m[i] * mag(asT.fields().dvdt[i]);
    }
    EXPECT_GT(diff, 1e-3) << "the artificial stress changes the rates under tension";
    EXPECT_LT(std::abs(px) + std::abs(py), 1e-12 * scale) << "pair forces equal and opposite";
}

TEST(ConservativeSmoothing, ConservesMomentumAndSmooths) {
    const Patch p(12, {});
    SphCloud cs = p.cloud("type conservativeSmoothing; alpha 0.05;");
    auto stats = [&](const SphCloud& c, double& px, double& wiggle) {
        px = 0;
        wiggle = 0;
        const auto& f = c.fields();
        for (std::size_t i = 0; i < f.nSoil; ++i) {
            px += f.m[i] * f.v[i].x;
            const int ix = static_cast<int>(f.origId[i] % 12), jy = static_cast<int>(f.origId[i] / 12);
            if (ix > 2 && ix < 9 && jy > 2 && jy < 9) // interior: the checkerboard part of the field
                wiggle += std::abs(f.v[i].x - 0.1 * jy * 0.01 - 0.005); // amplitude about the mean
        }
    };
    double px0, w0, px1, w1;
    stats(cs, px0, w0);
    cs.evolve(0.0, 1e-7); // smoothing happens at the start of the step; the step itself changes almost nothing
    stats(cs, px1, w1);
    EXPECT_NEAR(px1, px0, 1e-12 * std::abs(px0));
    // a relaxation by about alpha per step: the checkerboard loses about 5 % (it would be 2 alpha
    // were the neighbour average exactly the mean)
    EXPECT_LT(w1, (1 - 0.5 * 0.05) * w0) << "the checkerboard wiggle should be damped";
    EXPECT_GT(w1, (1 - 3 * 0.05) * w0) << "damped by more than alpha allows";
}

// With linearCorrection, a linear velocity field is left alone everywhere, the free edges and
// corners included (the plain average is one-sided there and pulls the edge particles); a
// checkerboard on top of it is still damped.
TEST(ConservativeSmoothing, LinearCorrectionKeepsALinearFieldAtFreeSurfaces) {
    const double dx = 0.01;
    const int nx = 10;
    auto run = [&](const std::string& tensile, double wiggle, double& maxChange, double& wiggleLeft) {
        const auto linear = [](const Vec3& x) { return Vec3{0.1 * x.x + 0.3 * x.y, -0.2 * x.x + 0.05 * x.y, 0}; };
        test::Lattice b = test::lattice2D(nx, nx, dx, 1e6, linear, Vec3{}, "m"); // a general linear field
        std::vector<Vec3> U0, U;
        for (std::size_t k = 0; k < b.soil.size(); ++k) {
            const int i = static_cast<int>(k) % nx, j = static_cast<int>(k) / nx;
            U0.push_back(linear(b.soil.positions[k]));
            U.push_back(U0.back() + Vec3{wiggle * (((i + j) % 2) ? 1 : -1), 0, 0});
        }
        b.soil.vectorFields = {{"U", U}};
        const auto props = Dictionary::fromString(
            "kernel { type cubicSpline; } integrator { type leapFrog; } artificialViscosity { type none; }\n"
            "kernelGradientCorrection yes;\n"
            "materials { m { type linearElastic; rho 1e6; E 1e-6; nu 0.3; } } gravity (0 0 0);\n"
            "tensileInstability { " +
            tensile + " }");
        SphCloud c("soil", props, b.geom, b.soil, nullptr);
        c.computeRates(); // the velocity gradient the correction uses
        c.evolve(0.0, 1e-9);
        maxChange = 0;
        wiggleLeft = 0;
        const auto& f = c.fields();
        for (std::size_t k = 0; k < f.nSoil; ++k) {
            const Vec3 d = f.v[k] - U[f.origId[k]];
            maxChange = std::max(maxChange, std::sqrt(mag2(d)));
            wiggleLeft = std::max(wiggleLeft, std::abs(f.v[k].x - U0[f.origId[k]].x));
        }
    };
    double plain, corrected, w;
    run("type conservativeSmoothing; alpha 0.5;", 0, plain, w);
    run("type conservativeSmoothing; alpha 0.5; linearCorrection yes;", 0, corrected, w);
    std::cout << "largest velocity change of a linear field by one smoothing: plain " << plain << ", linear part kept "
              << corrected << "\n";
    EXPECT_GT(plain, 1e-4); // the edges are pulled (a velocity difference of 0.3 dx per dx)
    EXPECT_LT(corrected, 1e-9); // round-off
    double wc;
    run("type conservativeSmoothing; alpha 0.5; linearCorrection yes;", 1e-3, corrected, wc);
    EXPECT_LT(wc, 0.9e-3) << "the checkerboard on top of the linear field is still damped";
}
