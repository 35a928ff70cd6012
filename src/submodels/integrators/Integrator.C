#include "submodels/integrators/Integrator.H"

namespace sgf {

std::unique_ptr<Integrator> Integrator::New(const Dictionary& d) { return Registry::lookup(d, "integrator")(d); }

} // namespace sgf
