#pragma once
/*---------------------------------------------------------------------------*\
Description
    The material-point driver behind the soilElementTest utility: one particle
    of any registered constitutive model, driven through a strain-controlled
    simple-shear path with the solver's own correctStress (same Jaumann
    rotation and return mapping, no second implementation). The velocity
    gradient is v_x = gammaDot y: strain rate xy = gammaDot/2, spin
    w_xy = gammaDot/2; gamma is the engineering shear strain, tau = sigma_xy.
        monotonicSimpleShear  0 -> gammaMax at a constant rate
        cyclicSimpleShear     for each amplitude, a fresh specimen: 0 -> +ga,
                              then `cycles` cycles +ga -> -ga -> +ga; the last
                              cycle gives G_sec = (tau(+ga) - tau(-ga)) / (2 ga)
                              and the damping xi = A_loop / (2 pi tau_a ga)
                              (docs/theory.md Eq. 7.6, Section 3.5.3)

Usage (system/soilElementTestDict)
    dimension     3;
    initialStress (-100e3 0 0 -100e3 0 -100e3);   // Pa, tension positive (default 0)
    material      { type druckerPrager; rho 1800; K 5e6; nu 0.45; phi 0; c 10e3; matching shear; }
    test          { type cyclicSimpleShear; amplitudes (1e-4 1e-3 1e-2); cycles 2; rate 0.01; stepsPerCycle 400; }
    // test       { type monotonicSimpleShear; gammaMax 0.05; rate 0.01; steps 2000; }

    | keyword (test) | meaning                                   | default |
    | type           | monotonicSimpleShear or cyclicSimpleShear | -       |
    | gammaMax       | final shear strain (monotonic)            | -       |
    | amplitudes     | shear strain amplitudes (cyclic)          | -       |
    | cycles         | full cycles per amplitude (cyclic)        | 2       |
    | rate           | shear strain rate [1/s]                   | -       |
    | steps          | steps (monotonic)                         | 1000    |
    | stepsPerCycle  | steps per cycle, a multiple of 4 (cyclic) | 400     |
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"

#include <filesystem>
#include <iosfwd>
#include <vector>

namespace sgf {

struct ElementTestPoint {
    double t, gamma, tau, p, q, epsP; ///< q = sqrt(3 J2)
};

struct ElementTestLoop {
    double gammaA, Gsec, GsecOverGmax, damping;
};

struct ElementTestResult {
    std::vector<double> amplitudes; ///< one curve per amplitude (monotonic: gammaMax)
    std::vector<std::vector<ElementTestPoint>> curves;
    std::vector<ElementTestLoop> loops; ///< cyclic only
    double Gmax = 0;
};

/// Run the test described by dict (system/soilElementTestDict); progress to log if given.
ElementTestResult runSoilElementTest(const Dictionary& dict, std::ostream* log = nullptr);

/// postProcessing/soilElementTest/0/{stressStrain.dat, modulusDamping.dat} under caseDir.
void writeSoilElementTest(const std::filesystem::path& caseDir, const ElementTestResult& r);

} // namespace sgf
