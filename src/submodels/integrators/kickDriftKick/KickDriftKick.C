// Registration of kickDriftKick (the model and its Usage: KickDriftKick.H).
#include "submodels/integrators/kickDriftKick/KickDriftKick.H"

namespace sgf {

SGF_REGISTER(Integrator, KickDriftKick, "kickDriftKick",
             "kick-drift-kick (velocity Verlet): v at whole steps, rho and sigma with the mid-step velocity gradient")

} // namespace sgf
