// Registration of none (the model and its Usage: NoTensileCorrection.H).
#include "submodels/tensileInstability/none/NoTensileCorrection.H"

namespace sgf {

SGF_REGISTER(TensileInstability, NoTensileCorrection, "none", "no tensile-instability remedy")

} // namespace sgf
