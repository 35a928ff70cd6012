#include "submodels/boundaryModels/symmetryPlane/SymmetryPlane.H"

namespace sgf {

SymmetryPlane::SymmetryPlane(const Dictionary& d, const std::string& name, double) : BoundaryModel(d, name) {
    d.checkKeywords({"type", "point", "normal", "removeAt"});
    p_ = d.get<Vec3>("point");
    n_ = unitNormal(d);
}

std::vector<ImageTransform> SymmetryPlane::imageTransforms() const {
    ImageTransform t;
    t.point = p_;
    t.normal = n_;
    t.reflect = true;
    return {t};
}

SGF_REGISTER(BoundaryModel, SymmetryPlane, "symmetryPlane", "a symmetry plane: mirror images of the soil")

} // namespace sgf
