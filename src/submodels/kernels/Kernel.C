#include "submodels/kernels/Kernel.H"

#include <algorithm>
#include <cmath>

namespace sgf {

std::unique_ptr<Kernel> Kernel::New(const Dictionary& d, int dim, double h) {
    return Registry::lookup(d, "kernel")(d, dim, h);
}

const KernelTable& Kernel::table() const {
    if (table_.F.empty()) {
        const int n = 8192;
        const double rc = cutoff();
        table_.rc2 = rc * rc;
        table_.invDr2 = n / table_.rc2;
        table_.F.resize(n + 2, 0.0);
        for (int k = 0; k <= n; ++k) {
            const double r = std::sqrt(std::max(k, 1) * table_.rc2 / n) * (k == 0 ? 1e-3 : 1.0);
            table_.F[k] = dWdr(r) / r;
        }
        table_.F[n] = 0.0; // exactly zero at the cut-off
    }
    return table_;
}

KernelTable Kernel::tabulate(const std::function<double(double r)>& g) const {
    const int n = 8192;
    const double rc = cutoff();
    KernelTable t;
    t.rc2 = rc * rc;
    t.invDr2 = n / t.rc2;
    t.F.resize(n + 2, 0.0);
    for (int k = 0; k < n; ++k) t.F[k] = g(std::sqrt(k * t.rc2 / n));
    return t;
}

const KernelTable& Kernel::valueTable() const {
    if (valueTable_.F.empty()) valueTable_ = tabulate([this](double r) { return W(r); });
    return valueTable_;
}

} // namespace sgf
