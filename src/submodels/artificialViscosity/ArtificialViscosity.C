#include "submodels/artificialViscosity/ArtificialViscosity.H"

namespace sgf {

std::unique_ptr<ArtificialViscosity> ArtificialViscosity::New(const Dictionary& d) {
    return Registry::lookup(d, "artificial viscosity")(d);
}

} // namespace sgf
