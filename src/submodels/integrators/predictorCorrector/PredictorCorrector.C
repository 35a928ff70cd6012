// Registration of predictorCorrector (the model and its Usage: PredictorCorrector.H).
#include "submodels/integrators/predictorCorrector/PredictorCorrector.H"

namespace sgf {

SGF_REGISTER(Integrator, PredictorCorrector, "predictorCorrector",
             "second-order midpoint predictor-corrector (Chen 2013, Eq. 3-57...3-59)")

} // namespace sgf
