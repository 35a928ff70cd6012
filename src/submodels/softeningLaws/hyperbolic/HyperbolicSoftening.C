// Registration of hyperbolic (the model and its Usage: HyperbolicSoftening.H).
#include "submodels/softeningLaws/hyperbolic/HyperbolicSoftening.H"

namespace sgf {

SGF_REGISTER(SofteningLaw, HyperbolicSoftening, "hyperbolic", "hyperbolic softening of the cohesion (Lo 1972)")

} // namespace sgf
