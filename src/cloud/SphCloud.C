#include "cloud/SphCloud.H"
#include "core/Pstream/Pstream.H"
#include "core/primitives/Stopwatch.H"
#include "sph/CorrectionMatrix.H"
#include "sph/MomentumSums.H"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

namespace sgf {

SphCloud::SphCloud(const std::string& name, const Dictionary& props, const CloudGeometry& geom, const CloudData& soil,
                   const CloudData* walls)
    : name_(name), geom_(geom) {
    props.checkKeywordsAllowingVariables({"FoamFile", "kernel", "smoothingLengthRatio", "integrator",
                                          "artificialViscosity", "gravity", "neighbourSkin", "forceCourant",
                                          "densityFloor", "materials", "boundaries", "tensileInstability",
                                          "kernelGradientCorrection", "surfaceLoads"});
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
    tensile_->setup(*kernel_, geom_.spacing);
    if (!props.found("gravity")) // required: a deleted one would mean no gravity without a word
        props.error("",
                    "keyword 'gravity' is missing: give the gravity vector [m/s^2], e.g. gravity (0 -9.81 0); "
                    "or gravity (0 0 0); for none");
    gravity_ = props.get<Vec3>("gravity");
    {
        // no | yes (the velocity gradient) | full (also the momentum equation); yes/no as a bool
        const std::string k = props.getWordOrDefault("kernelGradientCorrection",
                                                     {"no", "yes", "full", "off", "on", "false", "true"}, "no");
        kernelCorrection_ = k == "full" ? 2 : (k == "yes" || k == "on" || k == "true") ? 1 : 0;
    }
    skin_ = props.getOrDefault<double>("neighbourSkin", 0.25) * kernel_->cutoff();
    if (skin_ < 0) props.error("neighbourSkin", "skin must be >= 0");
    forceCourant_ = props.getOrDefault<double>("forceCourant", 0.25);
    densityFloorRatio_ = props.getOrDefault<double>("densityFloor", 0.1);
    if (!(densityFloorRatio_ >= 0 && densityFloorRatio_ < 1))
        props.error("densityFloor", "expected a fraction of the material's density in [0, 1) (0: no floor)");

    readSoil(soil);
    setupMaterials(props);
    restoreModelState(soil);
    setupBoundaries(props, walls);
    if (props.found("surfaceLoads"))
        surfaceLoads_ = SurfaceLoads(props.subDict("surfaceLoads"), f_, geom_.spacing, geom_.dim);
    rebuildMembers();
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
        shearSpeed_.push_back(std::sqrt(m.model->elastic().G / m.model->rho0()));
        rhoFloor_.push_back(densityFloorRatio_ * m.model->rho0());
        materials_.push_back(std::move(m));
    }
    f_.addScalar("epsilonP"); // written for every material (zero where elastic)
}

void SphCloud::setupBoundaries(const Dictionary& props, const CloudData* walls) {
    const Dictionary empty;
    const Dictionary* bd = props.findDict("boundaries");
    const Dictionary& b = bd ? *bd : empty;
    // boundaries without particles (those that are no wall of setParticles) make images or load
    // the soil next to them
    const double reach = kernel_->cutoff() + skin_;
    for (const auto& key : b.keys()) {
        if (std::find(geom_.wallNames.begin(), geom_.wallNames.end(), key) != geom_.wallNames.end()) continue;
        if (!b.isDict(key)) b.error(key, "expected a sub-dictionary for boundary '" + key + "'");
        auto model = BoundaryModel::New(b.subDict(key), key, geom_.spacing);
        if (model->hasParticles()) {
            std::string names;
            for (const auto& w : geom_.wallNames) names += w + " ";
            b.error(key,
                    "boundary '" + key + "' is not a wall made by setParticles (walls: " + names +
                        "); only boundaries that make images (symmetryPlane, periodic) or load the soil "
                        "(quiet) need no particles");
        }
        if (model->loadsSoil())
            tractions_.add(std::move(model), b.subDict(key), f_, reach);
        else
            images_.add(std::move(model), b.subDict(key), f_, reach);
    }
    walls_.setup(b, geom_.wallNames, geom_.spacing, walls, f_);
}

