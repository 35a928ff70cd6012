#include "submodels/kernels/cubicSpline/CubicSpline.H"

namespace sgf {

CubicSpline::CubicSpline(const Dictionary& d, int dim, double h) : KernelBase(dim, h) {
    d.checkKeywords({"type"});
    norm_ = dim == 2 ? 10.0 / (7.0 * M_PI * h * h) : 1.0 / (M_PI * h * h * h);
}

SGF_REGISTER(Kernel, CubicSpline, "cubicSpline", "cubic B-spline kernel, support 2h (Monaghan & Lattanzio 1985)")

} // namespace sgf
