#include "cloud/SphCloud.H"
#include "submodels/boundaryModels/ghostParticles/GhostParticles.H"
#include "submodels/boundaryModels/repulsive/Repulsive.H"
#include "submodels/boundaryModels/periodic/Periodic.H"
#include "submodels/boundaryModels/symmetryPlane/SymmetryPlane.H"
#include "submodels/tensileInstability/artificialStress/ArtificialStress.H"
#include "submodels/tensileInstability/conservativeSmoothing/ConservativeSmoothing.H"

#include <algorithm>
#include <omp.h>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace sgf {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// r rotated by |w| dt about the direction of w (Rodrigues).
Vec3 rotate(const Vec3& r, const Vec3& w, double dt) {
    const double wm = mag(w);
    if (!(wm > 0)) return r;
    const Vec3 k = (1.0 / wm) * w;
    const double th = wm * dt, c = std::cos(th), s = std::sin(th);
    return c * r + s * cross(k, r) + ((1 - c) * dot(k, r)) * k;
}
double now() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}
struct Stopwatch {
    explicit Stopwatch(double& a) : acc(a), t0(now()) {}
    double& acc;
    double t0;
    ~Stopwatch() { acc += now() - t0; }
};
template <class T> const std::vector<T>& require(const std::vector<T>* p, std::size_t n, const std::string& what) {
    if (!p) throw InputError("cloud field '" + what + "' is missing");
    if (p->size() != n)
        throw InputError("cloud field '" + what + "' has " + std::to_string(p->size()) + " values, expected " +
                         std::to_string(n));
    return *p;
}
} // namespace

SphCloud::SphCloud(const std::string& name, const Dictionary& props, const CloudGeometry& geom, const CloudData& soil,
                   const CloudData* walls)
    : name_(name), geom_(geom) {
    props.checkKeywordsAllowingVariables(
        {"FoamFile", "kernel", "smoothingLengthRatio", "integrator", "artificialViscosity", "gravity", "neighbourSkin",
         "forceCourant", "materials", "boundaries", "tensileInstability", "kernelGradientCorrection", "surfaceLoads"});
    if (geom_.dim != 2 && geom_.dim != 3) throw InputError("dimension must be 2 or 3");
    if (!(geom_.spacing > 0)) throw InputError("particle spacing must be positive");
    const double ratio = props.getOrDefault<double>("smoothingLengthRatio", 1.2);
    if (!(ratio >= 0.8 && ratio <= 3.0)) props.error("smoothingLengthRatio", "expected a ratio h/dx in [0.8, 3]");
    h_ = ratio * geom_.spacing;
    kernel_ = Kernel::New(props.subDict("kernel"), geom_.dim, h_);
    integrator_ = Integrator::New(props.subDict("integrator"));
    viscosity_ = ArtificialViscosity::New(props.subDict("artificialViscosity"));
    if (props.found("tensileInstability")) {
        tensile_ = TensileInstability::New(props.subDict("tensileInstability"));
    } else {
        Dictionary none;
        none.set("type", "none");
        tensile_ = TensileInstability::New(none);
    }
    if (auto* as = dynamic_cast<const ArtificialStress*>(tensile_.get())) {
        const double Wdx = kernel_->W(geom_.spacing), n = as->exponent();
        artificialStressF_ = kernel_->tabulate([&](double r) { return std::pow(kernel_->W(r) / Wdx, n); });
    }
    if (!props.found("gravity")) // required: a deleted one would mean no gravity without a word
        props.error("",
                    "keyword 'gravity' is missing: give the gravity vector [m/s^2], e.g. gravity (0 -9.81 0); "
                    "or gravity (0 0 0); for none");
    gravity_ = props.get<Vec3>("gravity");
    if (auto* as = dynamic_cast<const ArtificialStress*>(tensile_.get())) asMeanField_ = as->removeMeanField();
    {
        // no | yes (the velocity gradient) | full (also the momentum equation); yes/no as a bool
        const std::string k = props.getWordOrDefault("kernelGradientCorrection",
                                                     {"no", "yes", "full", "off", "on", "false", "true"}, "no");
        kernelCorrection_ = k == "full" ? 2 : (k == "yes" || k == "on" || k == "true") ? 1 : 0;
    }
    skin_ = props.getOrDefault<double>("neighbourSkin", 0.25) * kernel_->cutoff();
    if (skin_ < 0) props.error("neighbourSkin", "skin must be >= 0");
    forceCourant_ = props.getOrDefault<double>("forceCourant", 0.25);

    // soil particles
    const std::size_t n = soil.size();
    f_.nSoil = n;
    f_.resize(n);
    f_.x = soil.positions;
    f_.m = require(soil.findScalar("mass"), n, "mass");
    f_.rho = require(soil.findScalar("rho"), n, "rho");
    const auto& mat = require(soil.findLabel("material"), n, "material");
    const auto& ids = require(soil.findLabel("origId"), n, "origId");
    for (std::size_t i = 0; i < n; ++i) {
        f_.material[i] = static_cast<int>(mat[i]);
        f_.origId[i] = ids[i];
        if (f_.material[i] < 0 || f_.material[i] >= static_cast<int>(geom_.materialNames.size()))
            throw InputError("particle " + std::to_string(i) + " has material index " + std::to_string(mat[i]) +
                             " outside the material list");
    }
    if (auto* U = soil.findVector("U")) f_.v = require(U, n, "U");
    if (auto* s = soil.findSymmTensor("sigma")) f_.sigma = require(s, n, "sigma");
    if (auto* d = soil.findVector("displacement")) {
        require(d, n, "displacement");
        for (std::size_t i = 0; i < n; ++i) f_.x0[i] = f_.x[i] - (*d)[i];
    } else {
        f_.x0 = f_.x;
    }
    // rates of the last evaluation, written with the state: the leap-frog predictor of the
    // first step after a restart needs them to reproduce the uninterrupted run
    {
        auto* a = soil.findVector("dvdt");
        auto* dr = soil.findScalar("drhodt");
        auto* e = soil.findSymmTensor("strainRate");
        auto* w = soil.findVector("spin");
        if (a && dr && e && w) {
            std::copy(require(a, n, "dvdt").begin(), a->end(), f_.dvdt.begin());
            std::copy(require(dr, n, "drhodt").begin(), dr->end(), f_.drhodt.begin());
            std::copy(require(e, n, "strainRate").begin(), e->end(), f_.strainRate.begin());
            std::copy(require(w, n, "spin").begin(), w->end(), f_.spin.begin());
            ratesValid_ = true;
        }
    }
    setupMaterials(props);
    // model state written with the time folder is restored
    for (auto& kv : f_.scalarState)
        if (auto* s = soil.findScalar(kv.first)) kv.second = require(s, n, kv.first);
    for (auto& kv : f_.tensorState)
        if (auto* s = soil.findSymmTensor(kv.first)) kv.second = require(s, n, kv.first);
    setupBoundaries(props, walls);
    if (props.found("surfaceLoads"))
        surfaceLoads_ = SurfaceLoads(props.subDict("surfaceLoads"), f_, geom_.spacing, geom_.dim);
    rebuildMembers();
    rebuildGuard();
}

