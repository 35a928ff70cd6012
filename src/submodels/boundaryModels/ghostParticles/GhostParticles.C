#include "submodels/boundaryModels/ghostParticles/GhostParticles.H"

#include <sstream>
#include <string>

namespace sgf {

GhostParticles::GhostParticles(const Dictionary& d, const std::string& name, double) : BoundaryModel(d, name) {
    std::vector<std::string> allowed{"type", "slip", "betaMax", "gradientVelocity", "removeAt"};
    for (const auto& k : WallMotion::keywords()) allowed.push_back(k);
    d.checkKeywords(allowed);
    readMotion(d);
    noSlip_ = d.getWordOrDefault("slip", {"noSlip", "freeSlip"}, "noSlip") == "noSlip";
    betaMax_ = d.getOrDefault<double>("betaMax", 1.5);
    if (betaMax_ < 1.0) d.error("betaMax", "betaMax must be >= 1");
    mirrorGradient_ = d.getWordOrDefault("gradientVelocity", {"mirror", "extrapolated"}, "mirror") == "mirror";
}

std::vector<std::string> GhostParticles::notes() const {
    if (mirrorGradient_ || !noSlip_ || betaMax_ >= 1.5) return {};
    std::ostringstream b;
    b << betaMax_;
    return {"Warning: wall '" + name() + "': noSlip ghosts with betaMax " + b.str() +
            " (< 1.5) and gradientVelocity extrapolated let an elastic solid at rest grow noise from round-off;"
            " use gradientVelocity mirror (the default) or betaMax 1.5 or more (GhostParticles.H,"
            " tests/regression/ghostWallStability.sh)"};
}

void GhostParticles::checkParticles(bool planar, const Dictionary& d) {
    planar_ = planar;
    if (!planar && (!noSlip_ || betaMax_ != 1.0))
        d.error("slip",
                "wall '" + name() +
                    "' was made from a region "
                    "(it has no wall plane): use 'slip noSlip; betaMax 1;' (its ghosts take the wall's velocity)");
}

bool GhostParticles::partners(const ContactCentre& a, const WallParticles& w, const int* j, int n,
                              WallPartner* out) const {
    // docs/theory.md Eq. 8.1, 8.2 (the study's Eq. 3-60, 3-61)
    for (int k = 0; k < n; ++k) {
        const long jj = j[k];
        const Vec3 r = a.x - w.x[jj];
        const Vec3& nw = w.normal[jj - w.begin];
        const double dB = w.distance[jj - w.begin];
        const double dA = r.x * nw.x + r.y * nw.y + r.z * nw.z - dB;
        WallPartner& p = out[k];
        // the wall particle's own velocity: the wall's, or omega x r on a rotating one
        p.vViscous = ghostVelocity(a.v, w.v[jj], nw, dA, dB, betaMax_, noSlip_, w.dMin);
        p.v = mirrorGradient_ ? mirrorVelocity(a.v, w.v[jj], nw, noSlip_) : p.vViscous;
        p.rho = a.rho;
        p.c = a.c;
        p.vol = w.m[jj] / a.rho;
        if (!a.needStress) continue;
        p.P = noSlip_ ? a.P : mirror(a.P, nw);
        if (a.R) p.R = noSlip_ ? *a.R : mirror(*a.R, nw);
        if (a.Binv) p.Binv = noSlip_ ? *a.Binv : mirror(*a.Binv, nw);
    }
    return true;
}

SGF_REGISTER(BoundaryModel, GhostParticles, "ghostParticles",
             "wall particles as ghosts: no-slip or free-slip, Zhu's beta, moving and rotating walls")

} // namespace sgf
