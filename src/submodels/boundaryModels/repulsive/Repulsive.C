#include "submodels/boundaryModels/repulsive/Repulsive.H"

namespace sgf {

Repulsive::Repulsive(const Dictionary& d, const std::string& name, double dx) : BoundaryModel(d, name) {
    std::vector<std::string> allowed{"type", "D", "r0", "p1", "p2", "removeAt"};
    for (const auto& k : WallMotion::keywords()) allowed.push_back(k);
    d.checkKeywords(allowed);
    readMotion(d);
    D_ = d.get<double>("D");
    r0_ = d.getOrDefault<double>("r0", dx);
    p1_ = d.getOrDefault<int>("p1", 12);
    p2_ = d.getOrDefault<int>("p2", 4);
    if (!(D_ > 0)) d.error("D", "D must be positive");
    if (!(r0_ > 0)) d.error("r0", "r0 must be positive");
    if (p1_ <= p2_) d.error("p1", "p1 must exceed p2");
}

bool Repulsive::pushes(const ContactCentre& a, const WallParticles& w, const int* j, const double* r2, int n,
                       Vec3* out) const {
    for (int k = 0; k < n; ++k) out[k] = force(a.x - w.x[j[k]], std::sqrt(r2[k]), D_, r0_, p1_, p2_);
    return true;
}

SGF_REGISTER(BoundaryModel, Repulsive, "repulsive",
             "repulsive wall particles, Lennard-Jones-type force (Monaghan 1994)")

} // namespace sgf
