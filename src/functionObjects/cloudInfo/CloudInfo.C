// Registration of cloudInfo (the model and its Usage: CloudInfo.H).
#include "functionObjects/cloudInfo/CloudInfo.H"

namespace sgf {

SGF_REGISTER(FunctionObject, CloudInfo, "cloudInfo",
             "particle count, kinetic and elastic energy, momentum, largest speed")

} // namespace sgf
