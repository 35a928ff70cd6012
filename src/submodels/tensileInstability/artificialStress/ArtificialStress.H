#pragma once
/*---------------------------------------------------------------------------*\
Description
    Artificial stress (Monaghan 2000; Gray, Monaghan & Swift 2001; theory.md
    §1, the study's Eq. 3-10 [reconstructed]). The momentum equation gains
        dv_i/dt += sum_j m_j f_ij^n (R_i + R_j) . grad_i W_ij,
        f_ij = W(r_ij) / W(dx),
    where R_i is built in the principal axes of sigma_i (Eigen's self-adjoint
    3x3 solver): for each principal stress s_a > 0 (tension)
        R'_aa = -epsilon s_a / rho_i^2,   else 0,
    and rotated back. A particle whose stress has no tensile principal value
    (checked first by a Gershgorin bound, without the eigen-solver) has R = 0,
    and an evaluation in which no particle is in tension runs the pair loop
    without the term: a scene without tension pays nothing for it.

Usage
    tensileInstability { type artificialStress; epsilon 0.3; n 4; }

    | keyword | meaning                                    | default |
    | epsilon | strength of the repulsion (Gray: 0.2-0.3)  | 0.3     |
    | n       | exponent of f_ij = W(r)/W(dx) (study: 4)   | 4       |
\*---------------------------------------------------------------------------*/
#include "core/primitives/Vec3.H"
#include "submodels/tensileInstability/TensileInstability.H"

namespace sgf {

class ArtificialStress : public TensileInstability {
public:
    explicit ArtificialStress(const Dictionary& d);
    Kind kind() const override { return Kind::artificialStress; }
    std::string describe() const override;
    double epsilon() const { return epsilon_; }
    double exponent() const { return n_; }

    /// R for a stress sigma at density rho; false (and R = 0) when no principal stress is tensile.
    static bool tensor(const SymmTensor& sigma, double rho, double epsilon, SymmTensor& R);

private:
    double epsilon_ = 0.3, n_ = 4;
};

} // namespace sgf
