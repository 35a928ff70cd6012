#pragma once
/*---------------------------------------------------------------------------*\
Description
    The particle cloud: soil particles, wall particles and images, the
    run-time selected submodels (kernel, integrator, artificial viscosity,
    tensile-instability remedy, per-material constitutive models, boundary
    models), and the operations the integrator drives. Built from
    constant/cloudProperties and the clouds of a time folder
    (lagrangian/<name>, lagrangian/walls). Its parts, a file or a class each:
        SphCloud.C           set-up, neighbours, the rate evaluation
        SphCloudStep.C       kick, drift, the stress updates the integrator drives
        SphCloudIO.C         the soil and wall data read and written
        CloudHealth.C        what the run's guards ask (RunGuards.H)
        walls/Walls          wall models and particles: motion, removal, loads, guard
        images/Images        symmetry and periodic images
        tractions/SoilTractions  boundaries that load the soil next to them (quiet)
        balance/ThreadBalance  the split of the particles among the threads
        StressSnapshot       stress and model state kept and put back
    The sums over neighbours are in src/sph (MomentumSums.H, CorrectionMatrix.H),
    run by the driver of src/particles/PairLoop.H.

Usage (constant/cloudProperties)
    kernel               { type cubicSpline; }
    smoothingLengthRatio 1.2;
    integrator           { type leapFrog; }
    artificialViscosity  { type monaghan; alpha 0.1; beta 0; }
    gravity              (0 -9.81 0);
    neighbourSkin        0.25;     // of the support radius
    forceCourant         0.25;     // dt <= forceCourant sqrt(h/|a|)
    densityFloor         0.1;      // rho >= 0.1 rho0: a particle alone among walls keeps a volume
                                   // (SphCloudStep.C, docs/theory.md §2); 0: no floor
    materials  { sand { type druckerPrager; rho 2650; K 0.7e6; nu 0.3; phi 19.8; } }
    boundaries { floor { type ghostParticles; } gate { type ghostParticles; removeAt 0.1; } }
    tensileInstability { type artificialStress; epsilon 0.3; n 4; }   // optional; default none
    kernelGradientCorrection yes;  // strain rate and spin exact for linear fields (Bonet & Lok 1999); default no
                                   // full: also the stress divergence (CorrectionMatrix.H);
                                   // its stable step is shorter (stableDeltaT)
\*---------------------------------------------------------------------------*/
#include "cloud/StressSnapshot.H"
#include "cloud/SurfaceLoads.H"
#include "cloud/balance/ThreadBalance.H"
#include "cloud/halo/Halo.H"
#include "cloud/images/Images.H"
#include "cloud/tractions/SoilTractions.H"
#include "cloud/walls/Walls.H"
#include "core/dictionary/Dictionary.H"
#include "io/CloudData.H"
#include "io/CloudGeometry.H"
#include "particles/NeighbourList.H"
#include "particles/ParticleFields.H"
#include "sph/PackedState.H"
#include "submodels/artificialViscosity/ArtificialViscosity.H"
#include "submodels/constitutiveModels/ConstitutiveModel.H"
#include "submodels/integrators/Integrator.H"
#include "submodels/kernels/Kernel.H"
#include "submodels/tensileInstability/TensileInstability.H"

#include <functional>
#include <memory>
#include <omp.h>
#include <string>
#include <vector>

namespace sgf {

/// Wall-clock seconds spent per phase.
struct PhaseTimes {
    double neighbour = 0, interactions = 0, constitutive = 0, integration = 0;
    std::vector<double> interactionThreads; ///< busy seconds of each thread in the pair loop
    std::vector<double> interactionWork; ///< modelled pair work each thread did (pairCostPrefix units)
    std::vector<double>
        constitutiveThreads; ///< busy seconds of each thread in the constitutive updates (they balance stressRanges_)
};

class SphCloud : public IntegrableSystem {
public:
    SphCloud(const std::string& name, const Dictionary& props, const CloudGeometry& geom, const CloudData& soil,
             const CloudData* walls);

