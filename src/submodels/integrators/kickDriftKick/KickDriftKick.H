#pragma once
/*---------------------------------------------------------------------------*\
Description
    Kick-drift-kick (velocity Verlet; the scheme in Integrator.H): velocity at
    whole steps, kicked by half steps; density and stress advanced over the
    whole step with the velocity gradient at the step's middle,
        v^{n+1/2}   = v^n + dt/2 a(x^n, rho^n, sigma^n)
        x^{n+1/2}   = x^n + dt/2 v^{n+1/2}
        rho^{n+1}   = rho^n + dt (drho/dt)(x^{n+1/2}, v^{n+1/2})
        sigma^{n+1} = sigma~(sigma^n, dt L(x^{n+1/2}, v^{n+1/2}))   (the constitutive model)
        x^{n+1}     = x^{n+1/2} + dt/2 v^{n+1/2}
        v^{n+1}     = v^{n+1/2} + dt/2 a(x^{n+1}, rho^{n+1}, sigma^{n+1})
    For the velocity-stress system of an elastic solid it is the staggered
    (symplectic) scheme: a wave mode of frequency w keeps its amplitude for
    w dt < 2, where leapFrog's rates at predicted states (Adams-Bashforth 2 in
    that system) grow unless the viscosity damps them. Two rate evaluations per
    step, each of a part of the sums: the velocity gradient at x^{n+1/2} and
    the force at x^{n+1}. The force serves the next step's first kick, and it
    is the rate written with a time folder, so a restart goes on from it. The
    viscosity of the force at x^{n+1} sees v^{n+1/2}.

Usage
    integrator { type kickDriftKick; }

    | keyword | meaning                          | default |
    | type    | kickDriftKick                    | -       |
\*---------------------------------------------------------------------------*/
#include "submodels/integrators/Integrator.H"

namespace sgf {

class KickDriftKick : public Integrator {
public:
    explicit KickDriftKick(const Dictionary& d) { d.checkKeywords({"type"}); }
    void step(IntegrableSystem& s, double dt) override {
        if (!ratesAtState_) s.computeRates(); // the first step, a restart without rates, a changed state
        s.kickVelocity(0.5 * dt); // v^{n+1/2}
        s.drift(0.5 * dt); // x^{n+1/2}
        s.computeRatesPart(RatesPart::velocityGradient); // drho/dt and L at the step's middle
        s.advanceDensityStress(dt); // rho, sigma: n -> n+1
        s.drift(0.5 * dt); // x^{n+1}
        s.computeRatesPart(RatesPart::force); // a^{n+1}
        s.kickVelocity(0.5 * dt); // v^{n+1}
        ratesAtState_ = true;
    }
    /// -1: the rates held are those of the state (a restart reads them with it). Negative, so
    /// that leapFrog reads it as a first step, not as a previous dt; leapFrog's dt (> 0) is
    /// read here as rates to evaluate anew
    double memory() const override { return ratesAtState_ ? -1.0 : 0.0; }
    void setMemory(double m) override { ratesAtState_ = m < 0; }
    void stateChanged() override { ratesAtState_ = false; }

private:
    bool ratesAtState_ = false;
};

} // namespace sgf
