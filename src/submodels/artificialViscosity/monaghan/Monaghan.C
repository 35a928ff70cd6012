// Monaghan (1992) artificial viscosity: the model and its Usage in Monaghan.H.
#include "submodels/artificialViscosity/monaghan/Monaghan.H"

namespace sgf {

Monaghan::Monaghan(const Dictionary& d) {
    d.checkKeywords({"type", "alpha", "beta"});
    f_.alpha = d.getOrDefault<double>("alpha", 1.0);
    f_.beta = d.getOrDefault<double>("beta", 0.0);
    if (f_.alpha < 0 || f_.beta < 0) d.error("alpha", "alpha and beta must be >= 0");
}

SGF_REGISTER(ArtificialViscosity, Monaghan, "monaghan", "Monaghan (1992) artificial viscosity (alpha, beta)")

} // namespace sgf
