// Kernel gradient correction (Bonet & Lok 1999): with it, the velocity gradient of a linear
// field is exact at every particle of a free patch, its edges and corners included; without it
// the particles at the free surface see about half the strain rate.
#include "cloud/SphCloud.H"

#include <cmath>
#include <gtest/gtest.h>

using namespace sgf;

namespace {

SphCloud patch(int dim, bool correct) {
    const double dx = 0.01;
    const int n = 8;
    CloudGeometry g;
    g.dim = dim; g.spacing = dx; g.materialNames = {"m"};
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
                m.push_back(1000 * std::pow(dx, dim)); rho.push_back(1000); mat.push_back(0);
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
                    "materials { m { type linearElastic; rho 1000; E 1e6; nu 0.3; } }\n"
                    "kernelGradientCorrection ") + (correct ? "yes;" : "no;"));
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
                          std::abs(e.xz - d.xz), std::abs(e.yz - d.yz), std::abs(e.zz - d.zz),
                          mag(f.spin[i] - w)});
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
