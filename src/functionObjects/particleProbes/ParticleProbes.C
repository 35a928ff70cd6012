// Registration of particleProbes (the model and its Usage: ParticleProbes.H).
#include "functionObjects/particleProbes/ParticleProbes.H"

namespace sgf {

SGF_REGISTER(FunctionObject, ParticleProbes, "particleProbes",
             "histories of particle fields at every executed step (OpenFOAM probes layout)")

} // namespace sgf
