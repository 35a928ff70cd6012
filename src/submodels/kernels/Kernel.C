#include "submodels/kernels/Kernel.H"

namespace sgf {

std::unique_ptr<Kernel> Kernel::New(const Dictionary& d, int dim, double h) {
    return Registry::lookup(d, "kernel")(d, dim, h);
}

} // namespace sgf
