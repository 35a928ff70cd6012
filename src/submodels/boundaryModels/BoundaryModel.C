#include "submodels/boundaryModels/BoundaryModel.H"

namespace sgf {

std::unique_ptr<BoundaryModel> BoundaryModel::New(const Dictionary& d, const std::string& name, double dx) {
    return Registry::lookup(d, "boundary model")(d, name, dx);
}

} // namespace sgf
