// Leap-frog integrator (Eq. 2-21, Monaghan 1992); see Integrator.H for the scheme and Usage.
// Velocity, density and stress live at half steps and positions at whole steps. As Eq. 2-21
// says, the half-step quantities are first predicted to step n with the previous rates
// (v^n = v^{n-1/2} + dt_{n-1}/2 a^{n-1}, likewise rho and sigma through the constitutive
// model), the rates are evaluated at n, and then v^{n-1/2} -> v^{n+1/2}. Without the
// prediction the stress is advanced with a strain rate one half step old, which is forward
// Euler for the velocity-stress coupling and grows without bound (measured: a static elastic
// column blows up within 0.02 s).
#include "submodels/integrators/Integrator.H"

namespace sgf {

class LeapFrog : public Integrator {
public:
    explicit LeapFrog(const Dictionary& d) { d.checkKeywords({"type"}); }
    void step(IntegrableSystem& s, double dt) override {
        const bool predict = dtPrev_ > 0;
        if (predict) {
            s.saveState();             // v, rho, sigma at n-1/2
            s.kick(0.5 * dtPrev_);     // to n with the rates of step n-1
            s.updateStress(0.5 * dtPrev_);
        }
        s.computeRates();              // rates at n
        if (predict) s.restoreState(); // back to n-1/2
        const double dtKick = 0.5 * (dtPrev_ + dt);
        s.kick(dtKick);                // n-1/2 -> n+1/2 (the first step: 0 -> 1/2)
        s.updateStress(dtKick);
        s.drift(dt);                   // x^n -> x^{n+1}
        dtPrev_ = dt;
    }
    int evaluationsPerStep() const override { return 1; }
    double memory() const override { return dtPrev_; }
    void setMemory(double m) override { dtPrev_ = m; }

private:
    double dtPrev_ = 0; ///< 0 before the first step: the first kick is dt/2
};

SGF_REGISTER(Integrator, LeapFrog, "leapFrog")

} // namespace sgf
