#pragma once
/*---------------------------------------------------------------------------*\
Description
    Second-order predictor-corrector (midpoint, the study's Eq. 3-57...3-59;
    the scheme in Integrator.H): rates at n give the state at n+1/2, rates at
    n+1/2 advance n -> n+1; the Jaumann rotation is added after the return
    mapping (Eq. 3-58, 3-59d). Two rate evaluations per step.

Usage
    integrator { type predictorCorrector; }

    | keyword | meaning                          | default |
    | type    | predictorCorrector               | -       |
\*---------------------------------------------------------------------------*/
#include "submodels/integrators/Integrator.H"

namespace sgf {

class PredictorCorrector : public Integrator {
public:
    explicit PredictorCorrector(const Dictionary& d) { d.checkKeywords({"type"}); }
    void step(IntegrableSystem& s, double dt) override {
        s.saveState();
        s.computeRates(); // rates at n
        s.drift(0.5 * dt); // x^{n+1/2} = x^n + dt/2 v^n
        s.kick(0.5 * dt); // v, rho at n+1/2
        s.updateStressSplit(0.5 * dt, false); // Eq. 3-58
        s.computeRates(); // rates at n+1/2
        s.keepMidpointStress();
        s.restoreState(); // v, rho, sigma back to n
        s.kick(dt); // n -> n+1 with the mid-point rates
        s.updateStressSplit(dt, true); // Eq. 3-59d: the half-step stress is rotated
        s.drift(0.5 * dt); // x^{n+1} = x^{n+1/2} + dt/2 v^{n+1} (trapezoidal in v)
    }
};

} // namespace sgf
