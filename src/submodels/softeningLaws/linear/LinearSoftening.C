// Registration of linear (the model and its Usage: LinearSoftening.H).
#include "submodels/softeningLaws/linear/LinearSoftening.H"

namespace sgf {

SGF_REGISTER(SofteningLaw, LinearSoftening, "linear", "cohesion falls linearly with plastic strain to its residual")

} // namespace sgf
