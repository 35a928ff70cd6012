#include "submodels/kernels/wendlandC2/WendlandC2.H"

#include <cmath>

namespace sgf {

WendlandC2::WendlandC2(const Dictionary& d, int dim, double h) : KernelBase(dim, h) {
    d.checkKeywords({"type"});
    norm_ = dim == 2 ? 7.0 / (4.0 * M_PI * h * h) : 21.0 / (16.0 * M_PI * h * h * h);
}

SGF_REGISTER(Kernel, WendlandC2, "wendlandC2", "Wendland C2 kernel, support 2h (Wendland 1995)")

} // namespace sgf
