// Registration of exponential (the model and its Usage: ExponentialSoftening.H).
#include "submodels/softeningLaws/exponential/ExponentialSoftening.H"

namespace sgf {

SGF_REGISTER(SofteningLaw, ExponentialSoftening, "exponential", "cohesion decays exponentially to its residual")

} // namespace sgf
