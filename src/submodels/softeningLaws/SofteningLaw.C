#include "submodels/softeningLaws/SofteningLaw.H"

namespace sgf {

std::unique_ptr<SofteningLaw> SofteningLaw::New(const Dictionary& d) { return Registry::lookup(d, "softening")(d); }

} // namespace sgf