void SphCloud::rebuildGuard() {
    // ghost walls only: a repulsive wall keeps particles out by its own force
    std::vector<char> skip(walls_.size(), 0);
    for (std::size_t w = 0; w < walls_.size(); ++w)
        skip[w] = wallRemoved_[w] || wallParams_[w].kind != BoundaryKind::ghost || wallParams_[w].rotates ||
            wallParams_[w].planeless; // the guard knows planes only
    guard_.build(f_.x, f_.nSoil, wallNormal_, wallDistance_, f_.material, static_cast<int>(walls_.size()), skip);
    for (std::size_t w = 0; w < walls_.size(); ++w) guard_.setVelocity(static_cast<int>(w), wallParams_[w].velocity);
}

void SphCloud::setupMaterials(const Dictionary& props) {
    const Dictionary& mats = props.subDict("materials");
    for (const auto& name : geom_.materialNames) {
        if (!mats.isDict(name)) mats.error("", "no entry for material '" + name + "' used by the particles");
        Material m;
        m.name = name;
        m.model = ConstitutiveModel::New(mats.subDict(name), geom_.dim);
        m.model->addState(f_);
        soundSpeed_.push_back(m.model->waveSpeed(m.model->rho0()));
        materials_.push_back(std::move(m));
    }
    f_.addScalar("epsilonP"); // written for every material (zero where elastic)
}

void SphCloud::setupBoundaries(const Dictionary& props, const CloudData* walls) {
    const Dictionary empty;
    const Dictionary* bd = props.findDict("boundaries");
    const Dictionary& b = bd ? *bd : empty;
    // walls with particles, by id
    for (const auto& wname : geom_.wallNames) {
        if (!b.isDict(wname)) b.error("", "no boundary model for wall '" + wname + "' (made by setParticles)");
        auto model = BoundaryModel::New(b.subDict(wname), wname, geom_.spacing);
        if (model->kind() == BoundaryKind::symmetry || model->kind() == BoundaryKind::periodic)
            b.error(wname, "wall '" + wname + "' has particles: use ghostParticles or repulsive");
        WallPairParams p;
        p.kind = model->kind();
        if (auto* g = dynamic_cast<GhostParticles*>(model.get())) {
            p.noSlip = g->noSlip();
            p.betaMax = g->betaMax();
            p.velocity = g->velocity();
            hasGhost_ = true;
            p.rotates = g->rotates();
            p.omega = g->angularVelocityAt(0.0);
            p.origin = g->rotationOrigin();
        } else if (auto* r = dynamic_cast<Repulsive*>(model.get())) {
            p.D = r->D();
            p.r0 = r->r0();
            p.p1 = r->p1();
            p.p2 = r->p2();
            hasRepulsive_ = true;
        }
        wallParams_.push_back(p);
        walls_.push_back(std::move(model));
    }
    wallRemoved_.assign(walls_.size(), 0);
    // planes without particles
    for (const auto& key : b.keys()) {
        if (std::find(geom_.wallNames.begin(), geom_.wallNames.end(), key) != geom_.wallNames.end()) continue;
        if (!b.isDict(key)) b.error(key, "expected a sub-dictionary for boundary '" + key + "'");
        auto model = BoundaryModel::New(b.subDict(key), key, geom_.spacing);
        if (model->kind() != BoundaryKind::symmetry && model->kind() != BoundaryKind::periodic)
            b.error(
                key,
                "boundary '" + key + "' is not a wall made by setParticles (walls: " +
                    [&] {
                        std::string s;
                        for (auto& w : geom_.wallNames) s += w + " ";
                        return s;
                    }() +
                    "); only symmetryPlane and periodic need no particles");
        if (auto* p = dynamic_cast<const Periodic*>(model.get())) {
            const double reach = kernel_->cutoff() + skin_;
            if (p->period() < 2 * reach)
                b.subDict(key).error("period",
                                     "period " + std::to_string(p->period()) +
                                         " m is shorter than twice the kernel reach (2 x " + std::to_string(reach) +
                                         " m): make the box wider");
            // the soil must fill the period: wider, and the wrap puts particles onto others
            double lo = 1e300, hi = -1e300;
            for (std::size_t i = 0; i < f_.nSoil; ++i) {
                const double d = p->distance(f_.x[i]);
                lo = std::min(lo, d);
                hi = std::max(hi, d);
            }
            if (f_.nSoil > 0 && hi - lo > p->period())
                b.subDict(key).error("period",
                                     "the soil spans " + std::to_string(hi - lo) +
                                         " m along the normal, more than the period " + std::to_string(p->period()) +
                                         " m: the faces must enclose it");
            periodic_.push_back(p);
        }
        for (const auto& t : model->imageTransforms()) imageTransforms_.push_back(t);
        imageBoundaries_.push_back(std::move(model));
    }
    // wall particles
    if (walls && walls->size() > 0) {
        const std::size_t nw = walls->size();
        const auto& wid = require(walls->findLabel("wallId"), nw, "wallId");
        const auto& wn = require(walls->findVector("wallNormal"), nw, "wallNormal");
        const auto& wd = require(walls->findScalar("wallDistance"), nw, "wallDistance");
        const auto& wm = require(walls->findScalar("mass"), nw, "mass");
        for (std::size_t k = 0; k < nw; ++k) {
            if (wid[k] < 0 || wid[k] >= static_cast<long>(walls_.size()))
                throw InputError("wall particle " + std::to_string(k) + " has wallId " + std::to_string(wid[k]) +
                                 " outside the wall list");
            const std::size_t i =
                f_.append(walls->positions[k], wm[k], 0.0, static_cast<int>(wid[k]), -1 - static_cast<long>(k));
            const WallPairParams& wp = wallParams_[wid[k]]; // a wall particle moves with its wall
            f_.v[i] = wp.velocity + (wp.rotates ? cross(wp.omega, walls->positions[k] - wp.origin) : Vec3{});
            wallNormal_.push_back(wn[k]);
            wallDistance_.push_back(wd[k]);
        }
        f_.nWall = nw;
        // a wall none of whose particles has a normal (a polygon region) has no plane: its ghosts
        // take the wall's velocity. A few particles without one (on a cylinder's axis) are fine:
        // with distance 0 their ghosts take the wall's velocity, far from the soil
        std::vector<char> hasNormal(walls_.size(), 0), hasParticles(walls_.size(), 0);
        for (std::size_t k = 0; k < nw; ++k) {
            hasParticles[wid[k]] = 1;
            if (mag2(wn[k]) > 0) hasNormal[wid[k]] = 1;
        }
        for (std::size_t w = 0; w < walls_.size(); ++w)
            if (hasParticles[w] && !hasNormal[w]) wallParams_[w].planeless = true;
        for (std::size_t w = 0; w < walls_.size(); ++w) {
            const WallPairParams& p = wallParams_[w];
            if (p.planeless && p.kind == BoundaryKind::ghost && (!p.noSlip || p.betaMax != 1.0))
                b.subDict(geom_.wallNames[w])
                    .error(
                        "slip",
                        "wall '" + geom_.wallNames[w] +
                            "' was made from a region "
                            "(it has no wall plane): use 'slip noSlip; betaMax 1;' (its ghosts take the wall's velocity)");
        }
        if (auto* ids = walls->findLabel("origId"))
            for (std::size_t k = 0; k < nw; ++k) f_.origId[f_.nSoil + k] = (*ids)[k];
    }
}

