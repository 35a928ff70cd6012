// Registration of monaghan (the model and its Usage: Monaghan.H).
#include "submodels/artificialViscosity/monaghan/Monaghan.H"

namespace sgf {

SGF_REGISTER(ArtificialViscosity, Monaghan, "monaghan", "Monaghan (1992) artificial viscosity (alpha, beta)")

} // namespace sgf
