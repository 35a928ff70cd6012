#include "submodels/boundaryModels/quiet/Quiet.H"
#include "core/primitives/FormatNumber.H"

#include <cmath>

namespace sgf {

SGF_REGISTER(BoundaryModel, Quiet, "quiet",
             "Lysmer-Kuhlemeyer quiet boundary: normal and shear dashpots on the soil's outermost rows")

Quiet::Quiet(const Dictionary& d, const std::string& name, double dx) : BoundaryModel(d, name) {
    std::vector<std::string> keys = {"type", "point", "normal", "cp", "cs", "layers", "incoming", "freeField"};
    for (const auto& k : WallMotion::keywords()) keys.push_back(k);
    d.checkKeywords(keys);
    p_ = d.get<Vec3>("point");
    n_ = unitNormal(d);
    cp_ = d.getOrDefault<double>("cp", 0.0);
    cs_ = d.getOrDefault<double>("cs", 0.0);
    if (d.found("cp") && !(cp_ > 0)) d.error("cp", "expected a P-wave speed > 0 [m/s]");
    if (d.found("cs") && !(cs_ > 0)) d.error("cs", "expected an S-wave speed > 0 [m/s]");
    if (d.found("cp") != d.found("cs")) d.error(d.found("cp") ? "cp" : "cs", "give both cp and cs, or neither");
    const int layers = d.getOrDefault<int>("layers", 1);
    if (layers < 1) d.error("layers", "expected 1 or more rows of particles");
    layerWidth_ = layers * dx;
    reach_ = layerWidth_; // lattice rows sit at (k + 1/2) dx from the plane: `layers` of them
    if (d.found("incoming")) incoming_ = std::make_shared<const RecordMotion>(d.subDict("incoming"));
    readMotion(d);
    if (motion_.rotates()) d.error("rotation", "a quiet boundary's frame translates only (motion or velocity)");
    moving_ = motion_.timeDependent() || mag(motion_.velocity()) > 0;
    if (d.found("freeField")) readFreeField(d.subDict("freeField"));
}

void Quiet::readFreeField(const Dictionary& f) {
    f.checkKeywords({"gravity", "K0", "surface"});
    const Vec3 g = f.get<Vec3>("gravity");
    if (!(mag(g) > 0)) f.error("gravity", "expected a nonzero gravity vector [m/s^2], e.g. gravity $:gravity;");
    K0_ = f.get<double>("K0");
    if (!(K0_ >= 0)) f.error("K0", "expected K0 >= 0 (the free field's sigma_h / sigma_v)");
    surface_ = f.get<double>("surface");
    g_ = mag(g);
    up_ = (-1.0 / g_) * g;
    freeField_ = true;
}

Vec3 Quiet::dashpots(const SoilParticle& s, const Vec3& u) const {
    const double cp = cp_ > 0 ? cp_ : s.cp, cs = cs_ > 0 ? cs_ : s.cs;
    const double un = dot(u, n_);
    return (-1.0 / layerWidth_) * ((cp * un) * n_ + cs * (u - un * n_));
}

Vec3 Quiet::freeFieldAcceleration(const SoilParticle& s) const {
    if (!freeField_) return {};
    const double depth = surface_ - dot(s.x0, up_);
    if (!(depth > 0)) return {};
    const double nu = dot(n_, up_);
    return (g_ * depth / layerWidth_) * (K0_ * (n_ - nu * up_) + nu * up_);
}

Vec3 Quiet::soilAcceleration(const SoilParticle& s, double t) const {
    return dashpots(s, s.v - frameVelocity(t) - incoming2(t)) + freeFieldAcceleration(s);
}

double Quiet::soilInputPower(const SoilParticle& s, double t) const {
    const Vec3 vw = frameVelocity(t), u = s.v - vw, v2 = incoming2(t);
    return dot(freeFieldAcceleration(s), s.v) - dot(dashpots(s, v2), u) + dot(dashpots(s, u - v2), vw);
}

double Quiet::incomingSpeed() const {
    double u = incoming_ ? 2 * incoming_->peakVelocity() : 0.0;
    if (const RecordMotion* r = motion_.record()) u += r->peakVelocity();
    return u;
}

std::vector<std::string> Quiet::notes() const {
    std::vector<std::string> n;
    n.push_back("quiet boundary " + name_ + ": dashpots on the soil within " + formatNumber(reach_, 4) +
                " m of the plane, " +
                (cp_ > 0 ? "cp " + formatNumber(cp_, 5) + " m/s, cs " + formatNumber(cs_, 5) + " m/s"
                         : std::string("cp and cs from each particle's material")));
    if (incoming_) n.push_back("quiet boundary " + name_ + " carries an incoming wave: " + incoming_->describe());
    if (moving_)
        n.push_back("quiet boundary " + name_ + " moves (" +
                    (motion_.record() ? motion_.record()->describe() : std::string("a prescribed velocity")) +
                    "): its dashpots act on the velocity relative to it; it loads the soil by start position");
    if (freeField_)
        n.push_back("quiet boundary " + name_ + " carries the static free field: K0 " + formatNumber(K0_, 4) +
                    ", surface " + formatNumber(surface_, 5) + " m");
    return n;
}

void Quiet::checkSoil(const std::vector<Vec3>& x, std::size_t nSoil, double, const Dictionary& d) const {
    std::size_t inside = 0, outside = 0;
    for (std::size_t i = 0; i < nSoil; ++i) {
        const double s = soilDistance(x[i]);
        inside += s >= 0 && s < reach_;
        outside += s < 0;
    }
    if (outside > 0)
        d.error("point",
                std::to_string(outside) +
                    " soil particles lie behind the quiet boundary's plane; its "
                    "normal points into the soil");
    if (inside == 0)
        d.error("point",
                "no soil particle within " + formatNumber(reach_, 4) +
                    " m of the plane: the quiet boundary would load nothing (check point and normal)");
}

} // namespace sgf
