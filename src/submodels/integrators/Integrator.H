#pragma once
/*---------------------------------------------------------------------------*\
Description
    Time-integrator family. An integrator drives an IntegrableSystem through
    one step with the system's elementary operations, so the same scheme runs
    the particle cloud and (in the tests) a harmonic oscillator.

    leapFrog (Eq. 2-21): velocity, density and stress at half steps,
        v^{n+1/2} = v^{n-1/2} + (dt_{n-1} + dt_n)/2 a^n,  x^{n+1} = x^n + dt_n v^{n+1/2}
    (the first step kicks by dt/2); the rates a^n are evaluated at v, rho, sigma
    predicted from n-1/2 to n with the previous rates (sigma through the constitutive
    model). One rate evaluation per step.
    kickDriftKick (velocity Verlet): v at whole steps, kicked by dt/2 with the
        rates at x^n and at x^{n+1}; rho and sigma advanced over dt with the
        rates at x^{n+1/2}, v^{n+1/2}. Symplectic for the velocity-stress system
        of an elastic solid (leapFrog is Adams-Bashforth 2 in it). Two
        evaluations per step.
    predictorCorrector (Eq. 3-57…3-59, midpoint): rates at n give the state at
    n+1/2; rates at n+1/2 advance n -> n+1. Two evaluations per step. The stress
    is split as the study does: the return mapping sees the strain increment
    only, and the Jaumann rotation is added explicitly after it,
        sigma^{n+1/2} = sigma~(sigma^n, dt/2 D^n) + dt/2 (W^n sigma^n - sigma^n W^n)          (3-58)
        sigma^{n+1}   = sigma~(sigma^n, dt D^{n+1/2})
                        + dt (W^{n+1/2} sigma^{n+1/2} - sigma^{n+1/2} W^{n+1/2})          (3-59d)
    so the rotation is second order (the predicted half-step stress is rotated).
    The rotation is added after the return mapping, so a stress on the yield
    surface (at the apex above all) can lie outside it by O(dt W sigma) until
    the next step's return mapping.

Usage
    integrator { type leapFrog; }      // or kickDriftKick, predictorCorrector
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "core/selection/Registry.H"

#include <memory>

namespace sgf {

/// The rates of one evaluation: all, drho/dt with the velocity gradient (strain rate, spin), or a.
enum class RatesPart { all, velocityGradient, force };

/// What an integrator needs of a system.
class IntegrableSystem {
public:
    virtual ~IntegrableSystem() = default;
    virtual void computeRates() = 0; ///< a, drho/dt, strain rate, spin at the current state
    /// Only the rates of `part` at the current state (the others as they were, or also new:
    /// a system may compute them all). Cheaper than computeRates where the system can split.
    virtual void computeRatesPart(RatesPart part) {
        (void)part;
        computeRates();
    }
    virtual void kick(double dt) = 0; ///< v += a dt; rho += drho/dt dt
    virtual void kickVelocity(double dt) = 0; ///< v += a dt (rho as it is)
    /// rho += drho/dt dt and the constitutive update over dt, with the current rates
    virtual void advanceDensityStress(double dt) = 0;
    virtual void updateStress(double dt) = 0; ///< constitutive update over dt with current rates
    virtual void drift(double dt) = 0; ///< x += v dt (soil and moving walls)
    /// kick(dtKick), updateStress(dtKick), drift(dtDrift) in one go: a system may do the three in
    /// one pass over its particles (one parallel region instead of three; the same result)
    virtual void kickStressDrift(double dtKick, double dtDrift) {
        kick(dtKick);
        updateStress(dtKick);
        drift(dtDrift);
    }
    virtual void saveState() = 0; ///< remember v, rho, sigma, model state
    virtual void restoreState() = 0; ///< back to the saved v, rho, sigma, model state (not x)
    /// Keep the current stress as the half-step stress of Eq. 3-59d (before restoreState).
    virtual void keepMidpointStress() {}
    /// Constitutive update over dt with the rotation split off (Eq. 3-58, 3-59d): the model
    /// sees the strain rate only, then dt (W sigma - sigma W) is added with the current spin and
    /// the stress before the update, or the kept half-step stress when `midpoint`. Systems
    /// without the split fall back to updateStress.
    virtual void updateStressSplit(double dt, bool midpoint) {
        (void)midpoint;
        updateStress(dt);
    }
    /// Rates at the state predicted dt ahead with the last rates (v, rho, sigma advanced, model
    /// state and positions unchanged), leaving the state itself as it was. Systems that can,
    /// fold the prediction into the evaluation; this default goes through the state.
    virtual void computeRatesAhead(double dt) {
        saveState();
        kick(dt);
        updateStress(dt);
        computeRates();
        restoreState();
    }
};

class Integrator {
public:
    using Registry = sgf::Registry<Integrator, const Dictionary&>;
    static std::unique_ptr<Integrator> New(const Dictionary& d);
    virtual ~Integrator() = default;
    virtual void step(IntegrableSystem& s, double dt) = 0;
    /// Scheme memory that a restart must restore (leap-frog: the previous dt; kickDriftKick: -1
    /// when its rates are those of the state). Each scheme reads another's as a first step.
    virtual double memory() const { return 0; }
    virtual void setMemory(double) {}
    /// The system's state was changed between steps (a wall removed, a remedy's pass): rates
    /// kept from the last step no longer hold.
    virtual void stateChanged() {}
};

} // namespace sgf
