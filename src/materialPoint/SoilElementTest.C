#include "materialPoint/SoilElementTest.H"
#include "core/error/Error.H"
#include "io/AtomicFiles.H"
#include "particles/ParticleFields.H"
#include "submodels/constitutiveModels/ConstitutiveModel.H"

#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace sgf {

namespace {

/// One specimen: a single particle of the model, starting from the initial stress.
struct Specimen {
    ParticleFields f;
    ConstitutiveModel& model;
    double t = 0, gamma = 0;
    Specimen(ConstitutiveModel& m, const SymmTensor& s0) : model(m) {
        f.nSoil = 1;
        f.resize(1);
        f.sigma[0] = s0;
        f.rho[0] = m.rho0();
        m.addState(f);
        f.addScalar("epsilonP");
    }
    /// Shear at gammaDot for dt (engineering strain), through the solver's update.
    void shear(double gammaDot, double dt) {
        f.strainRate[0] = SymmTensor(0, 0.5 * gammaDot, 0, 0, 0, 0);
        f.spin[0] = Vec3{0, 0, 0.5 * gammaDot};
        model.correctStress(f, {0}, dt);
        t += dt;
        gamma += gammaDot * dt;
    }
    ElementTestPoint point() const {
        const SymmTensor& s = f.sigma[0];
        const SymmTensor d = dev(s);
        return {t, gamma, s.xy, -s.tr() / 3.0, std::sqrt(1.5 * ddot(d, d)), f.scalarState.at("epsilonP")[0]};
    }
};

ElementTestLoop lastLoop(const std::vector<ElementTestPoint>& c, std::size_t begin, double ga, double Gmax) {
    // the last cycle runs +ga -> -ga -> +ga over points [begin, end)
    double area = 0;
    for (std::size_t k = begin + 1; k < c.size(); ++k)
        area += 0.5 * (c[k].tau + c[k - 1].tau) * (c[k].gamma - c[k - 1].gamma);
    const std::size_t mid = begin + (c.size() - 1 - begin) / 2;
    const double tauA = 0.5 * (c[begin].tau - c[mid].tau);
    const double G = tauA / ga;
    return {ga, G, G / Gmax, tauA > 0 ? std::abs(area) / (2.0 * M_PI * tauA * ga) : 0.0};
}

} // namespace

