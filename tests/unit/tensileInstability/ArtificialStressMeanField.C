// artificialStress removeMeanField (ArtificialStress.H): on a lattice under a smooth tensile
// stress, the plain term acts as an extra stress (a softening in tension); with the lattice's mean
// weight removed, the interior sees the stress divergence alone, and a pair that closes in is
// still pushed apart.
#include "LatticeCloud.H"
#include "cloud/SphCloud.H"

#include <cmath>
#include <gtest/gtest.h>

using namespace sgf;

namespace {

const double dx = 0.01, rho = 1000;

SphCloud makeCloud(const test::Lattice& lat, const std::string& tensile) {
    return test::elasticCloud(lat, "kernelGradientCorrection full;\n" + tensile);
}

/// dv/dt of every particle of a 30 x 30 patch with sigma_yy = k (1 + y / 0.3) (tension, linear)
std::vector<Vec3> accelerations(const std::string& tensile) {
    auto lat = test::lattice2D(30, 30, dx, rho, [](const Vec3&) { return Vec3{}; });
    std::vector<SymmTensor> S;
    for (const Vec3& x : lat.soil.positions) S.push_back({0, 0, 0, 1e4 * (1 + x.y / 0.3), 0, 0});
    lat.soil.symmTensorFields = {{"sigma", S}};
    SphCloud c = makeCloud(lat, tensile);
    c.computeRates();
    return c.fields().dvdt;
}

bool interior(int i) {
    const int a = i % 30, b = i / 30;
    return a >= 5 && a < 25 && b >= 5 && b < 25;
}

} // namespace

TEST(ArtificialStressMeanField, RemovesTheSofteningOfASmoothTensileField) {
    const auto a0 = accelerations("");
    const auto plain = accelerations("tensileInstability { type artificialStress; epsilon 0.3; n 4; }");
    const auto mean =
        accelerations("tensileInstability { type artificialStress; epsilon 0.3; n 4; removeMeanField yes; }");
    const double exact = 1e4 / 0.3 / rho; // d sigma_yy / dy / rho
    double worstPlain = 0, worstMean = 0;
    for (std::size_t i = 0; i < a0.size(); ++i) {
        if (!interior(static_cast<int>(i))) continue;
        ASSERT_NEAR(a0[i].y, exact, 1e-9 * exact); // the corrected divergence alone is exact inside
        worstPlain = std::max(worstPlain, mag(plain[i] - a0[i]) / exact);
        worstMean = std::max(worstMean, mag(mean[i] - a0[i]) / exact);
    }
    std::printf("plain %.4g, mean field removed %.3g (of the divergence)\n", worstPlain, worstMean);
    // the plain term takes c epsilon = 0.15 of the divergence away in tension (c = 0.5)
    EXPECT_GT(worstPlain, 0.05);
    EXPECT_LT(worstMean, 1e-9) << "plain " << worstPlain;
}

TEST(ArtificialStressMeanField, StillPushesAClosingPairApart) {
    // uniform biaxial tension; particle p moved 0.3 dx towards its right-hand neighbour q
    auto relative = [](const std::string& tensile) {
        auto lat = test::lattice2D(20, 20, dx, rho, [](const Vec3&) { return Vec3{}; });
        const int p = 10 * 20 + 9, q = p + 1;
        lat.soil.positions[p].x += 0.3 * dx;
        lat.soil.symmTensorFields = {{"sigma", std::vector<SymmTensor>(400, SymmTensor{1e4, 0, 0, 1e4, 0, 0})}};
        SphCloud c = makeCloud(lat, tensile);
        c.computeRates();
        const auto& a = c.fields().dvdt;
        return a[q].x - a[p].x; // > 0: the pair separates
    };
    const double none = relative(""),
                 plain = relative("tensileInstability { type artificialStress; epsilon 0.3; n 4; }"),
                 mean =
                     relative("tensileInstability { type artificialStress; epsilon 0.3; n 4; removeMeanField yes; }");
    std::printf("pair separation rate: none %.4g, plain %.4g, mean field removed %.4g\n", none, plain, mean);
    EXPECT_LT(none, 0) << "tension pulls the pair together (the tensile instability)";
    EXPECT_GT(plain, 0);
    EXPECT_GT(mean, 0) << "the repulsion of a closing pair is kept";
}