void SphCloud::rebuildMembers() {
    for (auto& m : materials_) m.members.clear();
    for (std::size_t i = 0; i < f_.nSoil; ++i) materials_[f_.material[i]].members.push_back(static_cast<int>(i));
    // an even split until the first neighbour build balances it by cost
    const long n = static_cast<long>(f_.nSoil);
    const int T = omp_get_max_threads();
    std::vector<long> r(T + 1);
    for (int t = 0; t <= T; ++t) r[t] = n * t / T;
    setRanges(std::move(r));
}

void SphCloud::setRanges(std::vector<long> r) {
    ranges_ = std::move(r);
    // the constitutive ranges start as these and then follow their own measured times
    if (stressRanges_.size() != ranges_.size() || stressRanges_.back() != ranges_.back()) setStressRanges(ranges_);
}

void SphCloud::setStressRanges(std::vector<long> r) {
    stressRanges_ = std::move(r);
    const std::size_t T = stressRanges_.size() - 1;
    for (auto& m : materials_) {
        m.threadMembers.assign(T, {});
        std::size_t t = 0;
        for (int i : m.members) {
            while (t + 1 < T && i >= stressRanges_[t + 1]) ++t;
            m.threadMembers[t].push_back(i);
        }
    }
    stressBusyAtBalance_ = times_.constitutiveThreads;
}

void SphCloud::rebalanceStress() {
    // each thread's measured update time since the last balance, spread evenly over its range,
    // gives a cost density; the new boundaries split that cost evenly (moved half way, so that
    // noise in the times does not make them jump)
    const std::size_t T = stressRanges_.size() - 1;
    if (T < 2 || times_.constitutiveThreads.size() < T) return;
    if (stressBusyAtBalance_.size() < T) {
        stressBusyAtBalance_ = times_.constitutiveThreads;
        return;
    }
    std::vector<double> c(T);
    double total = 0;
    for (std::size_t t = 0; t < T; ++t) {
        c[t] = times_.constitutiveThreads[t] - stressBusyAtBalance_[t];
        if (!(c[t] > 0) || stressRanges_[t + 1] <= stressRanges_[t]) return; // nothing measured yet
        total += c[t];
    }
    if (total < 1e-3) return; // too little to go by
    std::vector<long> r = stressRanges_;
    std::size_t t = 0;
    double below = 0; // cost of the ranges before t
    for (std::size_t k = 1; k < T; ++k) {
        const double target = total * static_cast<double>(k) / static_cast<double>(T);
        while (t + 1 < T && below + c[t] < target) below += c[t++];
        const double frac = (target - below) / c[t];
        const long split =
            stressRanges_[t] + static_cast<long>(frac * static_cast<double>(stressRanges_[t + 1] - stressRanges_[t]));
        r[k] = std::max(r[k - 1], (stressRanges_[k] + split) / 2);
    }
    if (r != stressRanges_)
        setStressRanges(std::move(r));
    else
        stressBusyAtBalance_ = times_.constitutiveThreads;
}

void SphCloud::rebalance(bool measure) {
    const int T = omp_get_max_threads();
    if (costPrefix_.size() != f_.nSoil + 1) return;
    if (measure && ranges_.size() == static_cast<std::size_t>(T) + 1 &&
        busyAtBalance_.size() == times_.interactionThreads.size() &&
        busyAtBalance_.size() >= static_cast<std::size_t>(T) &&
        workAtBalance_.size() == times_.interactionWork.size() &&
        workAtBalance_.size() >= static_cast<std::size_t>(T)) {
        // cost per modelled unit that each thread measured since the last balance (the work it
        // did: its own chunks and those it took over from a slower thread)
        std::vector<double> s(T, 1.0);
        double mean = 0;
        for (int t = 0; t < T; ++t) {
            const double model = times_.interactionWork[t] - workAtBalance_[t];
            const double busy = times_.interactionThreads[t] - busyAtBalance_[t];
            s[t] = model > 0 && busy > 0 ? busy / model : 0.0;
            mean += s[t] / T;
        }
        if (mean > 0)
            for (int t = 0; t < T; ++t) threadScale_[t] = s[t] > 0 ? s[t] / mean : 1.0;
    }
    if (threadScale_.size() != static_cast<std::size_t>(T)) threadScale_.assign(T, 1.0);
    setRanges(splitByCost(costPrefix_, ranges_, threadScale_, T));
    busyAtBalance_ = times_.interactionThreads;
    workAtBalance_ = times_.interactionWork;
    evaluationsSinceBalance_ = 0;
}

template <class Body> void SphCloud::forSoilRanges(Body&& body) {
    const int T = static_cast<int>(ranges_.size()) - 1;
#pragma omp parallel num_threads(T)
    for (int t = omp_get_thread_num(); t < T; t += omp_get_num_threads()) body(t, ranges_[t], ranges_[t + 1]);
}

std::vector<std::string> SphCloud::removeWalls(double time) {
    std::vector<std::string> removed;
    bool due = false; // (asked every step: nothing to allocate while no wall is due)
    for (std::size_t w = 0; w < walls_.size(); ++w)
        due = due || (!wallRemoved_[w] && time + 1e-12 >= walls_[w]->removeAt());
    if (!due) return removed;
    std::vector<char> keep(f_.nSoil + f_.nWall, 1);
    bool any = false;
    for (std::size_t w = 0; w < walls_.size(); ++w) {
        if (wallRemoved_[w] || time + 1e-12 < walls_[w]->removeAt()) continue;
        wallRemoved_[w] = 1;
        removed.push_back(walls_[w]->name());
        for (std::size_t k = 0; k < f_.nWall; ++k)
            if (f_.material[f_.nSoil + k] == static_cast<int>(w)) {
                keep[f_.nSoil + k] = 0;
                any = true;
            }
    }
    if (any) {
        std::vector<Vec3> n2;
        std::vector<double> d2;
        for (std::size_t k = 0; k < f_.nWall; ++k)
            if (keep[f_.nSoil + k]) {
                n2.push_back(wallNormal_[k]);
                d2.push_back(wallDistance_[k]);
            }
        f_.compact(keep);
        wallNormal_ = std::move(n2);
        wallDistance_ = std::move(d2);
        nl_ = NeighbourList(); // force a rebuild
        checks_ = StepChecks{};
        wallsPacked_ = false;
        rebuildGuard();
    }
    return removed;
}

