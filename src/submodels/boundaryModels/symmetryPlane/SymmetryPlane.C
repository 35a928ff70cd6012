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

SymmTensor SymmetryPlane::reflectTensor(const SymmTensor& s) const {
    double R[3][3];
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) R[a][b] = (a == b ? 1.0 : 0.0) - 2.0 * n_[a] * n_[b];
    double out[3][3] = {};
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            double sum = 0;
            for (int k = 0; k < 3; ++k)
                for (int l = 0; l < 3; ++l) sum += R[a][k] * s(k, l) * R[l][b];
            out[a][b] = sum;
        }
    return {out[0][0], out[0][1], out[0][2], out[1][1], out[1][2], out[2][2]};
}

SGF_REGISTER(BoundaryModel, SymmetryPlane, "symmetryPlane")

} // namespace sgf
