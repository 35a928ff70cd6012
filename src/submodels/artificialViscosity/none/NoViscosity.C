// Registration of none (the model and its Usage: NoViscosity.H).
#include "submodels/artificialViscosity/none/NoViscosity.H"

namespace sgf {

SGF_REGISTER(ArtificialViscosity, NoViscosity, "none", "no artificial viscosity (the term is compiled out)")

} // namespace sgf