void SphCloud::rebuildImages() {
    // drop the old images, then copy soil (and earlier images) near each plane
    f_.resize(f_.nSoil + f_.nWall);
    const double reach = kernel_->cutoff() + skin_;
    for (std::size_t t = 0; t < imageTransforms_.size(); ++t) {
        const ImageTransform& T = imageTransforms_[t];
        const std::size_t nNow = f_.size();
        for (std::size_t s = 0; s < nNow; ++s) {
            if (s >= f_.nSoil && s < f_.nSoil + f_.nWall) continue; // walls are not copied
            if (!T.selects(f_.x[s], reach)) continue;
            const std::size_t i = f_.append(T.mapPoint(f_.x[s]), f_.m[s], f_.rho[s], f_.material[s], f_.origId[s]);
            f_.imageSource[i] = static_cast<int>(s);
            f_.imagePlane[i] = static_cast<int>(t);
        }
    }
}

void SphCloud::refreshImages() {
    const std::size_t b = f_.nSoil + f_.nWall;
    for (std::size_t i = b; i < f_.size(); ++i) { // in order: images of images follow their sources
        const int s = f_.imageSource[i];
        const ImageTransform& T = imageTransforms_[f_.imagePlane[i]];
        f_.x[i] = T.mapPoint(f_.x[s]);
        f_.v[i] = T.mapVector(f_.v[s]);
        f_.sigma[i] = T.mapTensor(f_.sigma[s]);
        f_.rho[i] = f_.rho[s];
        f_.strainRate[i] = T.mapTensor(f_.strainRate[s]); // the source's last rates (smoothing uses them)
        f_.spin[i] = T.mapSpin(f_.spin[s]);
    }
}

void SphCloud::wrapPeriodic() {
    // back into the periodic box by whole periods; the start position moves along, so the
    // displacement x - x0 stays continuous
    for (const Periodic* p : periodic_)
        for (std::size_t i = 0; i < f_.nSoil; ++i) {
            const Vec3 s = p->wrap(f_.x[i]);
            if (s.x != 0 || s.y != 0 || s.z != 0) f_.x0[i] += s;
        }
}

void SphCloud::ensureNeighbours() {
    Stopwatch sw(times_.neighbour);
    // the check that the last kickStressDrift made as it moved the particles, else a pass of its own
    const bool rebuild = checks_.movedKnown ? checks_.moved : nl_.needsRebuild(f_.x, f_.nSoil + f_.nWall);
    checks_.movedKnown = false;
    if (rebuild) {
        if (!periodic_.empty()) wrapPeriodic();
        rebuildImages();
        nl_.build(f_.x, f_.nSoil, kernel_->cutoff(), skin_, geom_.dim, ranges_);
        costPrefix_ = pairCostPrefix(nl_, static_cast<long>(f_.nSoil), static_cast<long>(f_.nSoil + f_.nWall));
        rebalance(false);
    }
    refreshImages();
}

void SphCloud::computeRatesAhead(double dt) {
    ratesValid_ = true;
    checks_.boundsValid = false; // new rates
    ensureNeighbours();
    // sigma to the evaluation time through the constitutive model, as the step's own update
    // does: a linear extrapolation with the last effective rate is cheaper but leaves the
    // yield surface (a particle just returned to the apex is predicted in tension) and
    // makes a 3-D collapse blow up
    if (dt > 0) predictStress(dt);
    {
        Stopwatch sw(times_.interactions);
        if (geom_.dim == 3)
            packState(pack3_, dt);
        else
            packState(pack2_, dt);
        // (the mean f^n only while the artificial-stress loop runs: some particle in tension)
        if (kernelCorrection_ == 2 || (asMeanField_ && nTensile_ > 0)) correctionPass();
        dispatchInteractions();
        if (!surfaceLoads_.empty()) surfaceLoads_.addTo(f_);
    }
    if (dt > 0) unpredictStress();
    if (++evaluationsSinceBalance_ >= 16) { // follow the measured thread times
        rebalance(true);
        rebalanceStress();
    }
}

template <int D> void SphCloud::packState(std::vector<PackedParticle<D>>& pack, double dt) {
    const long nSoil = static_cast<long>(f_.nSoil), nReal = static_cast<long>(f_.nSoil + f_.nWall);
    pack.resize(f_.size());
    forSoilRanges([&](int t, long b, long e) {
        for (long i = b; i < e; ++i) {
            PackedParticle<D>& p = pack[i];
            const double rho = f_.rho[i] + dt * f_.drhodt[i];
            p.setPos(f_.x[i]);
            p.setVel(f_.v[i] + dt * f_.dvdt[i]);
            p.m = f_.m[i];
            p.rho = rho;
            p.vol = f_.m[i] / rho;
            p.c = soundSpeed_[f_.material[i]];
            p.setP((1.0 / (rho * rho)) * f_.sigma[i]);
        }
        // walls, in even shares (the soil particle supplies the rest); walls at rest keep theirs
        const long nWall = wallsPacked_ ? 0 : nReal - nSoil, T = static_cast<long>(ranges_.size()) - 1;
        for (long i = nSoil + nWall * t / T; i < nSoil + nWall * (t + 1) / T; ++i) {
            PackedParticle<D>& p = pack[i];
            p = PackedParticle<D>{};
            p.setPos(f_.x[i]);
            p.setVel(f_.v[i]);
            p.m = f_.m[i];
        }
    });
    wallsPacked_ = true; // until a wall moves (moveWalls, setWallTime) or is removed
    if (auto* as = dynamic_cast<const ArtificialStress*>(tensile_.get())) {
        // R from the stress at the evaluation time (docs/theory.md Eq. 2.8); zero where nothing is in tension
        R_.assign(f_.size(), SymmTensor{});
        std::vector<long> tensile(ranges_.size(), 0);
        forSoilRanges([&](int t, long b, long e) {
            long k = 0;
            for (long i = b; i < e; ++i) k += ArtificialStress::tensor(f_.sigma[i], pack[i].rho, as->epsilon(), R_[i]);
            tensile[t] += k;
        });
        nTensile_ = 0;
        for (long k : tensile) nTensile_ += k;
        for (std::size_t i = nReal; i < f_.size(); ++i)
            R_[i] = imageTransforms_[f_.imagePlane[i]].mapTensor(R_[f_.imageSource[i]]);
    }
    for (std::size_t i = nReal; i < f_.size(); ++i) { // in order: images of images follow their sources
        const PackedParticle<D>& s = pack[f_.imageSource[i]];
        const ImageTransform& T = imageTransforms_[f_.imagePlane[i]];
        PackedParticle<D>& p = pack[i];
        p = s;
        p.setPos(f_.x[i]);
        p.setVel(T.mapVector(s.vel()));
        p.setP(T.mapTensor(s.P()));
    }
}

void SphCloud::correctionPass() {
    // B^-1 (kernelGradientCorrection full) and the mean f^n (artificialStress removeMeanField)
    const bool inverse = kernelCorrection_ == 2; // else the mean f^n alone
    if (inverse) Binv_.resize(f_.size());
    asMean_.resize(asMeanField_ ? f_.size() : 0);
    if (repulsiveWall_.size() != wallParams_.size()) {
        repulsiveWall_.assign(wallParams_.size(), 0);
        for (std::size_t w = 0; w < wallParams_.size(); ++w)
            repulsiveWall_[w] = wallParams_[w].kind == BoundaryKind::repulsive;
    }
    const KernelTable* asF = asMeanField_ ? &artificialStressF_ : nullptr;
    std::vector<double>* mean = asMeanField_ ? &asMean_ : nullptr;
    if (geom_.dim == 3)
        correctionMatrices<3>(f_, pack3_, nl_, ranges_, kernel_->table(), repulsiveWall_, Binv_, asF, mean, inverse);
    else
        correctionMatrices<2>(f_, pack2_, nl_, ranges_, kernel_->table(), repulsiveWall_, Binv_, asF, mean, inverse);
    for (std::size_t i = f_.nSoil + f_.nWall; i < f_.size(); ++i) { // in order, as the records
        if (inverse) Binv_[i] = imageTransforms_[f_.imagePlane[i]].mapTensor(Binv_[f_.imageSource[i]]);
        if (mean) asMean_[i] = asMean_[f_.imageSource[i]];
    }
}

