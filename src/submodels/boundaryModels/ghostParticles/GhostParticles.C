#include "submodels/boundaryModels/ghostParticles/GhostParticles.H"

namespace sgf {

GhostParticles::GhostParticles(const Dictionary& d, const std::string& name, double)
    : BoundaryModel(d, name) {
    d.checkKeywords({"type", "slip", "betaMax", "removeAt", "velocity"});
    velocity_ = d.getOrDefault<Vec3>("velocity", Vec3{});
    noSlip_ = d.getWordOrDefault("slip", {"noSlip", "freeSlip"}, "noSlip") == "noSlip";
    betaMax_ = d.getOrDefault<double>("betaMax", 1.5);
    if (betaMax_ < 1.0) d.error("betaMax", "betaMax must be >= 1");
}

SGF_REGISTER(BoundaryModel, GhostParticles, "ghostParticles")

} // namespace sgf
