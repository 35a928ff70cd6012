#include "submodels/tensileInstability/TensileInstability.H"

namespace sgf {

SGF_REGISTER_FAMILY(TensileInstability, "tensileInstability", "cloudProperties tensileInstability { type ...; }", 70);

std::unique_ptr<TensileInstability> TensileInstability::New(const Dictionary& d) {
    return Registry::lookup(d, "tensileInstability")(d);
}

} // namespace sgf
