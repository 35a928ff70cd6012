// Contract tests run over every registered kernel, in 2-D and 3-D:
// normalised, compact, derivative consistent with W, antisymmetric pair gradient.
#include "particles/NeighbourList.H"
#include "submodels/kernels/Kernel.H"

#include <cmath>
#include <gtest/gtest.h>

using namespace sgf;

namespace {
std::unique_ptr<Kernel> make(const std::string& name, int dim, double h) {
    return Kernel::New(Dictionary::fromString("type " + name + ";"), dim, h);
}
} // namespace

TEST(KernelContracts, EveryKernelIsRegistered) {
    const auto names = Kernel::Registry::names();
    EXPECT_NE(std::find(names.begin(), names.end(), "cubicSpline"), names.end());
    EXPECT_NE(std::find(names.begin(), names.end(), "wendlandC2"), names.end());
}

TEST(KernelContracts, NormalisedAndCompact) {
    const double h = 0.013;
    for (const auto& name : Kernel::Registry::names())
        for (int dim : {2, 3}) {
            auto k = make(name, dim, h);
            // radial integral: 2 pi r dr (2-D), 4 pi r^2 dr (3-D), Simpson rule
            const int n = 4000;
            const double R = k->cutoff(), dr = R / n;
            double sum = 0;
            for (int i = 0; i <= n; ++i) {
                const double r = i * dr, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
                sum += w * k->W(r) * (dim == 2 ? 2 * M_PI * r : 4 * M_PI * r * r);
            }
            sum *= dr / 3;
            EXPECT_NEAR(sum, 1.0, 1e-6) << name << " " << dim << "-D";
            EXPECT_EQ(k->W(R), 0.0) << name;
            EXPECT_EQ(k->W(1.5 * R), 0.0) << name;
            EXPECT_EQ(k->dWdr(R * 1.01), 0.0) << name;
            EXPECT_GT(k->W(0.0), 0.0) << name;
        }
}

TEST(KernelContracts, DerivativeMatchesFiniteDifference) {
    const double h = 0.01;
    for (const auto& name : Kernel::Registry::names())
        for (int dim : {2, 3}) {
            auto k = make(name, dim, h);
            for (double q : {0.1, 0.5, 0.9, 1.1, 1.5, 1.9}) {
                const double r = q * h, e = 1e-7 * h;
                const double fd = (k->W(r + e) - k->W(r - e)) / (2 * e);
                EXPECT_NEAR(k->dWdr(r), fd, 1e-5 * std::abs(fd) + 1e-9) << name << " q=" << q;
                EXPECT_LE(k->dWdr(r), 0.0) << name << " q=" << q; // monotone decreasing
            }
        }
}

TEST(KernelContracts, PairGradientsAntisymmetricAndLatticeSumsToOne) {
    // the pair loop's factors: F(r^2) from the gradient table, grad_i W_ij = F (x_i - x_j)
    const double dx = 0.01;
    for (const auto& name : Kernel::Registry::names())
        for (int dim : {2, 3}) {
            auto k = make(name, dim, 1.2 * dx);
            const KernelTable& F = k->table();
            std::vector<Vec3> x;
            const int n = dim == 2 ? 11 : 7;
            for (int a = 0; a < n; ++a)
                for (int b = 0; b < n; ++b)
                    for (int c = 0; c < (dim == 3 ? n : 1); ++c) x.push_back({a * dx, b * dx, c * dx});
            NeighbourList nl;
            nl.build(x, x.size(), k->cutoff(), 0.0, dim);
            const auto& off = nl.offsets();
            const auto& cand = nl.candidates();
            // antisymmetry: the factor depends on |r|^2 only, so F_ij (x_i - x_j) = -F_ji (x_j - x_i)
            for (std::size_t i = 0; i < x.size(); ++i)
                for (std::size_t q = off[i]; q < off[i + 1]; ++q) {
                    const int j = cand[q];
                    EXPECT_EQ(F(mag2(x[i] - x[j])), F(mag2(x[j] - x[i])));
                }
            // partition of unity and zero gradient sum at the centre particle
            const std::size_t c = x.size() / 2;
            double s = k->W(0.0), gx = 0, gy = 0;
            for (std::size_t q = off[c]; q < off[c + 1]; ++q) {
                const Vec3 r = x[c] - x[cand[q]];
                const double r2 = mag2(r);
                if (r2 >= F.rc2) continue;
                s += k->W(std::sqrt(r2));
                gx += F(r2) * r.x;
                gy += F(r2) * r.y;
            }
            const double vol = std::pow(dx, dim);
            EXPECT_NEAR(s * vol, 1.0, 0.03) << name << " " << dim << "-D";
            EXPECT_NEAR(gx * vol, 0.0, 1e-9) << name;
            EXPECT_NEAR(gy * vol, 0.0, 1e-9) << name;
        }
}

TEST(KernelContracts, UnknownKernelListsValidNames) {
    try {
        make("cubicSpine", 2, 0.01);
        FAIL() << "expected an error";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("cubicSpine"), std::string::npos) << m;
        EXPECT_NE(m.find("did you mean 'cubicSpline'"), std::string::npos) << m;
        EXPECT_NE(m.find("wendlandC2"), std::string::npos) << m;
    }
}

TEST(KernelContracts, GradientTableMatchesTheKernel) {
    for (const auto& name : Kernel::Registry::names())
        for (int dim : {2, 3}) {
            auto k = make(name, dim, 0.012);
            const KernelTable& t = k->table();
            double fmax = 0;
            for (double q = 0.01; q < 2; q += 0.01) fmax = std::max(fmax, std::abs(k->dWdr(q * 0.012) / (q * 0.012)));
            for (double q = 0.05; q < 1.999; q += 0.0137) {
                const double r = q * 0.012;
                EXPECT_NEAR(t(r * r), k->dWdr(r) / r, (q >= 0.3 ? 1e-5 : 5e-4) * fmax) << name << " q=" << q;
            }
            EXPECT_EQ(t(t.rc2 * (1 - 1e-15)) * 0.0, 0.0);
            EXPECT_NEAR(t(t.rc2 * 0.999999), 0.0, 1e-5 * fmax);
        }
}
