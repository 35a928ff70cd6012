#pragma once
/*---------------------------------------------------------------------------*\
Description
    Smoothing-kernel family. W(r, h) with compact support kappa*h. The pair
    loop (sph/MomentumSums.H) reads F = (dW/dr)/r from a table in r^2
    (table(): no square root per pair), so grad_i W_ij = F (x_i - x_j).

Usage (constant/cloudProperties)
    kernel { type cubicSpline; }      // or wendlandC2
    smoothingLengthRatio 1.2;         // h = ratio * particleSpacing

    | keyword | meaning                            | default |
    | type    | cubicSpline, wendlandC2            | -       |
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "core/selection/Registry.H"

#include <memory>
#include <functional>
#include <vector>

namespace sgf {

/// F(r^2) = (dW/dr)/r tabulated uniformly in r^2 on [0, cutoff^2] with linear interpolation:
/// the interaction loop gets the kernel gradient without a square root, a division or a call
/// into the model. Error (tested): < 1e-5 of max|F| for q >= 0.3; near q = 0 F is linear in q =
/// sqrt(r^2), so the first intervals are worse (< 5e-4 at q = 0.05: particles 0.06 dx apart).
struct KernelTable {
    double rc2 = 0, invDr2 = 0;
    std::vector<double> F;
    double operator()(double r2) const {
        const double s = r2 * invDr2;
        const int b = static_cast<int>(s);
        const double t = s - b;
        return F[b] + t * (F[b + 1] - F[b]);
    }
};

class Kernel {
public:
    using Registry = sgf::Registry<Kernel, const Dictionary&, int, double>;
    /// Build from a `kernel { type ...; }` dictionary, dimension and smoothing length h.
    static std::unique_ptr<Kernel> New(const Dictionary& d, int dim, double h);

    Kernel(int dim, double h) : dim_(dim), h_(h) {}
    virtual ~Kernel() = default;

    int dim() const { return dim_; }
    double h() const { return h_; }
    /// Support radius kappa*h.
    double cutoff() const { return support() * h_; }
    virtual double support() const = 0; ///< kappa (2 for both kernels here)
    virtual double W(double r) const = 0;
    virtual double dWdr(double r) const = 0;
    /// The gradient factor table (built on first use).
    const KernelTable& table() const;
    /// W against r^2, for the terms that need the kernel value (built on first use).
    const KernelTable& valueTable() const;
    static constexpr int kTableSize = 8192; ///< samples in r^2
    /// g(r) tabulated against r^2 on [0, cutoff^2], zero at the cut-off.
    KernelTable tabulate(const std::function<double(double r)>& g) const;

protected:
    int dim_;
    double h_;

private:
    mutable KernelTable table_, valueTable_;
};

/// Shared implementation; Derived provides inline w(q) and dwdq(q) (unnormalised) and norm().
template <class Derived> class KernelBase : public Kernel {
public:
    using Kernel::Kernel;
    double W(double r) const override { return self().norm() * self().w(r / h_); }
    double dWdr(double r) const override { return self().norm() / h_ * self().dwdq(r / h_); }

private:
    const Derived& self() const { return static_cast<const Derived&>(*this); }
};

} // namespace sgf
