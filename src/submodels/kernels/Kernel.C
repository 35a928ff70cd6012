#include "submodels/kernels/Kernel.H"

#include <algorithm>
#include <cmath>

namespace sgf {

SGF_REGISTER_FAMILY(Kernel, "kernel", "cloudProperties kernel { type ...; }", 10);

std::unique_ptr<Kernel> Kernel::New(const Dictionary& d, int dim, double h) {
    return Registry::lookup(d, "kernel")(d, dim, h);
}

const KernelTable& Kernel::table() const {
    if (table_.F.empty()) {
        // F(r) = (dW/dr)/r; at r = 0 its limit, taken at a thousandth of the first sample
        const double r0 = 1e-3 * std::sqrt(cutoff() * cutoff() / kTableSize);
        table_ = tabulate([&](double r) {
            r = r > 0 ? r : r0;
            return dWdr(r) / r;
        });
    }
    return table_;
}

KernelTable Kernel::tabulate(const std::function<double(double r)>& g) const {
    const int n = kTableSize;
    const double rc = cutoff();
    KernelTable t;
    t.rc2 = rc * rc;
    t.invDr2 = n / t.rc2;
    t.F.resize(n + 2, 0.0);
    for (int k = 0; k < n; ++k) t.F[k] = g(std::sqrt(k * t.rc2 / n));
    // F[n] stays 0: exactly zero at the cut-off
    return t;
}

const KernelTable& Kernel::valueTable() const {
    if (valueTable_.F.empty()) valueTable_ = tabulate([this](double r) { return W(r); });
    return valueTable_;
}

} // namespace sgf
