#include "cloud/SphCloud.H"
#include "core/Pstream/Pstream.H"
#include "core/primitives/Stopwatch.H"
#include "sph/CorrectionMatrix.H"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace sgf {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
} // namespace

long SphCloud::kickRange(double dt, long b, long e) {
    long held = 0;
    for (long i = b; i < e; ++i) held += kickOne(i, dt);
    return held;
}

long SphCloud::densityRange(double dt, long b, long e, double* power) {
    // (with `power`, on the way: sum V sigma : D before the update, the first half of the step's
    // stress power; only once an energy balance has asked for the powers)
    long held = 0;
    if (!power) {
        for (long i = b; i < e; ++i) held += advanceDensityOne(i, dt);
        return held;
    }
    double p = 0;
    for (long i = b; i < e; ++i) {
        p += (f_.m[i] / f_.rho[i]) * ddot(f_.sigma[i], f_.strainRate[i]);
        held += advanceDensityOne(i, dt);
    }
    *power += p;
    return held;
}

void SphCloud::countDensityFloor(long held) {
    // The density floor (cloudProperties densityFloor, docs/theory.md §2). A particle that has only
    // walls and images of itself round it, sliding along a wall or leaving it, loses density
    // through the walls' term of the continuity equation, m_B (v_A - v_B) . grad W, with no
    // soil partner to balance it, and at zero density its volume m/rho and sigma/rho^2 are
    // infinite. The flows' own particles stay far above the floor (the thinnest fronts of the
    // granular tutorials reach about 0.43 rho0).
    if (held > 0 && densityFloorHits_ == 0)
        std::printf(
            "Cloud %s: a particle reached the density floor (densityFloor %g: rho >= %g rho0 of its material) and is held "
            "there; the run's summary counts such steps\n",
            name_.c_str(), densityFloorRatio_, densityFloorRatio_);
    densityFloorHits_ += held;
}

void SphCloud::updateThreadStress(int t, double dt) {
    // thread t's members of each material (its constitutive range), timed for the balance
    const double a0 = wallClock();
    for (auto& m : materials_)
        if (!m.threadMembers[t].empty()) m.model->correctStress(f_, m.threadMembers[t], dt);
    times_.constitutiveThreads[t] += wallClock() - a0;
}

void SphCloud::sizeStressTimers() {
    times_.constitutiveThreads.resize(std::max<std::size_t>(times_.constitutiveThreads.size(), ranges().size() - 1),
                                      0.0);
}

void SphCloud::kick(double dt) {
    Stopwatch sw(times_.integration);
    checks_.boundsValid = false;
    std::vector<long> threadHeld(ranges().size(), 0);
    forSoilRanges([&](int t, long b, long e) { threadHeld[t] += kickRange(dt, b, e); });
    long held = 0;
    for (long h : threadHeld) held += h;
    countDensityFloor(held);
}

void SphCloud::kickVelocity(double dt) {
    Stopwatch sw(times_.integration);
    checks_.boundsValid = false;
    forSoilRanges([&](int, long b, long e) {
        for (long i = b; i < e; ++i) f_.v[i] += dt * f_.dvdt[i];
    });
}

