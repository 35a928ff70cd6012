#pragma once
/*---------------------------------------------------------------------------*\
Description
    Quiet (non-reflecting) boundary of Lysmer & Kuhlemeyer (1969), as the
    study applies it (Section 4.5; docs/theory.md §8.5): no ghost particles;
    the soil particles of the outermost `layers` rows next to the plane get
    the viscous tractions of dashpots normal and tangential to it,
        t = -rho cp (v_n) n - rho cs (v - v_n n),   v_n = v . n,
    over their tributary area A_i = V_i / (layers dx) (the particle's volume
    V_i = m_i / rho_i spread over the rows: a lattice particle's face dx in
    2-D, dx^2 in 3-D). As a force per unit mass, rho V_i / m_i = 1, so
        a_i = -(cp v_n n + cs (v - v_n n)) / (layers dx),
    whatever the density. cp = sqrt((K + 4G/3)/rho0) and cs = sqrt(G/rho0)
    are the particle's material's small-strain speeds, or given. Exact for a
    plane wave at normal incidence. In the continuum it reflects 0.06 % of the
    energy of a P wave at 30 degrees from the normal and 5 % at 60 (SV: 2 and
    11 %; docs/theory.md (8.7)); tutorials/waveReflection measures it.

    An incoming motion (optional): the velocity v_i(t) of a wave coming up
    through the boundary (the free field's upgoing wave, half an outcrop
    record: Joyner & Chen 1975). The traction is then that of the dashpots
    on v - 2 v_i: the wave enters and what comes back leaves.

Usage
    right  { type quiet; point (2 0 0); normal (-1 0 0); }     // normal into the soil
    bottom
    {
        type     quiet;
        point    (0 -2 0);
        normal   (0 1 0);
        cp 1963; cs 993;             // optional (default: from each particle's material)
        layers   1;                  // rows carrying the traction
        incoming { type record; file "constant/motions/H1.txt"; deltaT 0.01; direction (1 0 0); scale 0.5; }
    }

    | keyword  | meaning                                                 | default       |
    | point    | a point on the boundary plane                           | -             |
    | normal   | its normal, into the soil                               | -             |
    | cp, cs   | P- and S-wave speeds of the dashpots [m/s]              | the material's |
    | layers   | rows of particles that carry the traction (>= 1)        | 1             |
    | incoming | the upgoing wave's velocity: a motion (RecordMotion.H)  | none          |
\*---------------------------------------------------------------------------*/
#include "submodels/boundaryModels/BoundaryModel.H"
#include "submodels/boundaryModels/RecordMotion.H"

#include <memory>

namespace sgf {

class Quiet : public BoundaryModel {
public:
    Quiet(const Dictionary& d, const std::string& name, double dx);
    bool hasParticles() const override { return false; }
    bool loadsSoil() const override { return true; }
    double soilDistance(const Vec3& x) const override { return dot(x - p_, n_); }
    double soilReach() const override { return reach_; }
    Vec3 soilAcceleration(const SoilParticle& s, double t) const override;
    Vec3 soilInputAcceleration(const SoilParticle& s, double t) const override;
    std::vector<std::string> notes() const override;
    /// A free surface above moves at up to twice the incoming wave's speed.
    double incomingSpeed() const override { return incoming_ ? 2 * incoming_->peakVelocity() : 0.0; }
    void checkSoil(const std::vector<Vec3>& x, std::size_t nSoil, double reach, const Dictionary& d) const override;

private:
    /// The dashpots' acceleration for a velocity u relative to the boundary.
    Vec3 dashpots(const SoilParticle& s, const Vec3& u) const;
    Vec3 p_, n_;
    double cp_ = 0, cs_ = 0; ///< 0: the particle's material's
    double reach_ = 0, layerWidth_ = 0; ///< rows within reach_ = layers dx; width layers dx
    std::shared_ptr<const RecordMotion> incoming_;
};

} // namespace sgf
