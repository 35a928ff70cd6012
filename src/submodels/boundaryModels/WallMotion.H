#pragma once
/*---------------------------------------------------------------------------*\
Description
    The prescribed motion of a wall made of particles (any wall model): a
    translation velocity, constant or a table in time (piecewise linear, held
    beyond its ends), and a rigid rotation about an axis, reached linearly
    over a ramp time; or a translation driven by an acceleration record or a
    sine sweep (`motion`, RecordMotion.H). The wall's particles move with it (cloud/walls/Walls.H);
    what the motion means for the soil next to the wall is the wall model's
    (a ghost's velocity, GhostParticles.H).

Usage (in a wall's entry of `boundaries`)
    velocity (0 -0.01 0);                                        // constant
    velocity table ((0 (0 0 0)) (0.1 (0 -0.02 0)) (10 (0 -0.02 0)));
    rotation { origin (0 0 0); axis (0 0 1); omega 2; rampTime 0.05; }
    motion   { type record; file "constant/motions/H1.txt"; deltaT 0.01; direction (1 0 0); }

    | keyword  | meaning                                                   | default |
    | velocity | translation [m/s], a vector or `table ((t (vx vy vz)) ...)` | (0 0 0) |
    | rotation | { origin; axis; omega [rad/s]; rampTime [s] } rigid rotation | none    |
    | motion   | { type record|sineSweep; ... } (RecordMotion.H), not with velocity | none |
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "core/primitives/Vec3.H"
#include "submodels/boundaryModels/RecordMotion.H"

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

namespace sgf {

class WallMotion {
public:
    WallMotion() = default;
    /// Reads `velocity` and `rotation` of a wall's dictionary (both optional).
    explicit WallMotion(const Dictionary& d);
    /// The keywords it reads (for a model's checkKeywords).
    static std::vector<std::string> keywords() { return {"velocity", "rotation", "motion"}; }

    /// Translation velocity at the start (a table's first value).
    const Vec3& velocity() const { return velocity_; }
    /// Translation velocity at time t (the table's, linear between its points).
    Vec3 velocityAt(double t) const;
    /// True when the velocity changes with time (a table, a record).
    bool timeDependent() const { return times_.size() > 1 || record_; }
    /// The translation since time 0 (the velocity's exact integral; a record's displacement).
    Vec3 displacementAt(double t) const;
    /// The translation's acceleration at t (zero for a constant velocity; a table's slope).
    Vec3 accelerationAt(double t) const;
    /// The record or sweep that drives the wall, or null.
    const RecordMotion* record() const { return record_.get(); }
    /// The wall's translation from time t0 over dt: exact for a record; dt * velocity else.
    Vec3 translation(double t0, double dt, const Vec3& velocity) const {
        return record_ ? record_->displacementAt(t0 + dt) - record_->displacementAt(t0) : dt * velocity;
    }
    /// Rigid rotation (omega == 0: none).
    bool rotates() const { return omega_ != 0.0; }
    bool rampsRotation() const { return rampTime_ > 0; }
    /// Angular velocity vector at time t (ramped over rampTime).
    Vec3 angularVelocityAt(double t) const {
        const double f = rampTime_ > 0 ? std::clamp(t / rampTime_, 0.0, 1.0) : 1.0;
        return (f * omega_) * axis_;
    }
    const Vec3& rotationOrigin() const { return origin_; }

private:
    void readTable(const Dictionary& d, const TokenList& t);
    Vec3 velocity_;
    double omega_ = 0; ///< rotation rate [rad/s]
    double rampTime_ = 0; ///< time to reach omega_ [s]
    Vec3 axis_{0, 0, 1}, origin_;
    std::vector<double> times_; ///< velocity table
    std::vector<Vec3> values_;
    std::shared_ptr<const RecordMotion> record_;
};

} // namespace sgf
