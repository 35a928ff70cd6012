#pragma once
/*---------------------------------------------------------------------------*\
Description
    energyBalance: the soil's energy bookkeeping (docs/theory.md §13). At each
    executed step the energies and powers of SphCloud::energyPowers are
    taken, and the powers integrated in time (trapezoidal rule between
    executions, from the start of this run):
        W_walls    work of the moving walls on the soil, -int (F_wall . v_wall + T . omega)
        W_loads    work of the surface loads, int F(t) . v
        W_gravity  work of gravity, int m g . v
        W_quietIn  work the quiet boundaries' prescribed parts put in: an incoming
                   wave, a moving frame, the static free field (Quiet.H)
        D_quiet    energy the quiet boundaries absorb, -int (P_quiet - P_quietIn)
        D_viscous  energy the artificial viscosity dissipates, -int m a_visc . v
        W_stress   internal work, int V sigma : D
        D_plastic  W_stress - (E_el - E_el0): what the soil dissipates (plastic; for an
                   elastic soil, the error of the stored-energy estimate)
    and the balance
        error = (W_walls + W_loads + W_gravity + W_quietIn)
                - (K - K0 + W_stress + D_viscous + D_quiet),
    reported also relative to the largest input work so far. Executed every
    step (executeInterval 1, the default) the integrals follow the run's own
    steps; executeInterval N samples the powers every N steps, a trapezoidal
    rule of step N dt (shakingColumn at dx 1 m, dt 1 ms: N = 10 moved the
    balance error by 0.08 % of the input, before the single-wall fix of issue
    19). writeInterval thins the
    output. The viscous term costs a second pass of the momentum sums each
    executed step (none without artificial viscosity): about one step's cost,
    which executeInterval divides.

Usage
    energy { type energyBalance; writeInterval 10; }
    -> postProcessing/energy/<startTime>/energyBalance.dat
       # Time K E_el W_walls W_loads W_gravity W_quietIn D_quiet D_viscous W_stress D_plastic input error relError

    | keyword         | meaning                                   | default |
    | writeInterval   | write every N executions                  | 1       |
\*---------------------------------------------------------------------------*/
#include "cloud/SphCloud.H"
#include "functionObjects/FunctionObject.H"

namespace sgf {

class EnergyBalance : public FunctionObject {
public:
    EnergyBalance(const std::string& name, const Dictionary& d, const FunctionObjectContext& ctx);
    void execute(double time) override;

private:
    long writeInterval_ = 1, executions_ = 0;
    bool started_ = false;
    double t0_ = 0, K0_ = 0, E0_ = 0, lastTime_ = 0, inputMax_ = 0;
    SphCloud::EnergyPowers last_;
    double walls_ = 0, loads_ = 0, gravity_ = 0, quietIn_ = 0, quiet_ = 0, viscous_ = 0, stress_ = 0;
};

} // namespace sgf
