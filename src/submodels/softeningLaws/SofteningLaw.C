#include "submodels/softeningLaws/SofteningLaw.H"

namespace sgf {

SGF_REGISTER_FAMILY(SofteningLaw, "softening", "a material's softening { type ...; }", 30);

std::unique_ptr<SofteningLaw> SofteningLaw::New(const Dictionary& d) { return Registry::lookup(d, "softening")(d); }

} // namespace sgf
