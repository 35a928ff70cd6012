// Leap-frog integrator (Eq. 2-21); see Integrator.H for the scheme and Usage.
#include "submodels/integrators/Integrator.H"

namespace sgf {

class LeapFrog : public Integrator {
public:
    explicit LeapFrog(const Dictionary& d) { d.checkKeywords({"type"}); }
    void step(IntegrableSystem& s, double dt) override {
        s.computeRates();
        const double dtKick = 0.5 * (dtPrev_ + dt);
        s.kick(dtKick);
        s.updateStress(dtKick);
        s.drift(dt);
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
