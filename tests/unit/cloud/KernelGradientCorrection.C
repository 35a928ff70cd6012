// Kernel gradient correction (Bonet & Lok 1999): with it, the velocity gradient of a linear
// field is exact at every particle of a free patch, its edges and corners included; without it
// the particles at the free surface see about half the strain rate.
#include "cloud/SphCloud.H"
#include "sph/CorrectionMatrix.H"
#include "LatticeCloud.H"

#include <cmath>
#include <map>
#include <gtest/gtest.h>

using namespace sgf;

namespace {

SphCloud patch(int dim, bool correct) {
    const double dx = 0.01;
    const int n = 8;
    CloudGeometry g;
    g.dim = dim;
    g.spacing = dx;
    g.materialNames = {"m"};
    CloudData soil;
    soil.name = "soil";
    std::vector<double> m, rho;
    std::vector<long> mat, ids;
    std::vector<Vec3> U;
    for (int k = 0; k < (dim == 3 ? n : 1); ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const Vec3 x{(i + 0.5) * dx, (j + 0.5) * dx, dim == 3 ? (k + 0.5) * dx : 0.0};
                soil.positions.push_back(x);
                m.push_back(1000 * std::pow(dx, dim));
                rho.push_back(1000);
                mat.push_back(0);
                ids.push_back(static_cast<long>(ids.size()));
                // v = A x, A = [[1 2 0.5] [-1 3 0] [0.3 0 -2]] (1/s), in-plane part only in 2-D
                U.push_back({x.x + 2 * x.y + (dim == 3 ? 0.5 * x.z : 0.0), -x.x + 3 * x.y,
                             dim == 3 ? 0.3 * x.x - 2 * x.z : 0.0});
            }
    soil.scalarFields = {{"mass", m}, {"rho", rho}};
    soil.labelFields = {{"material", mat}, {"origId", ids}};
    soil.vectorFields = {{"U", U}};
    const auto props = Dictionary::fromString(
        std::string("kernel { type cubicSpline; } integrator { type leapFrog; } artificialViscosity { type none; }\n"
                    "materials { m { type linearElastic; rho 1000; E 1e6; nu 0.3; } } gravity (0 0 0);\n"
                    "kernelGradientCorrection ") +
        (correct ? "yes;" : "no;"));
    return SphCloud("soil", props, g, soil, nullptr);
}

/// largest error of the strain rate and spin against the exact ones, over all particles
double worstError(int dim, bool correct) {
    SphCloud c = patch(dim, correct);
    c.computeRates();
    const auto& f = c.fields();
    // exact: sym(A) and skew(A) stored as (0.5(Lyz-Lzy), 0.5(Lxz-Lzx), 0.5(Lxy-Lyx))
    const SymmTensor d = dim == 3 ? SymmTensor{1, 0.5, 0.4, 3, 0, -2} : SymmTensor{1, 0.5, 0, 3, 0, 0};
    const Vec3 w = dim == 3 ? Vec3{0, 0.1, 1.5} : Vec3{0, 0, 1.5};
    double worst = 0;
    for (std::size_t i = 0; i < f.nSoil; ++i) {
        const SymmTensor& e = f.strainRate[i];
        worst = std::max({worst, std::abs(e.xx - d.xx), std::abs(e.xy - d.xy), std::abs(e.yy - d.yy),
                          std::abs(e.xz - d.xz), std::abs(e.yz - d.yz), std::abs(e.zz - d.zz), mag(f.spin[i] - w)});
    }
    return worst;
}

} // namespace

TEST(KernelGradientCorrection, LinearFieldExactAtFreeSurfaces2D) {
    EXPECT_LT(worstError(2, true), 1e-9);
    EXPECT_GT(worstError(2, false), 0.3) << "without the correction a corner sees a fraction of the gradient";
}

TEST(KernelGradientCorrection, LinearFieldExactAtFreeSurfaces3D) {
    EXPECT_LT(worstError(3, true), 1e-9);
    EXPECT_GT(worstError(3, false), 0.3);
}

