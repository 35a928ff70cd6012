#pragma once
/*---------------------------------------------------------------------------*\
Description
    Smoothing-kernel family. W(r, h) with compact support kappa*h; the hot
    call evaluatePairs() turns the Verlet candidates into this step's active
    pairs with F = (dW/dr)/r (so grad_i W_ij = F (x_i - x_j)), looping inside
    the model with the dimension fixed at compile time.

Usage (constant/cloudProperties)
    kernel { type cubicSpline; }      // or wendlandC2
    smoothingLengthRatio 1.2;         // h = ratio * particleSpacing

    | keyword | meaning                            | default |
    | type    | cubicSpline, wendlandC2            | -       |
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "core/selection/Registry.H"
#include "particles/NeighbourList.H"

#include <memory>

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
    /// Fill pairs from the candidates of nl at positions x (loop inside, parallel).
    virtual void evaluatePairs(const NeighbourList& nl, const std::vector<Vec3>& x,
                               PairList& pairs) const = 0;
    /// The gradient factor table (built on first use).
    const KernelTable& table() const;

protected:
    int dim_;
    double h_;

private:
    mutable KernelTable table_;
};

/// Shared pair loop; Derived provides inline w(q) and dwdq(q) (unnormalised) and norm().
template <class Derived>
class KernelBase : public Kernel {
public:
    using Kernel::Kernel;
    double W(double r) const override { return self().norm() * self().w(r / h_); }
    double dWdr(double r) const override { return self().norm() / h_ * self().dwdq(r / h_); }
    void evaluatePairs(const NeighbourList& nl, const std::vector<Vec3>& x,
                       PairList& pairs) const override {
        if (dim_ == 2) loop<2>(nl, x, pairs); else loop<3>(nl, x, pairs);
    }

private:
    const Derived& self() const { return static_cast<const Derived&>(*this); }
    template <int D>
    void loop(const NeighbourList& nl, const std::vector<Vec3>& x, PairList& pairs) const {
        const long n = static_cast<long>(nl.nCentres());
        const auto& off = nl.offsets();
        const auto& cand = nl.candidates();
        pairs.nActive.resize(n);
        pairs.j.resize(cand.size());
        pairs.F.resize(cand.size());
        if (pairs.wantW) pairs.W.resize(cand.size());
        const double rc = cutoff(), rc2 = rc * rc, invH = 1.0 / h_;
        const double normF = self().norm() * invH * invH; // (dW/dr)/r = norm/h^2 * dwdq(q)/q
        const double normW = self().norm();
        const bool wantW = pairs.wantW;
#pragma omp parallel for schedule(static)
        for (long i = 0; i < n; ++i) {
            const Vec3 xi = x[i];
            int na = 0;
            const std::size_t b = off[i];
            for (std::size_t k = b; k < off[i + 1]; ++k) {
                const int j = cand[k];
                const double dx = xi.x - x[j].x, dy = xi.y - x[j].y;
                double r2 = dx * dx + dy * dy;
                if (D == 3) { const double dz = xi.z - x[j].z; r2 += dz * dz; }
                if (r2 >= rc2 || r2 == 0.0) continue;
                const double q = std::sqrt(r2) * invH;
                pairs.j[b + na] = j;
                pairs.F[b + na] = normF * self().dwdq(q) / q;
                if (wantW) pairs.W[b + na] = normW * self().w(q);
                ++na;
            }
            pairs.nActive[i] = na;
        }
    }
};

} // namespace sgf
