#pragma once
/*---------------------------------------------------------------------------*\
Description
    Artificial stress (Monaghan 2000; Gray, Monaghan & Swift 2001; docs/theory.md
    Eq. 2.8-2.10; the study's Eq. 3-10 is illegible: we follow Gray et al.).
    The momentum equation gains
        dv_i/dt += sum_j m_j f_ij^n (R_i + R_j) . grad_i W_ij,
        f_ij = W(r_ij) / W(dx),
    where R_i is built in the principal axes of sigma_i (Eigen's self-adjoint
    3x3 solver): for each principal stress s_a > 0 (tension)
        R'_aa = -epsilon s_a / rho_i^2,   else 0,
    and rotated back. A particle whose stress has no tensile principal value
    (checked first by a Gershgorin bound, without the eigen-solver) has R = 0,
    and an evaluation in which no particle is in tension runs the pair loop
    without the term: a scene without tension pays nothing for it. (This is
    the pair-stress hook of TensileInstability.H, with w = f^n.)

    removeMeanField: on a regular lattice the term does not vanish for a
    smooth R field: it acts as an extra stress c R, with c the f^n-weighted
    share of the kernel's moment, c_i = sum_j V_j f_ij^n r_ij^2 F_ij /
    sum_j V_j r_ij^2 F_ij (F = W'/r; 0.5 for the cubic spline at h =
    1.2 dx), and so softens the material in tension: a cantilever plate swings
    4 % slow with epsilon 0.3 (tutorials/cantileverBeam). With removeMeanField
    the pair weight is f_ij^n - (c_i + c_j)/2, which removes that part to
    first order for a smooth field and keeps the steep rise of f^n that pushes
    a closing pair apart. (This is a correction of this suite, not of the
    study; the c_i take a pass over the neighbours of their own, the one of
    `kernelGradientCorrection full`, CorrectionMatrix.H.)

Usage
    tensileInstability { type artificialStress; epsilon 0.3; n 4; removeMeanField yes; }

    | keyword         | meaning                                      | default |
    | epsilon         | strength of the repulsion (Gray: 0.2-0.3)    | 0.3     |
    | n               | exponent of f_ij = W(r)/W(dx) (study: 4)     | 4       |
    | removeMeanField | subtract the lattice's mean f^n (see above)  | no      |
\*---------------------------------------------------------------------------*/
#include "core/primitives/Vec3.H"
#include "submodels/tensileInstability/TensileInstability.H"

namespace sgf {

class ArtificialStress : public TensileInstability {
public:
    explicit ArtificialStress(const Dictionary& d);
    std::string describe() const override;
    /// f^n = (W(r)/W(dx))^n, tabulated against r^2.
    void setup(const Kernel& kernel, double dx) override;
    const KernelTable* pairStressWeight() const override { return &weight_; }
    bool particleStress(const SymmTensor& sigma, double rho, SymmTensor& R) const override {
        return tensor(sigma, rho, epsilon_, R);
    }
    bool removesMeanWeight() const override { return removeMeanField_; }
    double epsilon() const { return epsilon_; }

    /// R for a stress sigma at density rho; false (and R = 0) when no principal stress is tensile.
    static bool tensor(const SymmTensor& sigma, double rho, double epsilon, SymmTensor& R);

private:
    double epsilon_ = 0.3, n_ = 4;
    bool removeMeanField_ = false;
    KernelTable weight_;
};

} // namespace sgf
