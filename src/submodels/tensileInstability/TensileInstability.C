#include "submodels/tensileInstability/TensileInstability.H"

namespace sgf {

std::unique_ptr<TensileInstability> TensileInstability::New(const Dictionary& d) {
    return Registry::lookup(d, "tensileInstability")(d);
}

} // namespace sgf
