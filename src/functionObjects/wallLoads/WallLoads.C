// Registration of wallLoads (the model and its Usage: WallLoads.H).
#include "functionObjects/wallLoads/WallLoads.H"

namespace sgf {

SGF_REGISTER(FunctionObject, WallLoads, "wallLoads",
             "force and torque of the soil on walls; footing pressure, vane strength")

} // namespace sgf
