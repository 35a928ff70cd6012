// Artificial stress (Monaghan 2000); see ArtificialStress.H for the formula and Usage.
#include "submodels/tensileInstability/artificialStress/ArtificialStress.H"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace sgf {

ArtificialStress::ArtificialStress(const Dictionary& d) {
    d.checkKeywords({"type", "epsilon", "n", "removeMeanField"});
    epsilon_ = d.getOrDefault<double>("epsilon", 0.3);
    n_ = d.getOrDefault<double>("n", 4.0);
    removeMeanField_ = d.getOrDefault<bool>("removeMeanField", false);
    if (!(epsilon_ > 0 && epsilon_ <= 1)) d.error("epsilon", "expected a coefficient in (0, 1] (Gray et al.: 0.2-0.3)");
    if (!(n_ >= 1 && n_ <= 16)) d.error("n", "expected an exponent in [1, 16] (Monaghan 2000: 4)");
}

std::string ArtificialStress::describe() const {
    std::ostringstream s;
    s << "artificialStress (epsilon " << epsilon_ << ", n " << n_ << (removeMeanField_ ? ", mean field removed" : "")
      << ")";
    return s.str();
}

void ArtificialStress::setup(const Kernel& kernel, double dx) {
    const double Wdx = kernel.W(dx), n = n_;
    weight_ = kernel.tabulate([&](double r) { return std::pow(kernel.W(r) / Wdx, n); });
}

bool ArtificialStress::tensor(const SymmTensor& s, double rho, double epsilon, SymmTensor& R) {
    R = SymmTensor{};
    // Gershgorin: every eigenvalue is below max_i (s_ii + sum_j!=i |s_ij|)
    const double bound = std::max({s.xx + std::abs(s.xy) + std::abs(s.xz), s.yy + std::abs(s.xy) + std::abs(s.yz),
                                   s.zz + std::abs(s.xz) + std::abs(s.yz)});
    if (!(bound > 0)) return false;
    Eigen::Matrix3d m;
    m << s.xx, s.xy, s.xz, s.xy, s.yy, s.yz, s.xz, s.yz, s.zz;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(m);
    const Eigen::Vector3d& ev = es.eigenvalues();
    const Eigen::Matrix3d& Q = es.eigenvectors();
    Eigen::Vector3d r;
    bool any = false;
    for (int a = 0; a < 3; ++a) {
        r[a] = ev[a] > 0 ? -epsilon * ev[a] / (rho * rho) : 0.0;
        any = any || ev[a] > 0;
    }
    if (!any) return false;
    const Eigen::Matrix3d Rm = Q * r.asDiagonal() * Q.transpose();
    R = {Rm(0, 0), Rm(0, 1), Rm(0, 2), Rm(1, 1), Rm(1, 2), Rm(2, 2)};
    return true;
}

SGF_REGISTER(TensileInstability, ArtificialStress, "artificialStress",
             "artificial stress against the tensile instability (Monaghan 2000; Gray et al. 2001)")

} // namespace sgf