ElementTestResult runSoilElementTest(const Dictionary& dict, std::ostream* log) {
    dict.checkKeywords({"FoamFile", "dimension", "initialStress", "material", "test"});
    const int dim = dict.getOrDefault<int>("dimension", 3);
    if (dim != 2 && dim != 3) dict.error("dimension", "expected 2 (plane strain) or 3");
    const SymmTensor s0 = dict.getOrDefault<SymmTensor>("initialStress", SymmTensor{});
    if (!dict.isDict("material")) dict.error("material", "expected a sub-dictionary material { type ...; }");
    if (!dict.isDict("test")) dict.error("test", "expected a sub-dictionary test { type ...; }");
    auto model = ConstitutiveModel::New(dict.subDict("material"), dim);
    const Dictionary& t = dict.subDict("test");
    const std::string type = t.getWord("type", {"monotonicSimpleShear", "cyclicSimpleShear"});
    const double rate = t.get<double>("rate");
    if (!(rate > 0)) t.error("rate", "the shear strain rate must be > 0");
    ElementTestResult r;
    r.Gmax = model->elastic().G;
    if (type == "monotonicSimpleShear") {
        t.checkKeywords({"type", "gammaMax", "rate", "steps"});
        const double gmax = t.get<double>("gammaMax");
        const int steps = t.getOrDefault<int>("steps", 1000);
        if (!(gmax > 0)) t.error("gammaMax", "expected a positive shear strain");
        if (steps < 1) t.error("steps", "expected at least one step");
        Specimen sp(*model, s0);
        std::vector<ElementTestPoint> c{sp.point()};
        const double dt = gmax / rate / steps;
        for (int k = 0; k < steps; ++k) {
            sp.shear(rate, dt);
            c.push_back(sp.point());
        }
        r.amplitudes.push_back(gmax);
        r.curves.push_back(std::move(c));
        if (log) *log << "monotonic simple shear to gamma " << gmax << ": tau " << r.curves[0].back().tau << " Pa\n";
        return r;
    }
    t.checkKeywords({"type", "amplitudes", "cycles", "rate", "stepsPerCycle"});
    const auto amps = t.get<std::vector<double>>("amplitudes");
    const int cycles = t.getOrDefault<int>("cycles", 2);
    const int perCycle = t.getOrDefault<int>("stepsPerCycle", 400);
    if (amps.empty()) t.error("amplitudes", "expected at least one amplitude");
    for (double a : amps)
        if (!(a > 0)) t.error("amplitudes", "amplitudes must be > 0");
    if (cycles < 1) t.error("cycles", "expected at least one cycle");
    if (perCycle < 4 || perCycle % 4) t.error("stepsPerCycle", "expected a positive multiple of 4");
    // every point of every loop is kept (stressStrain.dat): refuse what would not fit
    const double points = static_cast<double>(amps.size()) * (perCycle / 4 + static_cast<double>(cycles) * perCycle);
    if (points > 1e7)
        t.error("cycles",
                "amplitudes x cycles x stepsPerCycle make " + std::to_string(static_cast<long long>(points)) +
                    " points of the stress-strain curves, more than 1e7 (each is kept and written): "
                    "fewer cycles or stepsPerCycle");
    const int quarter = perCycle / 4;
    for (double ga : amps) {
        Specimen sp(*model, s0); // a fresh specimen per amplitude
        const double dt = ga / quarter / rate;
        std::vector<ElementTestPoint> c{sp.point()};
        for (int k = 0; k < quarter; ++k) {
            sp.shear(rate, dt);
            c.push_back(sp.point());
        }
        std::size_t lastBegin = 0;
        for (int n = 0; n < cycles; ++n) {
            lastBegin = c.size() - 1;
            for (int k = 0; k < 2 * quarter; ++k) {
                sp.shear(-rate, dt);
                c.push_back(sp.point());
            }
            for (int k = 0; k < 2 * quarter; ++k) {
                sp.shear(rate, dt);
                c.push_back(sp.point());
            }
        }
        r.loops.push_back(lastLoop(c, lastBegin, ga, r.Gmax));
        r.amplitudes.push_back(ga);
        r.curves.push_back(std::move(c));
        if (log)
            *log << "amplitude " << ga << ": G/Gmax " << r.loops.back().GsecOverGmax << ", damping "
                 << r.loops.back().damping << "\n";
    }
    return r;
}

void writeSoilElementTest(const std::filesystem::path& caseDir, const ElementTestResult& r) {
    const auto dir = caseDir / "postProcessing" / "soilElementTest" / "0";
    std::filesystem::create_directories(dir);
    std::ostringstream s;
    s << std::setprecision(10) << "# amplitude t gamma tau p q epsilonP\n";
    for (std::size_t a = 0; a < r.curves.size(); ++a)
        for (const auto& p : r.curves[a])
            s << r.amplitudes[a] << ' ' << p.t << ' ' << p.gamma << ' ' << p.tau << ' ' << p.p << ' ' << p.q << ' '
              << p.epsP << '\n';
    writeFileAtomic(dir / "stressStrain.dat", s.str());
    if (r.loops.empty()) return;
    std::ostringstream m;
    m << std::setprecision(10) << "# gammaA Gsec G/Gmax damping (Gmax " << r.Gmax << " Pa)\n";
    for (const auto& l : r.loops) m << l.gammaA << ' ' << l.Gsec << ' ' << l.GsecOverGmax << ' ' << l.damping << '\n';
    writeFileAtomic(dir / "modulusDamping.dat", m.str());
}

} // namespace sgf
