// The soil's energies and the powers that change them, for the energy balance (SphCloud.H:
// EnergyPowers; functionObjects/energyBalance; docs/theory.md §13).
#include "cloud/SphCloud.H"
#include "core/Pstream/Pstream.H"
#include "sph/MomentumSums.H"

namespace sgf {

SphCloud::EnergyPowers SphCloud::energyPowers() const {
    EnergyPowers e;
    const long n = static_cast<long>(f_.nSoil);
    stressPowerWanted_ = true; // (the steps from now on take the mid-step stress power, kickDriftKick)
    // the powers at the last rate evaluation: its velocities, density and stress (the packed state)
    const SoilTractions::StateOf state = soilState();
    const bool packed = ratesValid_ && (geom_.dim == 3 ? pack3_.size() : pack2_.size()) >= f_.nSoil;
    std::vector<Vec3> v(f_.nSoil);
    double kinetic = 0, gravity = 0, stress = 0;
#pragma omp parallel for reduction(+ : kinetic, gravity, stress) schedule(static)
    for (long i = 0; i < n; ++i) {
        kinetic += 0.5 * f_.m[i] * mag2(f_.v[i]);
        double rho = f_.rho[i];
        SymmTensor P = (1.0 / (rho * rho)) * f_.sigma[i];
        v[i] = f_.v[i];
        if (packed && geom_.dim == 3)
            v[i] = pack3_[i].vel(), rho = pack3_[i].rho, P = pack3_[i].P();
        else if (packed)
            v[i] = pack2_[i].vel(), rho = pack2_[i].rho, P = pack2_[i].P();
        gravity += f_.m[i] * dot(gravity_, v[i]);
        stress += f_.m[i] * rho * ddot(P, f_.strainRate[i]); // V sigma : D with V = m / rho, sigma = rho^2 P
    }
    if (midStepStress_) { // D of the step's middle (kickDriftKick): the stress of the middle, (sigma^n + sigma^{n+1})/2
        double after = 0;
#pragma omp parallel for reduction(+ : after) schedule(static)
        for (long i = 0; i < n; ++i) after += (f_.m[i] / f_.rho[i]) * ddot(f_.sigma[i], f_.strainRate[i]);
        stress = 0.5 * (stressPowerBefore_ + after);
    }
    e.kinetic = kinetic, e.gravity = gravity, e.stress = stress;
    e.elastic = elasticEnergy();
    bool inviscidRates = false; // energyScratch_.dvdt: the rates without the viscosity
    if (viscosity_->active() && ratesValid_) {
        // the sums once more without the viscosity, into a copy of the fields: a_visc = a - a_inviscid
        if (!inviscid_) inviscid_ = ArtificialViscosity::New(Dictionary::fromString("type none;", "energyPowers"));
        energyScratch_ = f_;
        const WallContacts walls = wallContacts();
        inviscid_->momentumSums(momentumInput(walls, energyScratch_));
        if (!surfaceLoads_.empty()) surfaceLoads_.addTo(energyScratch_, ratesTime_); // as computeRatesAhead adds them
        if (!tractions_.empty()) tractions_.addTo(energyScratch_, state, ratesTime_);
        double viscous = 0;
        for (long i = 0; i < n; ++i) viscous += f_.m[i] * dot(f_.dvdt[i] - energyScratch_.dvdt[i], v[i]);
        e.viscous = viscous;
        inviscidRates = true;
    }
    // the walls' power: a single moving wall's is v_wall times the whole force the walls put on
    // the soil, sum m a - M g - the loads' and tractions' forces (every pair term between soil and
    // wall in it; the soil's own pairs cancel), but without the viscous pairs: their power on the
    // soil is in e.viscous already (so a from the inviscid sums); with several moving walls each
    // wall's load (Walls::load: the stress pairs only) times its velocity
    int moving = 0;
    for (int w = 0; w < static_cast<int>(walls_.size()); ++w) {
        const WallMotion& mo = walls_.model(w).motion();
        moving += mag2(mo.velocityAt(ratesTime_)) > 0 || mag2(mo.angularVelocityAt(ratesTime_)) > 0;
    }
    for (int w = 0; w < static_cast<int>(walls_.size()); ++w) {
        const WallMotion& mo = walls_.model(w).motion();
        const Vec3 u = mo.velocityAt(ratesTime_), omega = mo.angularVelocityAt(ratesTime_);
        if (mag2(u) == 0 && mag2(omega) == 0) continue;
        if (moving == 1 && mag2(omega) == 0 && ratesValid_) {
            Vec3 F;
            const std::vector<Vec3>& a = inviscidRates ? energyScratch_.dvdt : f_.dvdt;
            for (long i = 0; i < n; ++i) F += f_.m[i] * (a[i] - gravity_);
            F -= surfaceLoads_.empty() ? Vec3{} : surfaceLoads_.force(ratesTime_);
            F -= tractions_.empty() ? Vec3{} : tractions_.force(f_, state, ratesTime_);
            if (parallel()) { // every process's soil
                std::vector<double> s{F.x, F.y, F.z};
                Pstream::sum(s);
                F = {s[0], s[1], s[2]};
            }
            e.walls += dot(F, u);
            continue;
        }
        const WallLoad l = wallLoad(w, mo.rotationOrigin());
        e.walls -= dot(l.force, u) + dot(l.torque, omega);
    }
    if (!surfaceLoads_.empty()) e.loads = surfaceLoads_.power(v, ratesTime_);
    if (!tractions_.empty()) {
        const SoilTractions::Power q = tractions_.power(f_, state, ratesTime_);
        e.quiet = q.total, e.quietInput = q.input;
    }
    if (parallel()) { // the sums of every process's soil (e.walls is: its loads are reduced already)
        std::vector<double> s{e.kinetic, e.elastic, e.gravity, e.loads, e.quiet, e.quietInput, e.viscous, e.stress};
        Pstream::sum(s);
        e.kinetic = s[0], e.elastic = s[1], e.gravity = s[2], e.loads = s[3];
        e.quiet = s[4], e.quietInput = s[5], e.viscous = s[6], e.stress = s[7];
    }
    return e;
}

} // namespace sgf