void SphCloud::dispatchInteractions() {
    InteractionInput in;
    in.kernel = &kernel_->table();
    in.h = h_;
    in.avAlpha = viscosity_->alpha();
    in.avBeta = viscosity_->beta();
    in.gravity = gravity_;
    in.walls = &wallParams_;
    in.wallNormal = &wallNormal_;
    in.wallDistance = &wallDistance_;
    in.dMin = 0.5 * geom_.spacing;
    in.artificialStressF = &artificialStressF_;
    in.R = R_.data();
    in.Binv = Binv_.data();
    in.asMean = asMeanField_ ? asMean_.data() : nullptr;
    times_.interactionThreads.resize(std::max<std::size_t>(times_.interactionThreads.size(), ranges_.size() - 1), 0.0);
    in.threadBusy = &times_.interactionThreads;
    times_.interactionWork.resize(times_.interactionThreads.size(), 0.0);
    in.threadWork = &times_.interactionWork;
    in.costPrefix = costPrefix_.size() == f_.nSoil + 1 ? costPrefix_.data() : nullptr;
    const bool av = viscosity_->active();
    const bool g = hasGhost_ && f_.nWall > 0, r = hasRepulsive_ && f_.nWall > 0;
    // the artificial-stress variant runs only while some particle is in tension
    const bool as = tensile_->kind() == TensileInstability::Kind::artificialStress && nTensile_ > 0;
    const int key = kernelCorrection_ << 5 | as << 4 | (geom_.dim == 3) << 3 | av << 2 | g << 1 | r;
    switch (key) {
#define SGF_CASE(K, S, D, A, G, R)                                                                                     \
    case (K << 5 | S << 4 | (D == 3) << 3 | A << 2 | G << 1 | R):                                                      \
        interact<D, A, G, R, S, K>(f_, pack##D##_, nl_, ranges_, in);                                                  \
        break;
// clang-format off
#define SGF_CASES(K, S) \
        SGF_CASE(K, S, 2, 0, 0, 0) SGF_CASE(K, S, 2, 0, 0, 1) SGF_CASE(K, S, 2, 0, 1, 0) SGF_CASE(K, S, 2, 0, 1, 1) \
        SGF_CASE(K, S, 2, 1, 0, 0) SGF_CASE(K, S, 2, 1, 0, 1) SGF_CASE(K, S, 2, 1, 1, 0) SGF_CASE(K, S, 2, 1, 1, 1) \
        SGF_CASE(K, S, 3, 0, 0, 0) SGF_CASE(K, S, 3, 0, 0, 1) SGF_CASE(K, S, 3, 0, 1, 0) SGF_CASE(K, S, 3, 0, 1, 1) \
        SGF_CASE(K, S, 3, 1, 0, 0) SGF_CASE(K, S, 3, 1, 0, 1) SGF_CASE(K, S, 3, 1, 1, 0) SGF_CASE(K, S, 3, 1, 1, 1)
        SGF_CASES(0, 0) SGF_CASES(0, 1) SGF_CASES(1, 0) SGF_CASES(1, 1) SGF_CASES(2, 0) SGF_CASES(2, 1)
// clang-format on
#undef SGF_CASES
#undef SGF_CASE
    }
}

std::string SphCloud::loopVariant() const {
    std::ostringstream s;
    s << geom_.dim << "-D, viscosity " << (viscosity_->active() ? "on" : "off") << ", ghost walls "
      << (hasGhost_ ? "on" : "off") << ", repulsive walls " << (hasRepulsive_ ? "on" : "off") << ", symmetry planes "
      << (imageBoundaries_.size() - periodic_.size()) << ", periodic " << periodic_.size() << ", tensile instability "
      << tensile_->describe() << ", kernel gradient correction "
      << (kernelCorrection_ == 2  ? "full (velocity gradient and momentum)"
              : kernelCorrection_ ? "velocity gradient"
                                  : "off");
    return s.str();
}

void SphCloud::kickRange(double dt, long b, long e) {
    for (long i = b; i < e; ++i) kickOne(i, dt);
}

void SphCloud::updateThreadStress(int t, double dt) {
    // thread t's members of each material (its constitutive range), timed for the balance
    const double a0 = now();
    for (auto& m : materials_)
        if (!m.threadMembers[t].empty()) m.model->correctStress(f_, m.threadMembers[t], dt);
    times_.constitutiveThreads[t] += now() - a0;
}

void SphCloud::sizeStressTimers() {
    times_.constitutiveThreads.resize(std::max<std::size_t>(times_.constitutiveThreads.size(), ranges_.size() - 1),
                                      0.0);
}

void SphCloud::kick(double dt) {
    Stopwatch sw(times_.integration);
    checks_.boundsValid = false;
    forSoilRanges([&](int, long b, long e) { kickRange(dt, b, e); });
}

void SphCloud::updateStress(double dt) {
    Stopwatch sw(times_.constitutive);
    updateStressNoTimer(dt);
}

void SphCloud::keepMidpointStress() {
    Stopwatch sw(times_.constitutive);
    sigmaRotated_.resize(f_.nSoil);
    forSoilRanges(
        [&](int, long b, long e) { std::copy(f_.sigma.begin() + b, f_.sigma.begin() + e, sigmaRotated_.begin() + b); });
}

void SphCloud::updateStressSplit(double dt, bool midpoint) {
    // Eq. 3-58 / 3-59d: the models see the strain rate only (spin zero), the rotation follows
    Stopwatch sw(times_.constitutive);
    sigmaRotated_.resize(f_.nSoil);
    spinKept_.resize(f_.nSoil);
    forSoilRanges([&](int, long b, long e) { // each thread on its own range, as the update below
        for (long i = b; i < e; ++i) {
            if (!midpoint) sigmaRotated_[i] = f_.sigma[i];
            spinKept_[i] = f_.spin[i];
            f_.spin[i] = Vec3{};
        }
    });
    updateStressNoTimer(dt);
    forSoilRanges([&](int, long b, long e) {
        for (long i = b; i < e; ++i) {
            f_.spin[i] = spinKept_[i];
            f_.sigma[i] += jaumannIncrement(sigmaRotated_[i], spinKept_[i], dt);
        }
    });
}

void SphCloud::updateStressNoTimer(double dt) {
    // each thread updates the particles of its constitutive range (stressRanges_: the pair-loop
    // range it started as, moved to balance the update's measured cost)
    sizeStressTimers();
    forSoilRanges([&](int t, long, long) { updateThreadStress(t, dt); });
}

void SphCloud::sizeSnapshot(StressSnapshot& snap, std::size_t nSigma) const {
    const std::size_t n = f_.nSoil;
    snap.sigma.resize(nSigma ? nSigma : n);
    for (const auto& kv : f_.scalarState) snap.scalar[kv.first].resize(n);
    for (const auto& kv : f_.tensorState) snap.tensor[kv.first].resize(n);
}

void SphCloud::copyToSnapshot(StressSnapshot& snap, long b, long e) const {
    std::copy(f_.sigma.begin() + b, f_.sigma.begin() + e, snap.sigma.begin() + b);
    for (const auto& kv : f_.scalarState)
        std::copy(kv.second.begin() + b, kv.second.begin() + e, snap.scalar.at(kv.first).begin() + b);
    for (const auto& kv : f_.tensorState)
        std::copy(kv.second.begin() + b, kv.second.begin() + e, snap.tensor.at(kv.first).begin() + b);
}

void SphCloud::snapshotStress(StressSnapshot& snap) {
    sizeSnapshot(snap);
    forSoilRanges([&](int, long b, long e) { copyToSnapshot(snap, b, e); });
}

void SphCloud::restoreStress(const StressSnapshot& snap) {
    forSoilRanges([&](int, long b, long e) {
        std::copy(snap.sigma.begin() + b, snap.sigma.begin() + e, f_.sigma.begin() + b);
        for (const auto& kv : snap.scalar)
            std::copy(kv.second.begin() + b, kv.second.begin() + e, f_.scalarState.at(kv.first).begin() + b);
        for (const auto& kv : snap.tensor)
            std::copy(kv.second.begin() + b, kv.second.begin() + e, f_.tensorState.at(kv.first).begin() + b);
    });
}

void SphCloud::predictStress(double dt) {
    Stopwatch sw(times_.constitutive);
    // the snapshot and the update in one parallel region: each thread keeps and then updates
    // the particles of its constitutive range (a material's members of thread t lie in it).
    // sigma is kept whole (walls and images too), so that unpredictStress can swap it back
    const std::size_t n = f_.nSoil;
    sizeSnapshot(predicted0_, f_.sigma.size());
    sizeStressTimers();
    forSoilRanges([&](int t, long, long) {
        copyToSnapshot(predicted0_, stressRanges_[t], stressRanges_[t + 1]); // the particles this thread updates
        if (t == 0) std::copy(f_.sigma.begin() + n, f_.sigma.end(), predicted0_.sigma.begin() + n);
        updateThreadStress(t, dt);
    });
}

void SphCloud::unpredictStress() {
    Stopwatch sw(times_.constitutive);
    // the state before the prediction back by exchanging the arrays, not copying them: the
    // snapshot holds the predicted values until the next prediction overwrites them
    f_.sigma.swap(predicted0_.sigma);
    for (auto& kv : f_.scalarState) kv.second.swap(predicted0_.scalar.at(kv.first));
    for (auto& kv : f_.tensorState) kv.second.swap(predicted0_.tensor.at(kv.first));
}

void SphCloud::moveWalls(double dt) {
    // prescribed motion; a wall at rest is passed over once its particles have been set at rest
    if (wallAtRest_.size() != wallParams_.size()) wallAtRest_.assign(wallParams_.size(), 0);
    const std::vector<Vec3>& xBuild = nl_.positionsAtBuild();
    const double lim2 = nl_.rebuildDistance2();
    wallMovedFar_ = false; // (a wall that does not move keeps the answer of the last check)
    bool anyMoving = false;
    for (std::size_t w = 0; w < wallParams_.size(); ++w)
        anyMoving = anyMoving || !wallAtRest_[w] || wallParams_[w].rotates || mag2(wallParams_[w].velocity) > 0;
    if (anyMoving) wallsPacked_ = false;
    for (std::size_t k = 0; anyMoving && k < f_.nWall; ++k) {
        const std::size_t i = f_.nSoil + k;
        const WallPairParams& w = wallParams_[f_.material[i]];
        if (w.rotates) { // rigid rotation about the axis through `origin` by |omega| dt (Rodrigues)
            const Vec3 r = f_.x[i] - w.origin;
            const Vec3 r1 = rotate(r, w.omega, dt);
            f_.x[i] = w.origin + r1 + dt * w.velocity;
            f_.v[i] = w.velocity + cross(w.omega, r1);
            wallNormal_[k] = rotate(wallNormal_[k], w.omega, dt);
        } else {
            f_.x[i] += dt * w.velocity;
            f_.v[i] = w.velocity;
        }
        if (i < xBuild.size() && mag2(f_.x[i] - xBuild[i]) > lim2) wallMovedFar_ = true;
    }
    for (std::size_t w = 0; w < wallParams_.size(); ++w) {
        if (mag2(wallParams_[w].velocity) > 0) guard_.translate(static_cast<int>(w), dt * wallParams_[w].velocity);
        wallAtRest_[w] = !wallParams_[w].rotates && !(mag2(wallParams_[w].velocity) > 0);
    }
}

long SphCloud::driftRange(double dt, long b, long e, bool guard) {
    long h = 0;
    for (long i = b; i < e; ++i) h += driftOne(i, dt, guard);
    return h;
}

void SphCloud::drift(double dt) {
    Stopwatch sw(times_.integration);
    checks_ = StepChecks{};
    moveWalls(dt); // walls first, so the soil is kept out of where they are now
    const bool guard = !guard_.planes().empty();
    std::vector<long> threadHits(ranges_.size(), 0);
    forSoilRanges([&](int t, long b, long e) { threadHits[t] += driftRange(dt, b, e, guard); });
    for (long h : threadHits) wallCorrections_ += h;
}

void SphCloud::kickStressDrift(double dtKick, double dtDrift) {
    // kick, updateStress and drift in one parallel region: every step of it is per particle, so
    // the result is that of the three calls. The kick and drift (v, rho, x: one pass, which also
    // gathers the next step's checks) work on the thread's pair-loop range and the update (sigma
    // and the model state, from the rates) on its constitutive range: different fields, so the
    // two ranges need not agree
    const double t0 = now();
    moveWalls(dtDrift);
    const bool guard = !guard_.planes().empty();
    std::vector<long> threadHits(ranges_.size(), 0);
    std::vector<StepChecks> threadChecks(ranges_.size());
    sizeStressTimers();
    const double stress0 = times_.constitutiveThreads[0]; // thread 0's share splits the region between the timers
    double masterTotal = 0;
    forSoilRanges([&](int t, long b, long e) {
        const double a0 = now();
        threadHits[t] += advanceRange(dtKick, dtDrift, b, e, guard, threadChecks[t]);
        updateThreadStress(t, dtKick); // (reads the rates and sigma: neither x, v nor rho)
        if (t == 0) masterTotal = now() - a0;
    });
    const double masterStress = times_.constitutiveThreads[0] - stress0;
    for (long h : threadHits) wallCorrections_ += h;
    // the next step's stable step and rebuild check (max and or: the same for any split)
    checks_ = StepChecks{};
    checks_.boundsValid = true;
    checks_.movedKnown = nl_.nBuilds() > 0 && nl_.positionsAtBuild().size() >= f_.nSoil + f_.nWall;
    checks_.moved = wallMovedFar_;
    for (const StepChecks& c : threadChecks) {
        checks_.cMax = std::max(checks_.cMax, c.cMax);
        checks_.aMax = std::max(checks_.aMax, c.aMax);
        checks_.vMax = std::max(checks_.vMax, c.vMax);
        checks_.kinetic += c.kinetic;
        checks_.finite = checks_.finite && c.finite;
        checks_.moved = checks_.moved || c.moved;
    }
    const double total = now() - t0;
    const double stress = masterTotal > 0 ? total * masterStress / masterTotal : 0.0;
    times_.constitutive += stress;
    times_.integration += total - stress;
}

void SphCloud::saveState() {
    Stopwatch sw(times_.integration);
    const std::size_t n = f_.nSoil;
    v0_.assign(f_.v.begin(), f_.v.begin() + n);
    rho0_.assign(f_.rho.begin(), f_.rho.begin() + n);
    snapshotStress(saved0_);
}

void SphCloud::restoreState() {
    Stopwatch sw(times_.integration);
    checks_.boundsValid = false;
    std::copy(v0_.begin(), v0_.end(), f_.v.begin());
    std::copy(rho0_.begin(), rho0_.end(), f_.rho.begin());
    restoreStress(saved0_);
}

void SphCloud::setWallTime(double t) {
    for (std::size_t w = 0; w < walls_.size(); ++w) {
        auto* g = dynamic_cast<const GhostParticles*>(walls_[w].get());
        if (g && (g->rampsRotation() || g->timeDependent())) wallsPacked_ = false; // their velocities change
        if (g && g->rampsRotation()) {
            // omega of this step; the particles' velocities follow, so a restart sees what the
            // uninterrupted run saw
            const WallPairParams& p = wallParams_[w];
            wallParams_[w].omega = g->angularVelocityAt(t);
            for (std::size_t k = 0; k < f_.nWall; ++k)
                if (f_.material[f_.nSoil + k] == static_cast<int>(w))
                    f_.v[f_.nSoil + k] = p.velocity + cross(p.omega, f_.x[f_.nSoil + k] - p.origin);
        }
        if (!g || !g->timeDependent()) continue;
        wallParams_[w].velocity = g->velocityAt(t);
        guard_.setVelocity(static_cast<int>(w), wallParams_[w].velocity);
        if (wallParams_[w].rotates) continue; // drift sets omega x r + velocity
        for (std::size_t k = 0; k < f_.nWall; ++k)
            if (f_.material[f_.nSoil + k] == static_cast<int>(w)) f_.v[f_.nSoil + k] = wallParams_[w].velocity;
    }
}

void SphCloud::evolve(double dt) {
    checks_.boundsValid = false; // (the rebuild check stays: the step's first evaluation uses it)
    if (auto* cs = dynamic_cast<ConservativeSmoothing*>(tensile_.get())) {
        ensureNeighbours();
        Stopwatch sw(times_.integration);
        InteractionInput walls;
        walls.walls = &wallParams_;
        walls.wallNormal = &wallNormal_;
        walls.wallDistance = &wallDistance_;
        walls.dMin = 0.5 * geom_.spacing;
        cs->apply(f_, nl_, kernel_->valueTable(), ranges_, walls);
    }
    integrator_->step(*this, dt);
}

double SphCloud::signalSpeed(long i, bool corrected) const {
    // the corrected momentum equation stiffens a particle by up to the largest eigenvalue of
    // B^-1 (> 1 at free surfaces): its signal speed grows by the square root of it (Gershgorin
    // bound, the largest absolute row sum)
    const double c = soundSpeed_[f_.material[i]] + mag(f_.v[i]);
    return corrected ? c * std::sqrt(std::max(rowSumBound(Binv_[i]), 1.0)) : c;
}

long SphCloud::advanceRange(double dtKick, double dtDrift, long b, long e, bool guard, StepChecks& s) {
    // kick, drift and the next step's checks in one pass over [b, e): the maxima of stableDeltaT
    // and the rebuild check. Without the correction, max (c_m + |v|) = c_m + sqrt(max |v|^2) per
    // material and max |a| = sqrt(max |a|^2), exactly (sqrt and + round monotonically): no square
    // root per particle
    const bool corrected = kernelCorrection_ == 2 && Binv_.size() >= f_.nSoil;
    const std::vector<Vec3>& xBuild = nl_.positionsAtBuild();
    const double lim2 = nl_.rebuildDistance2();
    const long nb = std::min(e, static_cast<long>(xBuild.size()));
    bool moved = nb < e;
    double cMax = 0, a2Max = 0, mv2 = 0;
    std::vector<double> v2Max(soundSpeed_.size(), -1.0);
    long hits = 0;
    bool bad = false; // a NaN fails every comparison: !(x < inf) catches it with inf itself
    for (long i = b; i < e; ++i) {
        kickOne(i, dtKick);
        hits += driftOne(i, dtDrift, guard);
        if (i < nb) moved |= mag2(f_.x[i] - xBuild[i]) > lim2;
        const double v2 = mag2(f_.v[i]), a2 = mag2(f_.dvdt[i]);
        if (corrected) cMax = std::max(cMax, signalSpeed(i, true));
        double& m = v2Max[f_.material[i]];
        if (v2 > m) m = v2;
        a2Max = std::max(a2Max, a2);
        mv2 += f_.m[i] * v2;
        bad |= !(v2 + a2 < kInfinity) | !(f_.rho[i] > 0);
    }
    double v2All = 0;
    for (std::size_t m = 0; m < v2Max.size(); ++m) {
        if (v2Max[m] >= 0 && !corrected) cMax = std::max(cMax, soundSpeed_[m] + std::sqrt(v2Max[m]));
        v2All = std::max(v2All, v2Max[m]);
    }
    s.cMax = cMax;
    s.aMax = std::sqrt(a2Max);
    s.moved = moved;
    s.vMax = std::sqrt(v2All);
    s.kinetic = 0.5 * mv2;
    s.finite = !bad;
    return hits;
}

double SphCloud::stableDeltaT(double courant, std::string& limiter, Health* health) const {
    double cMax = checks_.cMax, aMax = checks_.aMax; // gathered by the last kickStressDrift
    double vMax = checks_.vMax, kinetic = checks_.kinetic;
    bool finite = checks_.finite;
    if (!checks_.boundsValid) {
        cMax = 0;
        aMax = 0;
        double v2Max = 0, mv2 = 0;
        bool bad = false;
        const long n = static_cast<long>(f_.nSoil);
        const bool corrected = kernelCorrection_ == 2 && Binv_.size() >= f_.nSoil;
#pragma omp parallel for reduction(max : cMax, aMax, v2Max) reduction(+ : mv2) reduction(|| : bad) schedule(static)
        for (long i = 0; i < n; ++i) {
            const double v2 = mag2(f_.v[i]), a2 = mag2(f_.dvdt[i]);
            cMax = std::max(cMax, signalSpeed(i, corrected));
            aMax = std::max(aMax, std::sqrt(a2));
            v2Max = std::max(v2Max, v2);
            mv2 += f_.m[i] * v2;
            bad = bad || !(v2 + a2 < kInfinity) || !(f_.rho[i] > 0);
        }
        vMax = std::sqrt(v2Max);
        kinetic = 0.5 * mv2;
        finite = !bad;
    }
    if (health) *health = Health{vMax, kinetic, finite};
    const double dtC = cMax > 0 ? courant * h_ / cMax : 1e30;
    const double dtF = aMax > 0 ? forceCourant_ * std::sqrt(h_ / aMax) : 1e30;
    limiter = dtC <= dtF ? "Courant" : "force";
    return std::min(dtC, dtF);
}

int SphCloud::wallIndex(const std::string& wallName) const {
    for (std::size_t w = 0; w < geom_.wallNames.size(); ++w)
        if (geom_.wallNames[w] == wallName && !wallRemoved_[w]) return static_cast<int>(w);
    return -1;
}

SphCloud::WallLoad SphCloud::wallLoad(int wallId, const Vec3& origin) const {
    WallLoad load;
    const long nSoil = static_cast<long>(f_.nSoil);
    const long wallBegin = nSoil, wallEnd = nSoil + static_cast<long>(f_.nWall);
    for (long j = wallBegin; j < wallEnd; ++j)
        if (f_.material[j] == wallId) {
            ++load.nParticles;
            load.centroid += f_.x[j];
        }
    if (load.nParticles == 0) return load;
    load.centroid = (1.0 / static_cast<double>(load.nParticles)) * load.centroid;
    if (nl_.nCentres() != f_.nSoil) return load; // no neighbour lists yet: no load
    const WallPairParams& w = wallParams_[wallId];
    const KernelTable& F = kernel_->table();
    const auto& off = nl_.offsets();
    const auto& cand = nl_.candidates();
    double fx = 0, fy = 0, fz = 0, tx = 0, ty = 0, tz = 0;
#pragma omp parallel for reduction(+ : fx, fy, fz, tx, ty, tz) schedule(static)
    for (long i = 0; i < nSoil; ++i) {
        const SymmTensor Pi = (1.0 / (f_.rho[i] * f_.rho[i])) * f_.sigma[i];
        for (std::size_t k = off[i]; k < off[i + 1]; ++k) {
            const long j = cand[k];
            if (j < wallBegin || j >= wallEnd || f_.material[j] != wallId) continue;
            const Vec3 r = f_.x[i] - f_.x[j];
            const double r2 = mag2(r);
            if (r2 >= F.rc2) continue;
            Vec3 onSoil; // force on soil particle i from wall particle j
            if (w.kind == BoundaryKind::repulsive) {
                onSoil = f_.m[i] * Repulsive::force(r, std::sqrt(r2), w.D, w.r0, w.p1, w.p2);
            } else {
                const Vec3& n = wallNormal_[j - wallBegin];
                const SymmTensor Pj = w.noSlip ? Pi : mirror(Pi, n);
                if (kernelCorrection_ == 2 && Binv_.size() == f_.size()) { // the pair force of the loop
                    const SymmTensor& Bi = Binv_[i];
                    const SymmTensor Bj = w.noSlip ? Bi : mirror(Bi, n);
                    onSoil = (f_.m[i] * f_.m[j] * F(r2)) * (dot(Pi, dot(Bi, r)) + dot(Pj, dot(Bj, r)));
                } else {
                    onSoil = (f_.m[i] * f_.m[j] * F(r2)) * dot(Pi + Pj, r);
                }
            }
            const Vec3 arm = f_.x[j] - origin, t = cross(arm, -1.0 * onSoil);
            fx -= onSoil.x;
            fy -= onSoil.y;
            fz -= onSoil.z;
            tx += t.x;
            ty += t.y;
            tz += t.z;
        }
    }
    load.force = {fx, fy, fz};
    load.torque = {tx, ty, tz};
    return load;
}

double SphCloud::elasticEnergy() const {
    double e = 0;
    for (std::size_t i = 0; i < f_.nSoil; ++i) {
        const auto& el = materials_[f_.material[i]].model->elastic();
        const SymmTensor& s = f_.sigma[i];
        const double p = s.tr() / 3.0;
        const SymmTensor d = dev(s);
        const double w = p * p / (2.0 * el.K) + ddot(d, d) / (4.0 * el.G);
        e += w * f_.m[i] / f_.rho[i];
    }
    return e;
}

CloudData SphCloud::soilData() const {
    CloudData c;
    c.name = name_;
    const std::size_t n = f_.nSoil;
    c.positions.assign(f_.x.begin(), f_.x.begin() + n);
    std::vector<long> mat(n), ids(n);
    std::vector<Vec3> disp(n);
    for (std::size_t i = 0; i < n; ++i) {
        mat[i] = f_.material[i];
        ids[i] = f_.origId[i];
        disp[i] = f_.x[i] - f_.x0[i];
    }
    c.labelFields = {{"material", mat}, {"origId", ids}};
    c.scalarFields = {{"rho", std::vector<double>(f_.rho.begin(), f_.rho.begin() + n)},
                      {"mass", std::vector<double>(f_.m.begin(), f_.m.begin() + n)}};
    for (const auto& kv : f_.scalarState) c.scalarFields.push_back(kv);
    c.scalarFields.push_back({"drhodt", std::vector<double>(f_.drhodt.begin(), f_.drhodt.begin() + n)});
    c.vectorFields = {{"U", std::vector<Vec3>(f_.v.begin(), f_.v.begin() + n)},
                      {"displacement", disp},
                      {"dvdt", std::vector<Vec3>(f_.dvdt.begin(), f_.dvdt.begin() + n)},
                      {"spin", std::vector<Vec3>(f_.spin.begin(), f_.spin.begin() + n)}};
    c.symmTensorFields = {{"sigma", std::vector<SymmTensor>(f_.sigma.begin(), f_.sigma.begin() + n)},
                          {"strainRate", std::vector<SymmTensor>(f_.strainRate.begin(), f_.strainRate.begin() + n)}};
    for (const auto& kv : f_.tensorState) c.symmTensorFields.push_back(kv);
    return c;
}

CloudData SphCloud::wallsData() const {
    CloudData c;
    c.name = "walls";
    const std::size_t b = f_.nSoil, n = f_.nWall;
    c.positions.assign(f_.x.begin() + b, f_.x.begin() + b + n);
    std::vector<long> wid(n), ids(n);
    for (std::size_t k = 0; k < n; ++k) {
        wid[k] = f_.material[b + k];
        ids[k] = f_.origId[b + k];
    }
    c.labelFields = {{"wallId", wid}, {"origId", ids}};
    c.scalarFields = {{"wallDistance", wallDistance_},
                      {"mass", std::vector<double>(f_.m.begin() + b, f_.m.begin() + b + n)}};
    c.vectorFields = {{"U", std::vector<Vec3>(f_.v.begin() + b, f_.v.begin() + b + n)}, {"wallNormal", wallNormal_}};
    return c;
}

} // namespace sgf
