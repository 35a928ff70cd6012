// An artificial viscosity and a tensile-instability remedy registered from the test tree, to
// prove that each is its own files and one registration line: the cloud runs them without
// knowing them. Each restates a model of the suite (Monaghan's viscosity; the artificial stress
// through the pair-stress hooks) as a new type, and the rates must be the suite's to the bit.
#include "LatticeCloud.H"
#include "submodels/artificialViscosity/ViscosityModel.H"
#include "submodels/tensileInstability/artificialStress/ArtificialStress.H"

#include <cmath>
#include <gtest/gtest.h>

namespace sgf::test {

/// Usage: artificialViscosity { type testViscosity; alpha 0.5; }
struct TestViscosityFormula {
    static constexpr bool active = true;
    double alpha = 0;
    double operator()(double vr, double r2, double h, double cbar, double rhobar) const {
        const double hv = h * std::min(vr, 0.0), q = r2 + 0.01 * h * h;
        return hv * (0.0 * hv - alpha * cbar * q) / (q * q * rhobar); // Monaghan with beta 0
    }
};
class TestViscosity : public ViscosityModel<TestViscosityFormula> {
public:
    explicit TestViscosity(const Dictionary& d) { f_.alpha = d.get<double>("alpha"); }
    bool active() const override { return true; }
    TestViscosityFormula formula() const override { return f_; }

private:
    TestViscosityFormula f_;
};
SGF_REGISTER(ArtificialViscosity, TestViscosity, "testViscosity", "test: Monaghan's formula restated")

/// Usage: tensileInstability { type testPairStress; epsilon 0.3; }  (the artificial stress, n 4)
class TestPairStress : public TensileInstability {
public:
    explicit TestPairStress(const Dictionary& d) : epsilon_(d.get<double>("epsilon")) {}
    std::string describe() const override { return "testPairStress"; }
    void setup(const Kernel& k, double dx) override {
        const double Wdx = k.W(dx);
        w_ = k.tabulate([&](double r) { return std::pow(k.W(r) / Wdx, 4.0); });
    }
    const KernelTable* pairStressWeight() const override { return &w_; }
    bool particleStress(const SymmTensor& s, double rho, SymmTensor& R) const override {
        return ArtificialStress::tensor(s, rho, epsilon_, R);
    }

private:
    double epsilon_;
    KernelTable w_;
};
SGF_REGISTER(TensileInstability, TestPairStress, "testPairStress", "test: the artificial stress restated")

namespace {
/// dvdt and the strain rate of a lattice in tension with a converging velocity, after one evaluation.
std::vector<double> rates(const std::string& extra) {
    Lattice lat = lattice2D(8, 6, 0.01, 1000, [](const Vec3& x) { return Vec3{-0.3 * x.x, 0.2 * x.y * x.x, 0}; });
    std::vector<SymmTensor> sigma(lat.soil.positions.size(), SymmTensor{2e3, 300, 0, 1e3, 0, 0});
    lat.soil.symmTensorFields = {{"sigma", sigma}};
    const std::string props = std::string("kernel { type cubicSpline; } smoothingLengthRatio 1.2;\n"
                                          "integrator { type leapFrog; } gravity (0 0 0);\n"
                                          "materials { solid { type linearElastic; rho 1000; E 1e6; nu 0.3; } }\n") +
        extra;
    SphCloud c("soil", Dictionary::fromString(props), lat.geom, lat.soil, nullptr);
    c.computeRates();
    std::vector<double> out;
    const auto& f = c.fields();
    for (std::size_t i = 0; i < f.nSoil; ++i) {
        out.insert(out.end(), {f.dvdt[i].x, f.dvdt[i].y, f.drhodt[i], f.strainRate[i].xy});
    }
    return out;
}
} // namespace

TEST(PluginPairTerms, AViscosityFromTheTestTreeRunsInTheSums) {
    const auto suite = rates("artificialViscosity { type monaghan; alpha 0.5; beta 0; }");
    const auto mine = rates("artificialViscosity { type testViscosity; alpha 0.5; }");
    const auto none = rates("artificialViscosity { type none; }");
    EXPECT_EQ(suite, mine);
    EXPECT_NE(suite, none); // (the viscosity acts in this field)
}

TEST(PluginPairTerms, ATensileRemedyFromTheTestTreeRunsInTheSums) {
    const std::string av = "artificialViscosity { type none; }\n";
    const auto suite = rates(av + "tensileInstability { type artificialStress; epsilon 0.3; n 4; }");
    const auto mine = rates(av + "tensileInstability { type testPairStress; epsilon 0.3; }");
    const auto none = rates(av);
    EXPECT_EQ(suite, mine);
    EXPECT_NE(suite, none); // (the lattice is in tension)
}

} // namespace sgf::test
