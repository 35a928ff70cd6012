#pragma once
/*---------------------------------------------------------------------------*\
Description
    Leap-frog integrator (the study's Eq. 2-21, Monaghan 1992; the scheme in
    Integrator.H). Velocity, density and stress live at half steps and
    positions at whole steps. As Eq. 2-21 says, the half-step quantities are
    first predicted to step n with the previous rates
    (v^n = v^{n-1/2} + dt_{n-1}/2 a^{n-1}, likewise rho, and sigma through the
    constitutive model so that the predicted stress is admissible), the rates
    are evaluated at n, and then v^{n-1/2} -> v^{n+1/2}. Without the
    prediction the stress would be advanced with a strain rate one half step
    old: forward Euler for the velocity-stress coupling, which grows without
    bound (a static elastic column blows up within 0.02 s). One rate
    evaluation per step.

Usage
    integrator { type leapFrog; }

    | keyword | meaning                          | default |
    | type    | leapFrog                         | -       |
\*---------------------------------------------------------------------------*/
#include "submodels/integrators/Integrator.H"

namespace sgf {

class LeapFrog : public Integrator {
public:
    explicit LeapFrog(const Dictionary& d) { d.checkKeywords({"type"}); }
    void step(IntegrableSystem& s, double dt) override {
        // rates at n: v, rho, sigma predicted from n-1/2 with the rates of step n-1
        // (the first step has no half-step state yet: rates at 0)
        if (dtPrev_ > 0)
            s.computeRatesAhead(0.5 * dtPrev_);
        else
            s.computeRates();
        const double dtKick = 0.5 * (dtPrev_ + dt);
        // v, rho: n-1/2 -> n+1/2 (the first step: 0 -> 1/2); sigma over the same interval;
        // then x^n -> x^{n+1}
        s.kickStressDrift(dtKick, dt);
        dtPrev_ = dt;
    }
    double memory() const override { return dtPrev_; }
    void setMemory(double m) override { dtPrev_ = m > 0 ? m : 0; } // (kickDriftKick's -1: v at a whole step)

private:
    double dtPrev_ = 0; ///< 0 before the first step: the first kick is dt/2
};

} // namespace sgf