void SphCloud::rebuildMembers() {
    for (auto& m : materials_) m.members.clear();
    for (std::size_t i = 0; i < f_.nSoil; ++i) materials_[f_.material[i]].members.push_back(static_cast<int>(i));
    // an even split until the first neighbour build balances it by cost
    balance_.evenSplit(static_cast<long>(f_.nSoil), times_.constitutiveThreads);
    assignStressMembers();
}

void SphCloud::assignStressMembers() {
    const std::vector<long>& sr = balance_.stressRanges();
    const std::size_t T = sr.size() - 1;
    for (auto& m : materials_) {
        m.threadMembers.assign(T, {});
        std::size_t t = 0;
        for (int i : m.members) {
            while (t + 1 < T && i >= sr[t + 1]) ++t;
            m.threadMembers[t].push_back(i);
        }
    }
}

void SphCloud::ensureNeighbours(bool refreshHalo) {
    Stopwatch sw(times_.neighbour);
    // the check that the last kickStressDrift made as it moved the particles, else a pass of its own
    const bool rebuild = checks_.movedKnown ? checks_.moved : nl_.needsRebuild(f_.x, f_.nSoil + f_.nWall);
    checks_.movedKnown = false;
    if (parallel()) {
        // the lists are rebuilt at a step's start (rebuildAhead): with the state of the
        // integrator's stages not migrated, a rebuild inside a step would be wrong
        if (nl_.nBuilds() == 0) {
            rebuildParallel();
        } else if (Pstream::any(rebuild))
            throw RunError("a soil particle moved past half the neighbour skin within one step (parallel run): "
                           "raise neighbourSkin in constant/cloudProperties, or lower maxCo");
        if (refreshHalo) halo_.refresh(f_);
        return;
    }
    if (rebuild) rebuildNeighbours();
    images_.refresh(f_);
}

void SphCloud::rebuildNeighbours() {
    images_.wrap(f_);
    images_.rebuild(f_, kernel_->cutoff() + skin_);
    if (!tractions_.empty()) tractions_.rebuild(f_, skin_);
    nl_.build(f_.x, f_.nSoil, kernel_->cutoff(), skin_, geom_.dim, ranges());
    balance_.afterBuild(nl_, static_cast<long>(f_.nSoil), static_cast<long>(f_.nSoil + f_.nWall),
                        times_.interactionThreads, times_.interactionWork, times_.constitutiveThreads);
    assignStressMembers();
}

void SphCloud::setParallel(const Partition& partition, Refit refit, double maxImbalance) {
    refit_ = std::move(refit);
    maxImbalance_ = maxImbalance;
    if (!images_.empty())
        throw InputError("constant/cloudProperties: boundaries: symmetryPlane and periodic boundaries are not yet "
                         "supported in a parallel run (docs/parallel.md); run this case without -parallel");
    if (!surfaceLoads_.empty())
        throw InputError("constant/cloudProperties: surface loads are not yet supported in a parallel run "
                         "(docs/parallel.md); run this case without -parallel");
    partition_ = std::make_unique<Partition>(partition);
    nl_ = NeighbourList(); // the first evaluation rebuilds, with the halo
}

void SphCloud::rebalanceIfNeeded() {
    if (!refit_) return;
    const double n = static_cast<double>(f_.nSoil), mean = Pstream::sum(n) / Pstream::nProcs();
    const double most = Pstream::max(n);
    if (!(most > (1 + maxImbalance_) * mean)) return;
    std::vector<double> xyz;
    xyz.reserve(3 * f_.nSoil);
    for (std::size_t i = 0; i < f_.nSoil; ++i) xyz.insert(xyz.end(), {f_.x[i].x, f_.x[i].y, f_.x[i].z});
    const std::vector<double> all = Pstream::allGatherv(xyz); // the same points, in the same order, everywhere
    std::vector<Vec3> points(all.size() / 3);
    for (std::size_t k = 0; k < points.size(); ++k) points[k] = {all[3 * k], all[3 * k + 1], all[3 * k + 2]};
    *partition_ = refit_(points);
    ++rebalances_;
    std::cout << "Rebalanced: the largest process held " << static_cast<long>(most) << " soil particles, "
              << static_cast<int>(std::lround(100 * (most / mean - 1))) << " % above the mean; new cuts" << std::endl;
}

