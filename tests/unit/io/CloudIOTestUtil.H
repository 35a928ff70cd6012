#pragma once
/*---------------------------------------------------------------------------*\
Description
    Helpers shared by the io unit tests: a self-removing temp folder,
    synthetic clouds (optionally with awkward doubles for bit-exact checks)
    and a field-by-field comparison of two CloudData.
\*---------------------------------------------------------------------------*/
#include "io/CloudData.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>

namespace sgf {
namespace test {

namespace fs = std::filesystem;

/// A fresh folder under the system temp dir, removed on destruction.
class TempDir {
public:
    explicit TempDir(const std::string& tag) {
        static int counter = 0;
        path_ = fs::temp_directory_path() /
            ("sgf-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const fs::path& path() const { return path_; }
    fs::path operator/(const std::string& s) const { return path_ / s; }

private:
    fs::path path_;
};

inline std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline void writeText(const fs::path& p, const std::string& s) {
    fs::create_directories(p.parent_path());
    std::ofstream out(p, std::ios::binary);
    out << s;
}

/// Deterministic cloud with label, scalar, vector and symmTensor fields.
/// nasty = true mixes in values that only a 17-digit / binary write keeps:
/// 1/3, denormals, -0, 1e308, pi*1e-300, random bit patterns.
inline CloudData makeCloud(const std::string& name, std::size_t n, double t, bool nasty) {
    std::mt19937_64 rng(12345 + static_cast<unsigned>(n) + static_cast<unsigned>(t * 1000));
    std::uniform_real_distribution<double> u(-1, 1);
    const double special[] = {1.0 / 3.0,
                              5e-324,
                              -0.0,
                              1e308,
                              M_PI * 1e-300,
                              0.1 + 0.2,
                              123456789.123456789,
                              -2.5e-17,
                              2.2250738585072014e-308};
    auto val = [&](std::size_t i, int k) {
        if (nasty && (i + k) % 4 == 0) return special[(i + k) % (sizeof special / sizeof *special)];
        if (nasty) return u(rng) * std::pow(10.0, (static_cast<int>(i) % 13) - 6);
        return 0.001 * static_cast<double>(i) + 0.1 * k + t;
    };
    CloudData c;
    c.name = name;
    std::vector<long> mat, id;
    std::vector<double> rho, eps;
    std::vector<Vec3> U;
    std::vector<SymmTensor> sig;
    for (std::size_t i = 0; i < n; ++i) {
        c.positions.emplace_back(val(i, 0), val(i, 1), val(i, 2));
        mat.push_back(static_cast<long>(i % 3));
        id.push_back(nasty && i == 1 ? 2147483647L : (nasty && i == 2 ? -2147483648L : long(i)));
        rho.push_back(2000 + val(i, 3));
        eps.push_back(val(i, 4));
        U.emplace_back(val(i, 5), val(i, 6), val(i, 7));
        sig.emplace_back(val(i, 8), val(i, 9), val(i, 10), val(i, 11), val(i, 12), val(i, 13));
    }
    c.labelFields = {{"material", mat}, {"origId", id}};
    c.scalarFields = {{"epsilonP", eps}, {"rho", rho}};
    c.vectorFields = {{"U", U}};
    c.symmTensorFields = {{"sigma", sig}};
    return c;
}

inline bool same(double a, double b, double relTol) {
    if (relTol == 0) return std::memcmp(&a, &b, sizeof a) == 0;
    return std::abs(a - b) <= relTol * std::max({1e-300, std::abs(a), std::abs(b)});
}

inline ::testing::AssertionResult sameComps(const double* a, const double* b, int n, double tol) {
    for (int k = 0; k < n; ++k)
        if (!same(a[k], b[k], tol)) {
            std::ostringstream m;
            m.precision(17);
            m << "component " << k << ": " << a[k] << " vs " << b[k];
            return ::testing::AssertionFailure() << m.str();
        }
    return ::testing::AssertionSuccess();
}

/// Same particles and fields (looked up by name); relTol = 0 means bit-exact.
inline void expectSameCloud(const CloudData& a, const CloudData& b, double relTol) {
    EXPECT_EQ(a.name, b.name);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a.labelFields.size(), b.labelFields.size());
    EXPECT_EQ(a.scalarFields.size(), b.scalarFields.size());
    EXPECT_EQ(a.vectorFields.size(), b.vectorFields.size());
    EXPECT_EQ(a.symmTensorFields.size(), b.symmTensorFields.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        ASSERT_TRUE(sameComps(&a.positions[i].x, &b.positions[i].x, 3, relTol)) << "positions " << i;
    for (const auto& [n, v] : a.labelFields) {
        const auto* w = b.findLabel(n);
        ASSERT_NE(w, nullptr) << n;
        EXPECT_EQ(v, *w) << n;
    }
    for (const auto& [n, v] : a.scalarFields) {
        const auto* w = b.findScalar(n);
        ASSERT_NE(w, nullptr) << n;
        for (std::size_t i = 0; i < v.size(); ++i) ASSERT_TRUE(sameComps(&v[i], &(*w)[i], 1, relTol)) << n << " " << i;
    }
    for (const auto& [n, v] : a.vectorFields) {
        const auto* w = b.findVector(n);
        ASSERT_NE(w, nullptr) << n;
        for (std::size_t i = 0; i < v.size(); ++i)
            ASSERT_TRUE(sameComps(&v[i].x, &(*w)[i].x, 3, relTol)) << n << " " << i;
    }
    for (const auto& [n, v] : a.symmTensorFields) {
        const auto* w = b.findSymmTensor(n);
        ASSERT_NE(w, nullptr) << n;
        for (std::size_t i = 0; i < v.size(); ++i)
            ASSERT_TRUE(sameComps(&v[i].xx, &(*w)[i].xx, 6, relTol)) << n << " " << i;
    }
}

} // namespace test
} // namespace sgf
