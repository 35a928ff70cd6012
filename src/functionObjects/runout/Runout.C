// Registration of runout (the model and its Usage: Runout.H).
#include "functionObjects/runout/Runout.H"

namespace sgf {

SGF_REGISTER(FunctionObject, Runout, "runout", "front of the soil along an axis and the deposit height")

} // namespace sgf
