#include "submodels/integrators/Integrator.H"

namespace sgf {

SGF_REGISTER_FAMILY(Integrator, "integrator", "cloudProperties integrator { type ...; }", 50);

std::unique_ptr<Integrator> Integrator::New(const Dictionary& d) { return Registry::lookup(d, "integrator")(d); }

} // namespace sgf
