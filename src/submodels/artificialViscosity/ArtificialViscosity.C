#include "submodels/artificialViscosity/ArtificialViscosity.H"

namespace sgf {

SGF_REGISTER_FAMILY(ArtificialViscosity, "artificialViscosity", "cloudProperties artificialViscosity { type ...; }",
                    60);

std::unique_ptr<ArtificialViscosity> ArtificialViscosity::New(const Dictionary& d) {
    return Registry::lookup(d, "artificial viscosity")(d);
}

} // namespace sgf