    // ---- a parallel run (docs/parallel.md) ----
    /// Make this cloud one process's part of a parallel run: `partition` gives each process the soil
    /// in its part of the cuts; every process holds every wall particle. Collective. An InputError
    /// for what a parallel run does not do yet (symmetry and periodic images).
    /// `refit` (optional) fits new cuts to every process's soil (the decomposition's method): at a
    /// rebuild where some process holds more than (1 + maxImbalance) times the mean, the cuts are
    /// refitted and the particles migrate to them (counts, never timings: a run is reproducible).
    using Refit = std::function<Partition(const std::vector<Vec3>&)>;
    void setParallel(const Partition& partition, Refit refit = {}, double maxImbalance = 0.1);
    bool parallel() const { return partition_ != nullptr; }
    long nRebalances() const { return rebalances_; }
    const Halo& halo() const { return halo_; }
    long nMigrated() const { return migrated_; } ///< soil particles this process sent to others

    // ---- time stepping ----
    /// One step from time t over dt: the walls whose time has come are removed (their names are
    /// returned), the walls take the velocities of the step's middle, the tensile-instability
    /// remedy's pass runs, then the selected integrator.
    std::vector<std::string> evolve(double t, double dt);
    /// What the stable-step evaluation saw of the soil on its way (the run's guards, sphGeoFoam).
    struct Health {
        double vMax = 0; ///< largest speed [m/s]
        double kinetic = 0; ///< kinetic energy sum m |U|^2 / 2 [J] (per metre of depth in 2-D)
        bool finite = true; ///< every U and dU/dt finite and every rho positive
    };
    /// Largest stable step: min(courant h/(c+|v|), forceCourant sqrt(h/|a|)); with `kernelGradientCorrection
    /// full` c is scaled by sqrt(lambda_max(B^-1)) per particle. `limiter` says which; `health`
    /// (optional) gets the speed and finiteness of the same pass.
    double stableDeltaT(double courant, std::string& limiter, Health* health = nullptr) const;
    /// The default speed bound of a diverged run [m/s]: 10 sqrt(U0^2 + 2 |g| H + Uw^2), with U0 the
    /// fastest soil particle at the start, H the height of the start's soil and walls along
    /// gravity (plus a spacing) and Uw the fastest wall particle so far: ten times the speed that the start's
    /// kinetic energy, a fall from the top of the domain to its bottom and the walls' motion can give.
    double speedBound();
    /// The default kinetic energy bound of a diverged run [J]: 2 (K0 + E0 + W - W0) + 50 M Uw^2
    /// + 1e-12 sum m c^2, with K0, E0 and W0 the start's kinetic energy, elastic energy and work
    /// of gravity and surface loads (sum m g.(x - x0) + sum F.(x - x0)), W that work as last
    /// measured and M the soil's mass: twice what the energy balance allows the soil
    /// (K <= K0 + E0 + W - W0, less what it dissipates), plus a hundred times the kinetic energy
    /// of the soil moving with the fastest wall (walls do work too), plus the energy of
    /// round-off (waves of strain 1e-6). `update` measures W and the fastest wall anew (a pass
    /// over the particles): the guard asks for it only when the kinetic energy passes the bound
    /// of the last measurement, so W, which only the check needs, costs no step a pass.
    double kineticEnergyBound(bool update);
    /// The particle that trips a guard, as a sentence: the first with a non-finite or
    /// non-positive field, else the fastest ("particle 12 (origId 40) at (x y z): |U| = ...").
    std::string describeWorstParticle() const;
    /// The particle that sets the stable step of `limiter` ("Courant": the largest c + |U|,
    /// with its material's wave speed; "force": the largest |dU/dt|), as a sentence.
    std::string describeStableLimit(const std::string& limiter) const;
    /// The first soil or wall value that is not finite (or rho <= 0) in the state to write,
    /// as a sentence, or "" when all are finite (a full pass: for write times only).
    std::string findNonFinite() const;
    /// Materials whose particles' density (as setParticles wrote it) differs from their
    /// cloudProperties rho, a warning line each.
    std::vector<std::string> densityNotes() const;

    // ---- IntegrableSystem ----
    void computeRates() override { computeRatesAhead(0.0); }
    /// Rates at v, rho, sigma predicted dt ahead: v and rho in the packed neighbour records,
    /// sigma by the constitutive model (so the predicted stress is admissible), then restored.
    void computeRatesAhead(double dt) override { evaluateRates(dt, RatesPart::all); }
    void computeRatesPart(RatesPart part) override { evaluateRates(0.0, part); }
    void kick(double dt) override;
    void kickVelocity(double dt) override;
    void advanceDensityStress(double dt) override;
    void updateStress(double dt) override;
    void drift(double dt) override;
    void kickStressDrift(double dtKick, double dtDrift) override;
    void saveState() override;
    void restoreState() override;
    void keepMidpointStress() override;
    void updateStressSplit(double dt, bool midpoint) override;