// ---- `kernelGradientCorrection full`: the stress divergence (CorrectionMatrix.H) ----
namespace {

/// A strip 10 particles wide (x) and 40 long (y), free on all sides, carrying sigma_yy = k y:
/// div sigma = (0, k) everywhere, and the long sides are traction free (sigma . e_x = 0), as the
/// outer fibres of a beam. Over the middle rows (away from the loaded ends): the worst relative
/// error of dv_y/dt against k/rho, at any particle, in the interior columns, and of a row's sum
/// (the force on a cross-section, which is what bends a beam); and the total force on the strip.
struct StripResult {
    double worst = 0, worstInterior = 0, worstRow = 0;
    Vec3 total;
};
StripResult strip(const std::string& correction, int dim = 2) {
    const double dx = 0.01, rho = 1000, k = 1e5;
    const int nx = 10, nz = dim == 3 ? 6 : 1;
    auto lat = test::lattice2D(nx, 40, dx, rho, [](const Vec3&) { return Vec3{}; });
    if (dim == 3) { // the same strip, 6 particles thick in z (free there too)
        auto& sd = lat.soil;
        const std::vector<Vec3> plane = sd.positions;
        sd.positions.clear();
        for (int l = 0; l < nz; ++l)
            for (Vec3 x : plane) {
                x.z = (l + 0.5) * dx;
                sd.positions.push_back(x);
            }
        const std::size_t n = sd.positions.size();
        lat.geom.dim = 3;
        std::vector<long> ids(n);
        for (std::size_t i = 0; i < n; ++i) ids[i] = static_cast<long>(i);
        sd.scalarFields = {{"mass", std::vector<double>(n, rho * dx * dx * dx)}, {"rho", std::vector<double>(n, rho)}};
        sd.labelFields = {{"material", std::vector<long>(n, 0)}, {"origId", ids}};
        sd.vectorFields = {{"U", std::vector<Vec3>(n)}};
    }
    std::vector<SymmTensor> S;
    for (const Vec3& x : lat.soil.positions) S.push_back({0, 0, 0, k * x.y, 0, 0});
    lat.soil.symmTensorFields = {{"sigma", S}};
    SphCloud c = test::elasticCloud(lat, "kernelGradientCorrection " + correction + ";");
    c.computeRates();
    const auto& f = c.fields();
    StripResult r;
    std::map<long, double> rowSum; // row index -> sum of dv_y/dt / (k/rho)
    for (std::size_t i = 0; i < f.nSoil; ++i) {
        r.total += f.m[i] * f.dvdt[i];
        const double y = f.x[i].y;
        if (y < 0.15 || y > 0.25) continue; // the middle rows
        const double a = f.dvdt[i].y / (k / rho);
        r.worst = std::max(r.worst, std::abs(a - 1));
        const bool inZ = dim == 2 || (f.x[i].z > 0.02 && f.x[i].z < 0.04);
        if (f.x[i].x > 0.03 && f.x[i].x < 0.07 && inZ) r.worstInterior = std::max(r.worstInterior, std::abs(a - 1));
        rowSum[std::lround(y / dx - 0.5)] += a;
    }
    for (const auto& kv : rowSum) r.worstRow = std::max(r.worstRow, std::abs(kv.second / (nx * nz) - 1));
    return r;
}

} // namespace

TEST(KernelGradientCorrection, FullCorrectsTheStressDivergenceAtFreeSurfaces) {
    const StripResult plain = strip("yes"), full = strip("full");
    // without the momentum correction the surface columns see 79 % of div sigma and a
    // cross-section 95 % of its force: the plate is too soft in bending
    EXPECT_GT(plain.worst, 0.15);
    EXPECT_GT(plain.worstRow, 0.03);
    // with it, a cross-section takes its whole force and the interior is exact; the surface
    // columns are within 6 % (the neighbours' B^-1 differ from i's, so the symmetric form
    // shifts a little force between the two outer columns)
    EXPECT_LT(full.worstRow, 1e-3) << "plain " << plain.worstRow;
    EXPECT_LT(full.worstInterior, 1e-3);
    EXPECT_LT(full.worst, 0.06);
    // the pair forces stay antisymmetric: no net force on the free strip
    EXPECT_LT(mag(full.total), 1e-9);
}

TEST(KernelGradientCorrection, FullCorrectsTheStressDivergenceAtFreeSurfaces3D) {
    const StripResult plain = strip("yes", 3), full = strip("full", 3);
    EXPECT_GT(plain.worstRow, 0.03);
    EXPECT_LT(full.worstRow, 1e-3) << "plain " << plain.worstRow;
    EXPECT_LT(full.worstInterior, 1e-3);
    EXPECT_LT(full.worst, 0.12); // the edges, where two free faces meet
    EXPECT_LT(mag(full.total), 1e-9);
}

TEST(KernelGradientCorrection, UnknownModeListsTheChoices) {
    auto lat = test::lattice2D(4, 4, 0.01, 1000, [](const Vec3&) { return Vec3{}; });
    try {
        test::elasticCloud(lat, "kernelGradientCorrection fulll;", "cloudProperties");
        FAIL() << "no error";
    } catch (const InputError& e) {
        const std::string w = e.what();
        EXPECT_NE(w.find("cloudProperties:4"), std::string::npos) << w; // file and line
        EXPECT_NE(w.find("'kernelGradientCorrection'"), std::string::npos) << w;
        EXPECT_NE(w.find("did you mean 'full'"), std::string::npos) << w;
        EXPECT_NE(w.find("yes"), std::string::npos) << w;
    }
}

TEST(KernelGradientCorrection, FullLimitsTheCorrectionAndShortensTheStableStep) {
    // B^-1 of a particle with a nearly empty support is drawn towards I (row sum 4 at most)
    const SymmTensor big = limitCorrection({10, 0, 0, 1, 0, 1});
    EXPECT_NEAR(rowSumBound(big), maxCorrection, 1e-12);
    EXPECT_NEAR(big.yy, 1.0, 1e-12);
    const SymmTensor surface{1.4, 0.1, 0, 1.1, 0, 1};
    EXPECT_EQ(limitCorrection(surface).xx, surface.xx); // an ordinary free surface is left alone
    // the signal speed of a corrected particle grows by sqrt(lambda_max(B^-1)): a free patch's
    // stable step is shorter with `full`, by at most 1/sqrt(maxCorrection)
    auto lat = test::lattice2D(8, 8, 0.01, 1000, [](const Vec3&) { return Vec3{}; });
    SphCloud yes = test::elasticCloud(lat, "kernelGradientCorrection yes;");
    SphCloud full = test::elasticCloud(lat, "kernelGradientCorrection full;");
    yes.computeRates();
    full.computeRates();
    std::string limiter;
    const double ratio = full.stableDeltaT(0.3, limiter) / yes.stableDeltaT(0.3, limiter);
    EXPECT_EQ(limiter, "Courant");
    EXPECT_LT(ratio, 0.95);
    EXPECT_GE(ratio, 1 / std::sqrt(maxCorrection) - 1e-12);
}
