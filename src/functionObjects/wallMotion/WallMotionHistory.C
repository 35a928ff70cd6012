// Registration of wallMotion (the model and its Usage: WallMotionHistory.H).
#include "functionObjects/wallMotion/WallMotionHistory.H"

namespace sgf {

SGF_REGISTER(FunctionObject, WallMotionHistory, "wallMotion",
             "prescribed displacement, velocity and acceleration of walls at every executed step")

} // namespace sgf