void SphCloud::rebuildParallel() {
    rebalanceIfNeeded();
    migrated_ += halo_.migrate(f_, *partition_);
    rebuildMembers(); // (and an even split of the threads until the build below balances it)
    wallsPacked_ = false; // the walls' places in the arrays follow the soil's count
    checks_ = StepChecks{};
    halo_.build(f_, kernel_->cutoff() + skin_);
    rebuildNeighbours();
}

bool SphCloud::rebuildAhead(double dt) const {
    if (nl_.nBuilds() == 0) return Pstream::any(true);
    const auto& xb = nl_.positionsAtBuild();
    const double lim = std::sqrt(nl_.rebuildDistance2());
    bool ahead = xb.size() < f_.nSoil;
    const long n = static_cast<long>(f_.nSoil);
#pragma omp parallel for reduction(|| : ahead) schedule(static)
    for (long i = 0; i < n; ++i) // (the drift moves by at most dt |v + dt a| in a step)
        ahead = ahead || mag(f_.x[i] - xb[i]) + dt * (mag(f_.v[i]) + dt * mag(f_.dvdt[i])) > lim;
    return Pstream::any(ahead);
}

void SphCloud::evaluateRates(double dt, RatesPart part) {
    ratesValid_ = true;
    ratesFromRestart_ = false;
    checks_.boundsValid = false; // new rates
    ensureNeighbours(false);
    // sigma to the evaluation time through the constitutive model, as the step's own update
    // does: a linear extrapolation with the last effective rate is cheaper but leaves the
    // yield surface (a particle just returned to the apex is predicted in tension) and
    // makes a 3-D collapse blow up
    if (dt > 0) predictStress(dt);
    if (parallel()) halo_.refresh(f_); // the other processes' soil as it is at the evaluation
    {
        Stopwatch sw(times_.interactions);
        if (geom_.dim == 3)
            packState(pack3_, dt);
        else
            packState(pack2_, dt);
        const bool force = part != RatesPart::velocityGradient; // (the loads and pair stresses act on a)
        if (force) pairStressTensors(dt);
        // (the mean weight only while the pair-stress term runs: some particle has a tensor)
        if (kernelCorrection_ == 2 || (force && tensile_->removesMeanWeight() && nTensile_ > 0)) correctionPass();
        momentumSums(part);
        ratesTime_ = walls_.clock(); // the time of the walls' and the soil's positions
        if (force && !surfaceLoads_.empty()) surfaceLoads_.addTo(f_, ratesTime_);
        if (force && !tractions_.empty()) tractions_.addTo(f_, soilState(), ratesTime_);
    }
    if (dt > 0) unpredictStress();
    followBalance();
}

void SphCloud::followBalance() {
    if (balance_.afterEvaluation(times_.interactionThreads, times_.interactionWork, times_.constitutiveThreads))
        assignStressMembers();
}