void SphCloud::advanceDensityStress(double dt) {
    // rho and sigma over dt with the rates of the last evaluation (kickDriftKick: the step's middle)
    {
        Stopwatch sw(times_.integration);
        checks_.boundsValid = false;
        std::vector<long> threadHeld(ranges().size(), 0);
        std::vector<double> threadPower(ranges().size(), 0.0);
        forSoilRanges([&](int t, long b, long e) {
            threadHeld[t] += densityRange(dt, b, e, stressPowerWanted_ ? &threadPower[t] : nullptr);
        });
        long held = 0;
        stressPowerBefore_ = 0;
        for (std::size_t t = 0; t < threadHeld.size(); ++t) held += threadHeld[t], stressPowerBefore_ += threadPower[t];
        countDensityFloor(held);
    }
    updateStress(dt);
    midStepStress_ = stressPowerWanted_; // (until the first energyPowers the sum was not taken)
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
    midStepStress_ = false;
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

void SphCloud::predictStress(double dt) {
    Stopwatch sw(times_.constitutive);
    // the snapshot and the update in one parallel region: each thread keeps and then updates
    // the particles of its constitutive range (a material's members of thread t lie in it).
    // sigma is kept whole (walls and images too), so that unpredictStress can swap it back
    const std::size_t n = f_.nSoil;
    predicted0_.size(f_, f_.sigma.size());
    sizeStressTimers();
    forSoilRanges([&](int t, long, long) {
        predicted0_.copyFrom(f_, balance_.stressRanges()[t],
                             balance_.stressRanges()[t + 1]); // the particles this thread updates
        if (t == 0) std::copy(f_.sigma.begin() + n, f_.sigma.end(), predicted0_.sigma.begin() + n);
        updateThreadStress(t, dt);
    });
}

void SphCloud::unpredictStress() {
    Stopwatch sw(times_.constitutive);
    // the state before the prediction back by exchanging the arrays, not copying them: the
    // snapshot holds the predicted values until the next prediction overwrites them
    predicted0_.swapWith(f_);
}

void SphCloud::moveWalls(double dt) {
    if (walls_.move(dt, f_, nl_)) wallsPacked_ = false;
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
    const bool guard = !walls_.guard().planes().empty();
    std::vector<long> threadHits(ranges().size(), 0);
    forSoilRanges([&](int t, long b, long e) { threadHits[t] += driftRange(dt, b, e, guard); });
    for (long h : threadHits) wallCorrections_ += h;
}

void SphCloud::kickStressDrift(double dtKick, double dtDrift) {
    // kick, updateStress and drift in one parallel region: every step of it is per particle, so
    // the result is that of the three calls. The kick and drift (v, rho, x: one pass, which also
    // gathers the next step's checks) work on the thread's pair-loop range and the update (sigma
    // and the model state, from the rates) on its constitutive range: different fields, so the
    // two ranges need not agree
    const double t0 = wallClock();
    midStepStress_ = false;
    moveWalls(dtDrift);
    const bool guard = !walls_.guard().planes().empty();
    std::vector<long> threadHits(ranges().size(), 0);
    std::vector<StepChecks> threadChecks(ranges().size());
    sizeStressTimers();
    const double stress0 = times_.constitutiveThreads[0]; // thread 0's share splits the region between the timers
    double masterTotal = 0;
    forSoilRanges([&](int t, long b, long e) {
        const double a0 = wallClock();
        threadHits[t] += advanceRange(dtKick, dtDrift, b, e, guard, threadChecks[t]);
        updateThreadStress(t, dtKick); // (reads the rates and sigma: neither x, v nor rho)
        if (t == 0) masterTotal = wallClock() - a0;
    });
    const double masterStress = times_.constitutiveThreads[0] - stress0;
    for (long h : threadHits) wallCorrections_ += h;
    // the next step's stable step and rebuild check (max and or: the same for any split)
    checks_ = StepChecks{};
    checks_.boundsValid = true;
    checks_.movedKnown = nl_.nBuilds() > 0 && nl_.positionsAtBuild().size() >= f_.nSoil + f_.nWall;
    checks_.moved = walls_.movedFar();
    long held = 0;
    for (const StepChecks& c : threadChecks) {
        held += c.held;
        checks_.cMax = std::max(checks_.cMax, c.cMax);
        checks_.aMax = std::max(checks_.aMax, c.aMax);
        checks_.vMax = std::max(checks_.vMax, c.vMax);
        checks_.kinetic += c.kinetic;
        checks_.finite = checks_.finite && c.finite;
        checks_.moved = checks_.moved || c.moved;
    }
    countDensityFloor(held);
    const double total = wallClock() - t0;
    const double stress = masterTotal > 0 ? total * masterStress / masterTotal : 0.0;
    times_.constitutive += stress;
    times_.integration += total - stress;
}

void SphCloud::saveState() {
    Stopwatch sw(times_.integration);
    const std::size_t n = f_.nSoil;
    v0_.assign(f_.v.begin(), f_.v.begin() + n);
    rho0_.assign(f_.rho.begin(), f_.rho.begin() + n);
    saved0_.size(f_);
    forSoilRanges([&](int, long b, long e) { saved0_.copyFrom(f_, b, e); });
}

void SphCloud::restoreState() {
    Stopwatch sw(times_.integration);
    checks_.boundsValid = false;
    std::copy(v0_.begin(), v0_.end(), f_.v.begin());
    std::copy(rho0_.begin(), rho0_.end(), f_.rho.begin());
    forSoilRanges([&](int, long b, long e) { saved0_.restoreTo(f_, b, e); });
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
    long hits = 0, held = 0;
    bool bad = false; // a NaN fails every comparison: !(x < inf) catches it with inf itself
    for (long i = b; i < e; ++i) {
        held += kickOne(i, dtKick);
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
    s.held = held;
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
    if (Pstream::parallel()) { // every process takes the same step and sees the same health
        cMax = Pstream::max(cMax);
        aMax = Pstream::max(aMax);
        vMax = Pstream::max(vMax);
        kinetic = Pstream::sum(kinetic);
        finite = !Pstream::any(!finite);
    }
    if (health) *health = Health{vMax, kinetic, finite};
    const double dtC = cMax > 0 ? courant * h_ / cMax : 1e30;
    const double dtF = aMax > 0 ? forceCourant_ * std::sqrt(h_ / aMax) : 1e30;
    limiter = dtC <= dtF ? "Courant" : "force";
    return std::min(dtC, dtF);
}

} // namespace sgf
