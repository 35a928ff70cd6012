#include "submodels/boundaryModels/BoundaryModel.H"

namespace sgf {

SGF_REGISTER_FAMILY(BoundaryModel, "boundaries", "cloudProperties boundaries { <wall> { type ...; } }", 40);

std::unique_ptr<BoundaryModel> BoundaryModel::New(const Dictionary& d, const std::string& name, double dx) {
    return Registry::lookup(d, "boundary model")(d, name, dx);
}

Vec3 BoundaryModel::unitNormal(const Dictionary& d) {
    const Vec3 n = d.get<Vec3>("normal");
    const double l = mag(n);
    if (!(l > 0)) d.error("normal", "normal must be non-zero");
    return (1.0 / l) * n;
}

} // namespace sgf
