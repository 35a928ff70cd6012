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

    A moving frame (optional `motion`, a translation as a wall's: WallMotion.H):
    the dashpots' far ends move with it, so they act on v - v_w(t) (- 2 v_i),
    and a rigid-body motion with the frame is not damped. The side walls of a
    shaking-table box made quiet move with the table (the study's 4.5.3). A
    moving boundary loads the particles that started within its reach
    (their initial positions x0: the soil beside it rides with the frame).
    Of the power a . v the dashpots give a particle, with u = v - v_w,
        D(u - 2 v_i) . v = D(u) . u  -  D(2 v_i) . u  +  D(u - 2 v_i) . v_w,
    the first is what they absorb (<= 0), the second the incoming wave's
    input and the third the moving frame's work: both input.

    The static free field (optional `freeField`): a quiet boundary that
    replaces a wall must also carry the soil's static stress, or the soil
    spreads out through it. The geostatic stress of level ground,
        sigma_v = -rho0 |g| (surface - z0),  sigma_h = K0 sigma_v
    (z0 the particle's initial height along -g), as setParticles' geostatic
    initial stress, gives the traction t = -sigma . n on the same rows; per
    unit mass |g| (surface - z0) (K0 n_h + (n . up) up) / (layers dx).
    It is a prescribed load: its work counts as input.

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
    back                             // a shaking box's side wall made quiet (tutorials/modelSlope)
    {
        type      quiet;
        point     (1.5 0 0);
        normal    (-1 0 0);
        motion    { type record; file "constant/motions/H1.txt"; deltaT 0.01; direction (1 0 0); }
        freeField { gravity (0 -9.81 0); K0 0.82; surface 0.351; }
    }

    | keyword  | meaning                                                 | default       |
    | point    | a point on the boundary plane                           | -             |
    | normal   | its normal, into the soil                               | -             |
    | cp, cs   | P- and S-wave speeds of the dashpots [m/s]              | the material's |
    | layers   | rows of particles that carry the traction (>= 1)        | 1             |
    | incoming | the upgoing wave's velocity: a motion (RecordMotion.H)  | none          |
    | motion, velocity | the frame's translation (WallMotion.H)          | at rest       |
    | freeField | { gravity; K0; surface [m along -g] } static traction  | none          |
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
    bool loadsByStartPosition() const override { return moving_; }
    double soilReach() const override { return reach_; }
    Vec3 soilAcceleration(const SoilParticle& s, double t) const override;
    double soilInputPower(const SoilParticle& s, double t) const override;
    std::vector<std::string> notes() const override;
    /// A free surface above moves at up to twice the incoming wave's speed.
    double incomingSpeed() const override;
    void checkSoil(const std::vector<Vec3>& x, std::size_t nSoil, double reach, const Dictionary& d) const override;

private:
    /// The dashpots' acceleration for a velocity u relative to the boundary.
    Vec3 dashpots(const SoilParticle& s, const Vec3& u) const;
    /// The frame's velocity (zero at rest).
    Vec3 frameVelocity(double t) const { return moving_ ? motion_.velocityAt(t) : Vec3{}; }
    /// Twice the incoming wave's velocity (zero for none).
    Vec3 incoming2(double t) const { return incoming_ ? 2.0 * incoming_->velocityAt(t) : Vec3{}; }
    /// The free field's static traction per unit mass at the particle's initial height.
    Vec3 freeFieldAcceleration(const SoilParticle& s) const;
    void readFreeField(const Dictionary& f);
    Vec3 p_, n_;
    double cp_ = 0, cs_ = 0; ///< 0: the particle's material's
    double reach_ = 0, layerWidth_ = 0; ///< rows within reach_ = layers dx; width layers dx
    std::shared_ptr<const RecordMotion> incoming_;
    bool moving_ = false;
    bool freeField_ = false;
    Vec3 up_; ///< -g / |g|
    double g_ = 0, K0_ = 0, surface_ = 0;
};

} // namespace sgf
