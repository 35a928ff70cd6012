// Registration of leapFrog (the model and its Usage: LeapFrog.H).
#include "submodels/integrators/leapFrog/LeapFrog.H"

namespace sgf {

SGF_REGISTER(Integrator, LeapFrog, "leapFrog", "leap-frog, velocities at half steps (Chen 2013, Eq. 2-21)")

} // namespace sgf
