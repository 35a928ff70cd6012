// Monaghan (1992) artificial viscosity; see ArtificialViscosity.H for the formula and Usage.
#include "submodels/artificialViscosity/ArtificialViscosity.H"

namespace sgf {

class Monaghan : public ArtificialViscosity {
public:
    explicit Monaghan(const Dictionary& d) {
        d.checkKeywords({"type", "alpha", "beta"});
        alpha_ = d.getOrDefault<double>("alpha", 1.0);
        beta_ = d.getOrDefault<double>("beta", 0.0);
        if (alpha_ < 0 || beta_ < 0) d.error("alpha", "alpha and beta must be >= 0");
    }
    bool active() const override { return alpha_ > 0 || beta_ > 0; }
};

SGF_REGISTER(ArtificialViscosity, Monaghan, "monaghan")

} // namespace sgf