    /// True when the rate fields hold an evaluation (computed, or read with a restart state).
    bool ratesValid() const { return ratesValid_; }

    // ---- output and restart ----
    /// State and last rates of the soil (U, sigma, rho, mass, material, origId, displacement,
    /// model state, dvdt, drhodt, strainRate, spin).
    CloudData soilData() const;
    CloudData wallsData() const;
    double integratorMemory() const { return integrator_->memory(); }
    void setIntegratorMemory(double m) { integrator_->setMemory(m); }

    // ---- access ----
    const std::string& name() const { return name_; }
    const ParticleFields& fields() const { return f_; }
    ParticleFields& fields() {
        checks_ = StepChecks{};
        wallsPacked_ = false;
        return f_;
    } // a change from outside: nothing gathered holds
    const CloudGeometry& geometry() const { return geom_; }
    int dim() const { return geom_.dim; }
    double h() const { return h_; }
    const PhaseTimes& times() const { return times_; }
    long nNeighbourBuilds() const { return nl_.nBuilds(); }
    /// Times a soil particle was put back out of a wall (PenetrationGuard.H).
    long nWallCorrections() const { return wallCorrections_; }
    long nDensityFloorHits() const { return densityFloorHits_; }
    double densityFloor() const { return densityFloorRatio_; }
    /// Particles in tension at the last evaluation (artificial stress only).
    long nTensile() const { return nTensile_; }
    /// Load that the soil puts on a wall (Walls::load: docs/theory.md Eq. 9.1).
    using WallLoad = Walls::Load;
    WallLoad wallLoad(int wallId, const Vec3& origin) const;
    /// Wall id of a wall name, or -1.
    int wallIndex(const std::string& wallName) const;
    /// The prescribed motion of wall `wallId` (WallMotion.H).
    const WallMotion& wallMotion(int wallId) const { return walls_.model(wallId).motion(); }
    /// Strain energy density integral sum_i (m_i/rho_i) sigma:eps_e/2 (linear-elastic estimate).
    double elasticEnergy() const;
    const Vec3& gravity() const { return gravity_; }
    /// The surface loads, a line each (for the banner).
    std::vector<std::string> surfaceLoadNotes() const { return surfaceLoads_.describe(); }
    /// The walls' warnings about risky settings (BoundaryModel::notes), for the banner.
    std::vector<std::string> wallNotes() const {
        std::vector<std::string> n = walls_.notes(), t = tractions_.notes();
        n.insert(n.end(), t.begin(), t.end());
        return n;
    }
    /// The energies of the soil now and the powers that change them at the last rate evaluation
    /// (its velocities, densities and stresses: EnergyPowers.C; functionObjects/energyBalance).
    /// The viscous power costs one more pass of the momentum sums without the viscosity, into a
    /// copy of the fields.
    struct EnergyPowers {
        double kinetic = 0, elastic = 0; ///< sum m v^2 / 2; the stored elastic energy (elasticEnergy)
        double gravity = 0; ///< sum m g . v
        double walls = 0; ///< the walls' power on the soil: sum over walls of -(load . v_wall + torque . omega)
        double loads = 0; ///< the surface loads': sum F(t) . v
        double quiet = 0, quietInput = 0; ///< the quiet boundaries' (SoilTractions::Power)
        double viscous = 0; ///< the artificial viscosity's: sum m a_visc . v (<= 0)
        double stress = 0; ///< the stress power sum V sigma : D (the internal work's rate)
    };
    EnergyPowers energyPowers() const;
    /// One-line description of the compiled loop variant (for the banner).
    std::string loopVariant() const;

private:
    struct Material {
        std::string name;
        std::unique_ptr<ConstitutiveModel> model;
        std::vector<int> members;
        std::vector<std::vector<int>> threadMembers; ///< members split by the constitutive ranges
    };
    const std::vector<long>& ranges() const { return balance_.ranges(); }
    /// Run body(thread, begin, end) on each thread's soil range, in one parallel region.
    template <class Body> void forSoilRanges(Body&& body);
    void readSoil(const CloudData& soil);
    void restoreModelState(const CloudData& soil); ///< the models' state written with the time folder
    void setupMaterials(const Dictionary& props);
    void setupBoundaries(const Dictionary& props, const CloudData* walls);
    void rebuildMembers();
    void assignStressMembers(); ///< threadMembers from the constitutive ranges
    void followBalance(); ///< after an evaluation: the thread balance, the members it moved
    /// The rates of `part` at v, rho, sigma predicted dt ahead (computeRatesAhead, computeRatesPart).
    void evaluateRates(double dt, RatesPart part);
    template <int D> void packState(std::vector<PackedParticle<D>>& pack, double dt);
    /// A soil (or halo) particle's record, v and rho predicted dt ahead with its rates.
    template <int D> void packOne(PackedParticle<D>& p, std::size_t i, double dt) const {
        const double rho = f_.rho[i] + dt * f_.drhodt[i];
        p.setPos(f_.x[i]);
        p.setVel(f_.v[i] + dt * f_.dvdt[i]);
        p.m = f_.m[i];
        p.rho = rho;
        p.vol = f_.m[i] / rho;
        p.c = soundSpeed_[f_.material[i]];
        p.setP((1.0 / (rho * rho)) * f_.sigma[i]);
    }
    void pairStressTensors(double dt);
    void correctionPass();
    void momentumSums(RatesPart part);
    /// The momentum sums' input, their rates written into `out` (f_, or a scratch copy of it).
    MomentumInput momentumInput(const WallContacts& walls, ParticleFields& out) const;
    mutable std::unique_ptr<ArtificialViscosity> inviscid_; ///< energyPowers' pass without the viscosity
    mutable ParticleFields energyScratch_; ///< its copy of the fields, which that pass overwrites
    /// Rebuild the lists when a particle moved too far; refresh the images (and the halo, unless
    /// the caller refreshes it after changing the soil's state: evaluateRates).
    void ensureNeighbours(bool refreshHalo = true);
    void rebuildNeighbours(); ///< the lists, images, tractions and thread balance anew
    /// A parallel run's rebuild: migration and halo first; collective, at a step's start only.
    void rebuildParallel();
    /// True on every process when some soil particle could move past half the skin within the next
    /// step of dt (its speed and acceleration now): the step starts with a rebuild.
    bool rebuildAhead(double dt) const;
    WallContacts wallContacts() const { return walls_.contacts(f_, 0.5 * geom_.spacing); }
    void predictStress(double dt);
    void unpredictStress();
    void moveWalls(double dt);
    /// What kickStressDrift gathers for the next step on its way through the particles, so that
    /// neither the stable step nor the rebuild check needs a pass (and a parallel region) of
    /// its own: the maxima of stableDeltaT and whether a particle moved past half the skin.
    /// Any other change of the state drops them (evolve, the rates, kick, drift, fields()).
    struct StepChecks {
        bool boundsValid = false; ///< cMax, aMax, vMax, finite are those of the state now
        double cMax = 0, aMax = 0, vMax = 0, kinetic = 0;
        bool finite = true;
        long held = 0; ///< kicks that held a density at the floor
        bool movedKnown = false; ///< moved answers needsRebuild for the positions now
        bool moved = false;
    };
    double signalSpeed(long i, bool corrected) const;
    long advanceRange(double dtKick, double dtDrift, long b, long e, bool guard, StepChecks& c);
    long kickRange(double dt, long b, long e);
    long densityRange(double dt, long b, long e, double* power);
    void countDensityFloor(long held); ///< adds to densityFloorHits_; a line the first time
    /// One particle's kick (v, rho: returns 1 if rho was held at the density floor) and drift
    /// (x, then out of a wall plane: returns 1 if put back).
    int kickOne(long i, double dt) {
        f_.v[i] += dt * f_.dvdt[i];
        return advanceDensityOne(i, dt);
    }
    int advanceDensityOne(long i, double dt) { // rho over dt: 1 if held at the density floor
        double& rho = f_.rho[i];
        rho += dt * f_.drhodt[i];
        const double floor = rhoFloor_[f_.material[i]];
        if (rho < floor) { // (a NaN is no less: the run's guard sees it)
            rho = floor;
            return 1;
        }
        return 0;
    }
    int driftOne(long i, double dt, bool guard) {
        f_.x[i] += dt * f_.v[i];
        return guard && walls_.guard().apply(f_.x[i], f_.v[i]) ? 1 : 0;
    }
    long driftRange(double dt, long b, long e, bool guard);
    void updateThreadStress(int t, double dt);
    void sizeStressTimers();
    void updateStressNoTimer(double dt);
    void measureStartScales(); ///< speedScale2_, energyScale_, soilMass_ (once)
    double loadWork() const; ///< W: the work of gravity and the surface loads since the particles were made
    double fastestWall(); ///< wallSpeedMax_, brought up to date