template <int D> void SphCloud::packState(std::vector<PackedParticle<D>>& pack, double dt) {
    const long nSoil = static_cast<long>(f_.nSoil), nReal = static_cast<long>(f_.nSoil + f_.nWall);
    pack.resize(f_.size());
    forSoilRanges([&](int t, long b, long e) {
        for (long i = b; i < e; ++i) packOne(pack[i], i, dt);
        // walls, in even shares (their boundary models supply the rest); walls at rest keep theirs
        const long nWall = wallsPacked_ ? 0 : nReal - nSoil, T = static_cast<long>(ranges().size()) - 1;
        for (long i = nSoil + nWall * t / T; i < nSoil + nWall * (t + 1) / T; ++i) {
            PackedParticle<D>& p = pack[i];
            p = PackedParticle<D>{};
            p.setPos(f_.x[i]);
            p.setVel(f_.v[i]);
            p.m = f_.m[i];
        }
    });
    wallsPacked_ = true; // until a wall moves (moveWalls, evolve) or is removed
    for (std::size_t i = nReal; i < f_.imagesBegin(); ++i) packOne(pack[i], i, dt); // the halo: as soil
    for (std::size_t i = f_.imagesBegin(); i < f_.size(); ++i) { // in order: images of images follow their sources
        const PackedParticle<D>& s = pack[f_.imageSource[i]];
        const ImageTransform& T = images_.transformOf(f_, i);
        PackedParticle<D>& p = pack[i];
        p = s;
        p.setPos(f_.x[i]);
        p.setVel(T.mapVector(s.vel()));
        p.setP(T.mapTensor(s.P()));
    }
}

void SphCloud::pairStressTensors(double dt) {
    // R from the stress at the evaluation time (docs/theory.md Eq. 2.8); zero where it has none
    if (!tensile_->pairStressWeight()) return;
    R_.assign(f_.size(), SymmTensor{});
    std::vector<long> count(ranges().size(), 0);
    forSoilRanges([&](int t, long b, long e) {
        long k = 0;
        for (long i = b; i < e; ++i) // (the density of the packed records)
            k += tensile_->particleStress(f_.sigma[i], f_.rho[i] + dt * f_.drhodt[i], R_[i]);
        count[t] += k;
    });
    for (std::size_t i = f_.haloBegin(); i < f_.imagesBegin(); ++i) // the halo's from its own state
        tensile_->particleStress(f_.sigma[i], f_.rho[i] + dt * f_.drhodt[i], R_[i]);
    nTensile_ = 0;
    for (long k : count) nTensile_ += k;
    if (parallel()) nTensile_ = Pstream::sum(nTensile_); // (the mean weight's pass runs on all or none)
    images_.copyToImages(f_, R_, [](const ImageTransform& T, const SymmTensor& s) { return T.mapTensor(s); });
}

void SphCloud::correctionPass() {
    // B^-1 (kernelGradientCorrection full) and the mean pair-stress weight (removesMeanWeight)
    const bool inverse = kernelCorrection_ == 2; // else the mean weight alone
    const bool mean = tensile_->removesMeanWeight();
    if (inverse) Binv_.resize(f_.size());
    meanWeight_.resize(mean ? f_.size() : 0);
    const KernelTable* w = mean ? tensile_->pairStressWeight() : nullptr;
    std::vector<double>* m = mean ? &meanWeight_ : nullptr;
    const WallContacts walls = wallContacts();
    if (geom_.dim == 3)
        correctionMatrices<3>(f_, pack3_, nl_, ranges(), kernel_->table(), walls, Binv_, w, m, inverse);
    else
        correctionMatrices<2>(f_, pack2_, nl_, ranges(), kernel_->table(), walls, Binv_, w, m, inverse);
    if (parallel()) { // the halo's, from the processes that have their neighbours
        if (inverse) halo_.refreshField(f_, Binv_);
        if (mean) halo_.refreshField(f_, meanWeight_);
    }
    if (inverse)
        images_.copyToImages(f_, Binv_, [](const ImageTransform& T, const SymmTensor& s) { return T.mapTensor(s); });
    if (mean) images_.copyToImages(f_, meanWeight_, [](const ImageTransform&, double c) { return c; });
}

