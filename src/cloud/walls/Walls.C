#include "cloud/walls/Walls.H"

#include <cmath>
#include <stdexcept>

namespace sgf {

namespace {
/// r rotated by |w| dt about the direction of w (Rodrigues).
Vec3 rotate(const Vec3& r, const Vec3& w, double dt) {
    const double wm = mag(w);
    if (!(wm > 0)) return r;
    const Vec3 k = (1.0 / wm) * w;
    const double th = wm * dt, c = std::cos(th), s = std::sin(th);
    return c * r + s * cross(k, r) + ((1 - c) * dot(k, r)) * k;
}
} // namespace

void Walls::setup(const Dictionary& b, const std::vector<std::string>& names, double dx, const CloudData* walls,
                  ParticleFields& f) {
    names_ = names;
    for (const auto& wname : names_) {
        if (!b.isDict(wname)) b.error("", "no boundary model for wall '" + wname + "' (made by setParticles)");
        auto model = BoundaryModel::New(b.subDict(wname), wname, dx);
        if (!model->hasParticles())
            b.error(wname,
                    "wall '" + wname +
                        "' has particles: use ghostParticles or repulsive (or another wall model: "
                        "sphGeoFoam -list boundaries)");
        velocity_.push_back(model->motion().velocity());
        omega_.push_back(model->motion().angularVelocityAt(0.0));
        models_.push_back(std::move(model));
    }
    removed_.assign(models_.size(), 0);
    atRest_.assign(models_.size(), 0);
    if (walls && walls->size() > 0) {
        const std::size_t nw = walls->size();
        const auto& wid = requireField(walls->findLabel("wallId"), nw, "wallId");
        const auto& wn = requireField(walls->findVector("wallNormal"), nw, "wallNormal");
        const auto& wd = requireField(walls->findScalar("wallDistance"), nw, "wallDistance");
        const auto& wm = requireField(walls->findScalar("mass"), nw, "mass");
        for (std::size_t k = 0; k < nw; ++k) {
            if (wid[k] < 0 || wid[k] >= static_cast<long>(models_.size()))
                throw InputError("wall particle " + std::to_string(k) + " has wallId " + std::to_string(wid[k]) +
                                 " outside the wall list");
            const std::size_t i =
                f.append(walls->positions[k], wm[k], 0.0, static_cast<int>(wid[k]), -1 - static_cast<long>(k));
            const WallMotion& mo = models_[wid[k]]->motion(); // a wall particle moves with its wall
            f.v[i] = velocity_[wid[k]] +
                (mo.rotates() ? cross(omega_[wid[k]], walls->positions[k] - mo.rotationOrigin()) : Vec3{});
            normal_.push_back(wn[k]);
            distance_.push_back(wd[k]);
        }
        f.nWall = nw;
        // a wall none of whose particles has a normal (a polygon region) has no plane. A few
        // particles without one (on a cylinder's axis) are fine: with distance 0 their ghosts
        // take the wall's velocity, far from the soil
        std::vector<char> hasNormal(models_.size(), 0), hasParticles(models_.size(), 0);
        for (std::size_t k = 0; k < nw; ++k) {
            hasParticles[wid[k]] = 1;
            if (mag2(wn[k]) > 0) hasNormal[wid[k]] = 1;
        }
        for (std::size_t w = 0; w < models_.size(); ++w)
            models_[w]->checkParticles(!hasParticles[w] || hasNormal[w], b.subDict(names_[w]));
        if (auto* ids = walls->findLabel("origId"))
            for (std::size_t k = 0; k < nw; ++k) f.origId[f.nSoil + k] = (*ids)[k];
    }
    rebuildGuard(f);
}

int Walls::index(const std::string& name) const {
    for (std::size_t w = 0; w < names_.size(); ++w)
        if (names_[w] == name && !removed_[w]) return static_cast<int>(w);
    return -1;
}

double Walls::removeAt(const std::string& name) const {
    for (std::size_t w = 0; w < names_.size(); ++w)
        if (names_[w] == name) return models_[w]->removeAt();
    return -1;
}

std::vector<std::string> Walls::notes() const {
    std::vector<std::string> all;
    for (const auto& w : models_) {
        if (const RecordMotion* r = w->motion().record()) all.push_back("wall " + w->name() + ": " + r->describe());
        for (auto& line : w->notes()) all.push_back(std::move(line));
    }
    return all;
}

void Walls::rebuildGuard(const ParticleFields& f) {
    // the walls whose model asks for it (a repulsive wall keeps particles out by its own force;
    // the guard knows planes only)
    std::vector<char> skip(models_.size(), 0);
    for (std::size_t w = 0; w < models_.size(); ++w) skip[w] = removed_[w] || !models_[w]->guardsPenetration();
    guard_.build(f.x, f.nSoil, normal_, distance_, f.material, static_cast<int>(models_.size()), skip);
    for (std::size_t w = 0; w < models_.size(); ++w) guard_.setVelocity(static_cast<int>(w), velocity_[w]);
}

std::vector<std::string> Walls::remove(double time, ParticleFields& f) {
    std::vector<std::string> removed;
    bool due = false; // (asked every step: nothing to allocate while no wall is due)
    for (std::size_t w = 0; w < models_.size(); ++w)
        due = due || (!removed_[w] && time + 1e-12 >= models_[w]->removeAt());
    if (!due) return removed;
    std::vector<char> keep(f.nSoil + f.nWall, 1);
    bool any = false;
    for (std::size_t w = 0; w < models_.size(); ++w) {
        if (removed_[w] || time + 1e-12 < models_[w]->removeAt()) continue;
        removed_[w] = 1;
        removed.push_back(models_[w]->name());
        for (std::size_t k = 0; k < f.nWall; ++k)
            if (f.material[f.nSoil + k] == static_cast<int>(w)) {
                keep[f.nSoil + k] = 0;
                any = true;
            }
    }
    if (any) {
        std::vector<Vec3> n2;
        std::vector<double> d2;
        for (std::size_t k = 0; k < f.nWall; ++k)
            if (keep[f.nSoil + k]) {
                n2.push_back(normal_[k]);
                d2.push_back(distance_[k]);
            }
        f.compact(keep);
        normal_ = std::move(n2);
        distance_ = std::move(d2);
        rebuildGuard(f);
    }
    return removed;
}

bool Walls::setTime(double t, ParticleFields& f) {
    bool changed = false;
    for (std::size_t w = 0; w < models_.size(); ++w) {
        const WallMotion& mo = models_[w]->motion();
        if (mo.rampsRotation() || mo.timeDependent()) changed = true; // their velocities change
        if (mo.rampsRotation()) {
            // omega of this step; the particles' velocities follow, so a restart sees what the
            // uninterrupted run saw
            omega_[w] = mo.angularVelocityAt(t);
            for (std::size_t k = 0; k < f.nWall; ++k)
                if (f.material[f.nSoil + k] == static_cast<int>(w))
                    f.v[f.nSoil + k] = velocity_[w] + cross(omega_[w], f.x[f.nSoil + k] - mo.rotationOrigin());
        }
        if (!mo.timeDependent()) continue;
        velocity_[w] = mo.velocityAt(t);
        guard_.setVelocity(static_cast<int>(w), velocity_[w]);
        if (mo.rotates()) continue; // move sets omega x r + velocity
        for (std::size_t k = 0; k < f.nWall; ++k)
            if (f.material[f.nSoil + k] == static_cast<int>(w)) f.v[f.nSoil + k] = velocity_[w];
    }
    return changed;
}

bool Walls::move(double dt, ParticleFields& f, const NeighbourList& nl) {
    // prescribed motion; a wall at rest is passed over once its particles have been set at rest
    const std::vector<Vec3>& xBuild = nl.positionsAtBuild();
    const double lim2 = nl.rebuildDistance2();
    movedFar_ = false; // (a wall that does not move keeps the answer of the last check)
    bool anyMoving = false;
    std::vector<Vec3> shift(models_.size()); // each wall's translation over dt
    for (std::size_t w = 0; w < models_.size(); ++w) {
        const WallMotion& mo = models_[w]->motion();
        shift[w] = mo.translation(clock_, dt, velocity_[w]);
        anyMoving = anyMoving || !atRest_[w] || mo.rotates() || mag2(velocity_[w]) > 0 || mag2(shift[w]) > 0;
    }
    clock_ += dt;
    for (std::size_t k = 0; anyMoving && k < f.nWall; ++k) {
        const std::size_t i = f.nSoil + k;
        const int w = f.material[i];
        const WallMotion& mo = models_[w]->motion();
        if (mo.rotates()) { // rigid rotation about the axis through the origin by |omega| dt (Rodrigues)
            const Vec3 r = f.x[i] - mo.rotationOrigin();
            const Vec3 r1 = rotate(r, omega_[w], dt);
            f.x[i] = mo.rotationOrigin() + r1 + shift[w];
            f.v[i] = velocity_[w] + cross(omega_[w], r1);
            normal_[k] = rotate(normal_[k], omega_[w], dt);
        } else {
            f.x[i] += shift[w];
            f.v[i] = velocity_[w];
        }
        if (i < xBuild.size() && mag2(f.x[i] - xBuild[i]) > lim2) movedFar_ = true;
    }
    for (std::size_t w = 0; w < models_.size(); ++w) {
        if (mag2(shift[w]) > 0) guard_.translate(static_cast<int>(w), shift[w]);
        atRest_[w] = !models_[w]->motion().rotates() && !(mag2(velocity_[w]) > 0) && !models_[w]->motion().record();
    }
    return anyMoving;
}

WallContacts Walls::contacts(const ParticleFields& f, double dMin) const {
    WallContacts c;
    for (const auto& m : models_) c.models.push_back(m.get());
    c.particles.x = f.x.data();
    c.particles.v = f.v.data();
    c.particles.m = f.m.data();
    c.particles.normal = normal_.data();
    c.particles.distance = distance_.data();
    c.particles.begin = static_cast<long>(f.nSoil);
    c.particles.dMin = dMin;
    c.particles.dt = stepDt_;
    c.wallOf = f.material.data();
    return c;
}

Walls::Load Walls::load(int wallId, const Vec3& origin, const ParticleFields& f, const NeighbourList& nl,
                        const KernelTable& F, const std::vector<long>& ranges, const std::vector<SymmTensor>* Binv,
                        double dMin) const {
    Load load;
    const long nSoil = static_cast<long>(f.nSoil);
    const long wallBegin = nSoil, wallEnd = nSoil + static_cast<long>(f.nWall);
    for (long j = wallBegin; j < wallEnd; ++j)
        if (f.material[j] == wallId) {
            ++load.nParticles;
            load.centroid += f.x[j];
        }
    if (load.nParticles == 0) return load;
    load.centroid = (1.0 / static_cast<double>(load.nParticles)) * load.centroid;
    if (nl.nCentres() != f.nSoil) return load; // no neighbour lists yet: no load
    const bool corrected = Binv && Binv->size() == f.size();
    const WallContacts walls = contacts(f, dMin);
    std::vector<Vec3> force(nSoil), torque(nSoil); // per soil particle, summed in order below
    std::vector<WallBuffers> buffers(threadCount(ranges));
    const Vec3* x = f.x.data();
    forEachCentre<3>(
        nl, ranges, [x](long j) -> const Vec3& { return x[j]; }, F.rc2, wallBegin, wallEnd,
        [&](long i, const PairRanges& nb) {
            bool mine = false; // (only this wall's neighbours count)
            for (int q = nb.soilEnd; q < nb.wallEnd && !mine; ++q) mine = f.material[nb.j[q]] == wallId;
            if (!mine) return;
            ContactCentre c;
            c.x = f.x[i];
            c.v = f.v[i];
            c.rho = f.rho[i];
            c.P = (1.0 / (f.rho[i] * f.rho[i])) * f.sigma[i];
            if (corrected) c.Binv = &(*Binv)[i];
            Vec3 fi, ti;
            auto add = [&](int q, const Vec3& onSoil) { // the force on soil particle i from j
                const long j = nb.j[q];
                fi -= onSoil;
                ti += cross(f.x[j] - origin, -1.0 * onSoil);
            };
            WallBuffers& buf = buffers[nb.thread];
            gatherWallContacts(walls, c, nb, buf);
            for (int q = nb.soilEnd; q < nb.wallEnd; ++q) {
                const long j = nb.j[q];
                const int k = q - nb.soilEnd;
                if (f.material[j] != wallId) continue;
                if (buf.acts[k] & WallBuffers::partner) {
                    const Vec3 r = f.x[i] - f.x[j];
                    const WallPartner& s = buf.partners[k];
                    const double mmF = f.m[i] * f.m[j] * F(nb.r2[q]);
                    add(q,
                        corrected ? mmF * (dot(c.P, dot(*c.Binv, r)) + dot(s.P, dot(s.Binv, r)))
                                  : mmF * dot(c.P + s.P, r));
                }
                if (buf.acts[k] & WallBuffers::push) add(q, f.m[i] * buf.pushes[k]);
            }
            force[i] = fi;
            torque[i] = ti;
        });
    for (long i = 0; i < nSoil; ++i) {
        load.force += force[i];
        load.torque += torque[i];
    }
    return load;
}

} // namespace sgf
