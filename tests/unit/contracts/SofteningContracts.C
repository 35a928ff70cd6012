// Contract tests over every registered softening law (SofteningLaw::Registry, docs/theory.md §5),
// one test line per law and contract, so that a new law is tested the day it registers:
//   PeakAndResidual          c(0) is the peak, c at a large plastic strain the residual
//   MonotoneFromPeakToResidual  c never rises with the plastic strain and stays in [residual, peak]
//   PlasticModulusIsTheSlope Hp <= 0 and Hp is the one-sided (towards larger epsP) slope of c,
//                            which the Newton returns of Eq. 4.7 and 6.2 rely on
// Each registered law needs an entry in samples() below; a registered law without one fails
// every test, saying so.
#include "contracts/RegistryContract.H"
#include "submodels/softeningLaws/SofteningLaw.H"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <string>
#include <vector>

using namespace sgf;

namespace {

struct Sample {
    std::string label;
    std::string dict; ///< the softening { } dictionary
    double peak; ///< c at epsP = 0
    double residual; ///< c as epsP grows without bound
};

/// One or more sample laws per registered name. A new law: add its entry here.
const test::SampleTable<Sample>& samples() {
    static const test::SampleTable<Sample> m = {
        {"linear",
         {{"Usage: floor at 15 kPa", "type linear; cPeak 69e3; Hp -1e7; cResidual 15e3;", 69e3, 15e3},
          {"no floor: down to 0", "type linear; cPeak 69e3; Hp -1e7;", 69e3, 0}}},
        {"exponential", {{"Usage", "type exponential; cPeak 69e3; cResidual 15e3; eta 20;", 69e3, 15e3}}},
        {"hyperbolic",
         {{"Usage: floor reached at epsP 0.31", "type hyperbolic; cPeak 2.68e3; k1 1.2e-4; k2 3.9e-4; cResidual 1.4e3;",
           2.68e3, 1.4e3},
          {"no floor: asymptote cPeak - 1/k2", "type hyperbolic; cPeak 69e3; k1 1e-6; k2 2e-5;", 69e3,
           69e3 - 1 / 2e-5}}},
        {"table",
         {{"Usage", "type table; epsilonP (0 0.05 0.2); c (69e3 30e3 15e3);", 69e3, 15e3},
          {"first point past 0", "type table; epsilonP (0.01 0.1); c (50e3 10e3);", 50e3, 10e3}}},
    };
    return m;
}

class ContractSoftening : public test::RegistryContract<Sample> {
protected:
    ContractSoftening() : RegistryContract(samples(), "SofteningContracts.C") {}
    static std::unique_ptr<SofteningLaw> law(const Sample& s) {
        return SofteningLaw::New(Dictionary::fromString(s.dict));
    }
};

constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double large = 1e6; // a plastic strain no run reaches: "without bound"

/// 0, a uniform grid over [0, 1] (the strains of a run) and a logarithmic one up to `large`.
std::vector<double> strainGrid() {
    std::vector<double> e{0.0};
    for (int k = 1; k <= 10000; ++k) e.push_back(1e-4 * k);
    for (int k = 0; k <= 1400; ++k) e.push_back(std::pow(10.0, -8 + 0.01 * k));
    std::sort(e.begin(), e.end());
    return e;
}

} // namespace

TEST_P(ContractSoftening, PeakAndResidual) {
    // c(0) = peak to 4 eps (round-off of the law's arithmetic); c(1e6) = residual to 1e-6 of the
    // peak: exact for the laws with a floor or an end, and the no-floor hyperbolic law is within
    // k1/(k2^2 1e6) = 2.5e-3 Pa of its asymptote there.
    for (const Sample& s : all()) {
        SCOPED_TRACE(GetParam() + ": " + s.label);
        const auto c = law(s);
        EXPECT_NEAR(c->c(0.0), s.peak, 4 * eps * s.peak);
        EXPECT_NEAR(c->c(large), s.residual, 1e-6 * s.peak);
    }
}

TEST_P(ContractSoftening, MonotoneFromPeakToResidual) {
    // On 11 400 strains from 0 to 1e6: c(e_k+1) <= c(e_k), allowing 4 eps of the peak for the
    // round-off of exp and of the divisions, and residual <= c <= peak to the same.
    const auto grid = strainGrid();
    for (const Sample& s : all()) {
        SCOPED_TRACE(GetParam() + ": " + s.label);
        const auto c = law(s);
        const double tol = 4 * eps * s.peak;
        double last = c->c(0.0);
        for (double e : grid) {
            const double now = c->c(e);
            ASSERT_LE(now, last + tol) << "the cohesion rises at epsP " << e << ": " << last << " -> " << now;
            ASSERT_LE(now, s.peak + tol) << "epsP " << e;
            ASSERT_GE(now, s.residual - 1e-6 * s.peak) << "below the residual at epsP " << e;
            last = now;
        }
    }
}

TEST_P(ContractSoftening, PlasticModulusIsTheSlope) {
    // At strains off the grid's round numbers (so off the kinks of the samples), Hp <= 0 and Hp
    // is the forward difference (c(e + h) - c(e)) / h, h = 1e-8: its truncation error c'' h / 2
    // (at most 0.2 Pa for the samples) and round-off eps c / h (1.5e-3 Pa) sit well inside
    // 1e-5 |Hp| + 1e-6 peak.
    std::vector<double> points;
    for (int k = 0; k < 400; ++k) points.push_back((k + 0.37) / 400.0);
    for (int k = 0; k < 90; ++k) points.push_back(std::pow(10.0, -6 + 0.1 * k + 0.037));
    const double h = 1e-8;
    for (const Sample& s : all()) {
        SCOPED_TRACE(GetParam() + ": " + s.label);
        const auto c = law(s);
        for (double e : points) {
            const double Hp = c->Hp(e), fd = (c->c(e + h) - c->c(e)) / h;
            ASSERT_LE(Hp, 0.0) << "a hardening modulus at epsP " << e;
            ASSERT_NEAR(Hp, fd, 1e-5 * std::abs(Hp) + 1e-6 * s.peak) << "epsP " << e;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(, ContractSoftening, ::testing::ValuesIn(SofteningLaw::Registry::names()),
                         test::registryParamName);

TEST(ContractSofteningSamples, EverySampleIsARegisteredLaw) {
    test::expectEverySampleRegistered(samples(), SofteningLaw::Registry::names(), "SofteningContracts.C");
}
