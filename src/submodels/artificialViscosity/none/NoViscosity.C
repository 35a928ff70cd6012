// No artificial viscosity: the term is compiled out of the interaction loop.
#include "submodels/artificialViscosity/ArtificialViscosity.H"

namespace sgf {

class NoViscosity : public ArtificialViscosity {
public:
    explicit NoViscosity(const Dictionary& d) { d.checkKeywords({"type"}); }
    bool active() const override { return false; }
};

SGF_REGISTER(ArtificialViscosity, NoViscosity, "none")

} // namespace sgf
