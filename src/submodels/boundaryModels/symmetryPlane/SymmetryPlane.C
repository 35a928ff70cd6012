#include "submodels/boundaryModels/symmetryPlane/SymmetryPlane.H"

namespace sgf {

SymmetryPlane::SymmetryPlane(const Dictionary& d, const std::string& name, double)
    : BoundaryModel(d, name) {
    d.checkKeywords({"type", "point", "normal", "removeAt"});
    p_ = d.get<Vec3>("point");
    n_ = d.get<Vec3>("normal");
    const double l = mag(n_);
    if (!(l > 0)) d.error("normal", "normal must be non-zero");
    n_ *= 1.0 / l;
}

SymmTensor SymmetryPlane::reflectTensor(const SymmTensor& s) const { return mirror(s, n_); }

SGF_REGISTER(BoundaryModel, SymmetryPlane, "symmetryPlane")

} // namespace sgf