MomentumInput SphCloud::momentumInput(const WallContacts& walls, ParticleFields& out) const {
    MomentumInput in;
    in.f = &out;
    in.pack2 = &pack2_;
    in.pack3 = &pack3_;
    in.nl = &nl_;
    in.ranges = &ranges();
    in.dim = geom_.dim;
    in.kernelCorrection = kernelCorrection_;
    in.kernel = &kernel_->table();
    in.h = h_;
    in.gravity = gravity_;
    in.walls = &walls;
    // the pair-stress variant runs only while some particle has a tensor
    in.pairStressWeight = nTensile_ > 0 ? tensile_->pairStressWeight() : nullptr;
    in.R = R_.data();
    in.meanWeight = tensile_->removesMeanWeight() ? meanWeight_.data() : nullptr;
    in.Binv = Binv_.data();
    return in;
}

void SphCloud::momentumSums(RatesPart part) {
    const WallContacts walls = wallContacts();
    MomentumInput in = momentumInput(walls, f_);
    in.part = part == RatesPart::all ? ratesAll : part == RatesPart::force ? ratesForce : ratesVelocityGradient;
    times_.interactionThreads.resize(std::max<std::size_t>(times_.interactionThreads.size(), ranges().size() - 1), 0.0);
    times_.interactionWork.resize(times_.interactionThreads.size(), 0.0);
    in.timing.busy = &times_.interactionThreads;
    in.timing.work = &times_.interactionWork;
    in.timing.cost = balance_.costPrefix().size() == f_.nSoil + 1 ? balance_.costPrefix().data() : nullptr;
    viscosity_->momentumSums(in);
}

std::vector<std::string> SphCloud::evolve(double t, double dt) {
    checks_.boundsValid = false; // (the rebuild check stays: the step's first evaluation uses it)
    std::vector<std::string> removed = walls_.remove(t, f_);
    if (!removed.empty()) {
        nl_ = NeighbourList(); // force a rebuild
        checks_ = StepChecks{};
        wallsPacked_ = false;
        // rates read with a restart were evaluated without the walls that the run had removed
        // before that time (a restart reads every wall again): they still hold
        bool before = ratesFromRestart_;
        for (const std::string& w : removed) before = before && walls_.removeAt(w) + 1e-12 < t;
        if (!before) integrator_->stateChanged();
    }
    if (parallel() && rebuildAhead(dt)) rebuildParallel(); // migration at a step's start only
    walls_.startStep(t, dt);
    if (walls_.setTime(t + 0.5 * dt, f_)) wallsPacked_ = false; // prescribed motion at the step's middle
    if (tensile_->passesBeforeStep()) {
        ensureNeighbours();
        Stopwatch sw(times_.integration);
        const WallContacts walls = wallContacts();
        tensile_->beforeStep(NeighbourPass{f_, nl_, ranges(), *kernel_, walls, geom_.dim});
        integrator_->stateChanged();
    }
    integrator_->step(*this, dt);
    return removed;
}

std::string SphCloud::loopVariant() const {
    std::ostringstream s;
    s << geom_.dim << "-D, viscosity " << (viscosity_->active() ? "on" : "off") << ", walls " << walls_.size()
      << ", symmetry planes " << (images_.nBoundaries() - images_.nWrapping()) << ", periodic " << images_.nWrapping()
      << ", tensile instability " << tensile_->describe() << ", kernel gradient correction "
      << (kernelCorrection_ == 2  ? "full (velocity gradient and momentum)"
              : kernelCorrection_ ? "velocity gradient"
                                  : "off");
    return s.str();
}

SoilTractions::StateOf SphCloud::soilState() const {
    // the velocity the last rate evaluation used (the packed state), else the particle's own
    return [this](std::size_t i) {
        SoilParticle s;
        s.x = f_.x[i];
        s.x0 = f_.x0[i];
        if (geom_.dim == 3 && pack3_.size() > i)
            s.v = pack3_[i].vel();
        else if (geom_.dim == 2 && pack2_.size() > i)
            s.v = pack2_[i].vel();
        else
            s.v = f_.v[i];
        s.cp = soundSpeed_[f_.material[i]];
        s.cs = shearSpeed_[f_.material[i]];
        return s;
    };
}

} // namespace sgf