    std::string name_;
    CloudGeometry geom_;
    ParticleFields f_;
    std::unique_ptr<Kernel> kernel_;
    std::unique_ptr<Integrator> integrator_;
    std::unique_ptr<ArtificialViscosity> viscosity_;
    std::unique_ptr<TensileInstability> tensile_;
    std::vector<SymmTensor> R_; ///< pair-stress tensor per particle (tensileInstability)
    std::vector<double> meanWeight_; ///< mean pair-stress weight per particle (removesMeanWeight)
    long nTensile_ = 0; ///< particles with a pair-stress tensor (last evaluation)
    std::vector<SymmTensor> sigmaRotated_; ///< stress the split rotation term uses (Eq. 3-58, 3-59d)
    std::vector<Vec3> spinKept_;
    SurfaceLoads surfaceLoads_;
    std::vector<Material> materials_;
    std::vector<double> soundSpeed_; ///< per material
    std::vector<double> shearSpeed_; ///< per material: sqrt(G / rho0)
    Walls walls_;
    Images images_;
    SoilTractions tractions_;
    SoilTractions::StateOf soilState() const; ///< a soil particle at the evaluation time, for tractions_
    NeighbourList nl_;
    long wallCorrections_ = 0;
    double densityFloorRatio_ = 0.1; ///< densityFloor: rho >= this times rho0 of the particle's material
    std::vector<double> rhoFloor_; ///< per material: densityFloorRatio_ rho0
    long densityFloorHits_ = 0; ///< particle-steps held at the floor
    ThreadBalance balance_;
    std::vector<PackedParticle<2>> pack2_;
    std::vector<PackedParticle<3>> pack3_;
    StepChecks checks_;
    bool wallsPacked_ = false; ///< the walls' packed records hold their x, v, m (walls at rest: packed once)
    StressSnapshot predicted0_; ///< before the leap-frog stress prediction (restored after the rates)
    StressSnapshot saved0_; ///< saveState() of two-stage integrators
    Vec3 gravity_;
    std::unique_ptr<Partition> partition_; ///< a parallel run's cuts (null: serial)
    Refit refit_;
    double maxImbalance_ = 0.1;
    long rebalances_ = 0;
    void rebalanceIfNeeded(); ///< new cuts when the shares drifted (collective)
    Halo halo_;
    long migrated_ = 0;
    double h_ = 0, skin_ = 0, forceCourant_ = 0.25;
    double speedScale2_ = -1; ///< U0^2 + 2 |g| H of speedBound (set at the first call)
    double energyScale_ = -1; ///< K0 + E0 - W0 of kineticEnergyBound (set at the first call)
    double soilMass_ = 0, energyFloor_ = 0, loadWork_ = 0; ///< loadWork_: W of kineticEnergyBound, last measured
    double wallSpeedMax_ = 0; ///< fastest wall particle seen by speedBound
    bool ratesValid_ = false;
    bool ratesFromRestart_ = false; ///< the rates are those read with the state (no evaluation since)
    /// advanceDensityStress was the last stress update (kickDriftKick): D is of the step's middle,
    /// and sum V sigma : D before the update is stressPowerBefore_ (energyPowers averages it with after)
    bool midStepStress_ = false;
    double stressPowerBefore_ = 0;
    mutable bool stressPowerWanted_ = false; ///< set by the first energyPowers: from then on the sum is taken
    double ratesTime_ = 0; ///< time of the last rate evaluation (of the loads and tractions in it)
    int kernelCorrection_ = 0; ///< 0 no, 1 the velocity gradient, 2 also the momentum equation
    std::vector<SymmTensor> Binv_; ///< B^-1 per particle (kernelCorrection_ 2)
    PhaseTimes times_;
    // saved state for two-stage integrators
    std::vector<Vec3> v0_;
    std::vector<double> rho0_;
};

} // namespace sgf

namespace sgf {

template <class Body> void SphCloud::forSoilRanges(Body&& body) {
    const std::vector<long>& r = ranges();
    const int T = static_cast<int>(r.size()) - 1;
#pragma omp parallel num_threads(T)
    for (int t = omp_get_thread_num(); t < T; t += omp_get_num_threads()) body(t, r[t], r[t + 1]);
}

} // namespace sgf
