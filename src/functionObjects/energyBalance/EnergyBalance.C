#include "functionObjects/energyBalance/EnergyBalance.H"

#include <algorithm>
#include <cmath>

namespace sgf {

SGF_REGISTER(FunctionObject, EnergyBalance, "energyBalance",
             "energy bookkeeping: input work, kinetic, elastic, viscous, quiet terms and the balance error")

EnergyBalance::EnergyBalance(const std::string& name, const Dictionary& d, const FunctionObjectContext& ctx)
    : FunctionObject(name, d, ctx) {
    auto keys = commonKeywords();
    keys.push_back("writeInterval");
    d.checkKeywords(keys);
    writeInterval_ = d.getOrDefault<long>("writeInterval", 1);
    if (writeInterval_ < 1) d.error("writeInterval", "expected 1 or more executions between writes");
    open("energyBalance",
         {"energy balance of cloud " + ctx.cloud->name() + " [J; per metre of depth in 2-D], since " +
              "this run started",
          "Time K E_el W_walls W_loads W_gravity W_quietIn D_quiet D_viscous W_stress D_plastic input "
          "error relError"});
    out_.precision(10);
}

void EnergyBalance::execute(double time) {
    const SphCloud::EnergyPowers p = ctx_.cloud->energyPowers();
    if (!started_) {
        started_ = true;
        t0_ = lastTime_ = time;
        K0_ = p.kinetic, E0_ = p.elastic;
        last_ = p;
    }
    const double h = 0.5 * (time - lastTime_); // trapezoids
    walls_ += h * (p.walls + last_.walls);
    loads_ += h * (p.loads + last_.loads);
    gravity_ += h * (p.gravity + last_.gravity);
    quietIn_ += h * (p.quietInput + last_.quietInput);
    quiet_ -= h * ((p.quiet - p.quietInput) + (last_.quiet - last_.quietInput));
    viscous_ -= h * (p.viscous + last_.viscous);
    stress_ += h * (p.stress + last_.stress);
    last_ = p;
    lastTime_ = time;
    const double input = walls_ + loads_ + gravity_ + quietIn_;
    inputMax_ = std::max(inputMax_, std::abs(input));
    const double error = input - (p.kinetic - K0_ + stress_ + viscous_ + quiet_);
    if (executions_++ % writeInterval_ != 0) return;
    out_ << time << ' ' << p.kinetic << ' ' << p.elastic << ' ' << walls_ << ' ' << loads_ << ' ' << gravity_ << ' '
         << quietIn_ << ' ' << quiet_ << ' ' << viscous_ << ' ' << stress_ << ' ' << stress_ - (p.elastic - E0_) << ' '
         << input << ' ' << error << ' ' << (inputMax_ > 0 ? error / inputMax_ : 0.0) << '\n';
    out_.flush();
}

} // namespace sgf
