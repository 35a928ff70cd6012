#pragma once
/*---------------------------------------------------------------------------*\
Description
    Ghost (dummy) wall particles (Libersky 1993; Zhu 1999; Bui et al. 2008),
    docs/theory.md §8.1. Several layers of fixed particles take part in the soil
    particles' sums. For the pair (soil A, ghost B) the ghost carries A's stress
    and density and the velocity (Eq. 3-60, 3-61)
        noSlip:   vB = (1 - beta) vA + beta vWall
        freeSlip: the same for the wall-normal component; tangential vB = vA
    with beta = min(betaMax, 1 + dB/dA), dA, dB the distances of A and B to
    the wall plane (dB stored per ghost by setParticles as wallDistance).
    Stress: noSlip ghosts carry sigma_A (Bui et al. 2008); freeSlip ghosts carry
    the mirror image R sigma_A R, R = I - 2nn, so the wall takes no shear
    traction. (Copying sigma_A unmirrored at a free-slip wall feeds shear back
    into the wall particles and grows without bound: measured, see the
    granularColumn2D README.)
    Two velocities (energy consistency, docs/theory.md §8.1). A ghost that
    carries sigma_A doubles A's stress in the pair force, so the momentum
    equation's wall term is 2 sigma_A . G_A / rho (G_A the sum of the ghosts'
    kernel gradients); with vB = (1 - beta) vA the velocity gradient's wall
    term is -beta vA (x) G_A, and the power the two exchange with the soil,
    (2 - beta) V_A vA . sigma_A . G_A, is zero only at beta = 2. Carrying
    (beta - 1) sigma_A instead would balance the power but not a uniform
    stress. So the ghost has two velocities:
      - in the continuity equation and the velocity gradient the mirror
        (gradientVelocity mirror, the default): vB = 2 vWall - vA (noSlip;
        freeSlip: the wall-normal part only), beta = 2 for every ghost, the
        adjoint of the stress term whatever betaMax is;
      - in the dissipative terms (the artificial viscosity, the velocity
        smoothing) Zhu's extrapolation above, which can take energy out but
        not put it in.
    `gradientVelocity extrapolated` uses Zhu's velocity in every sum (the
    formulation before); with betaMax 1 (vB = vWall) an elastic solid at rest
    then gains energy from round-off, whatever the time step (betaMax 1.5 kept
    it at rest over the test's 1.2 s). tests/regression/ghostWallStability.sh
    measures both.

Usage
    floor { type ghostParticles; slip noSlip; betaMax 1.5; gradientVelocity mirror; removeAt 1e30; }
    piston { type ghostParticles; slip noSlip; velocity (0 -0.01 0); }   // a wall that moves
    footing                                                                // a velocity history:
    {                                                                      // piecewise linear,
        type ghostParticles;                                               // held beyond the ends
        velocity table ((0 (0 0 0)) (0.1 (0 -0.02 0)) (10 (0 -0.02 0)));
    }

    | keyword  | meaning                          | default |
    | slip     | noSlip or freeSlip               | noSlip  |
    | betaMax  | cap of beta (Zhu et al.) in the dissipative terms | 1.5 |
    | gradientVelocity | mirror or extrapolated: the ghost velocity in the continuity
    |          | equation and the velocity gradient (Description: Two velocities);
    |          | extrapolated with betaMax below 1.5 lets a solid at rest grow noise
    |          | from round-off (the solver warns)                  | mirror |
    | removeAt | time at which the wall vanishes  | never   |
    | rotation | { origin (x y z); axis (ax ay az); omega w; rampTime tr; } rigid rotation
    |          | at w rad/s about the axis through origin (a vane blade), reached linearly
    |          | over tr s (default 0: at once); each particle moves on its circle and
    |          | its ghosts take its velocity omega x r                   | none    |
    | velocity | translation velocity of the wall [m/s], a vector or `table ((t (vx vy vz)) ...)`;
    |          | its particles move with it and the ghosts' no-slip velocity is
    |          | taken from it (WallMotion.H)                       | (0 0 0) |

    Contact (BoundaryModel.H): a ghost is a partner in every SPH sum of the
    soil particle, with the two velocities above, the soil particle's density and
    sound speed, the volume m_B / rho_A, and A's stress (noSlip) or its mirror
    (freeSlip), likewise the artificial stress and the kernel correction.
    Planar walls that do not rotate keep the soil out of their plane
    (cloud/walls/PenetrationGuard.H). A wall made from a region (its particles
    carry no wall normal) needs `slip noSlip; betaMax 1;`: its ghosts then take
    the wall's velocity in the viscosity (and the mirror in the gradient).
\*---------------------------------------------------------------------------*/
#include "core/primitives/Vec3.H"
#include "submodels/boundaryModels/BoundaryModel.H"

#include <algorithm>
#include <vector>

namespace sgf {

class GhostParticles : public BoundaryModel {
public:
    GhostParticles(const Dictionary& d, const std::string& name, double dx);
    bool hasParticles() const override { return true; }
    /// A warning for extrapolated noSlip ghosts with betaMax below 1.5 (Description: Two velocities).
    std::vector<std::string> notes() const override;
    bool partners(const ContactCentre& a, const WallParticles& w, const int* j, int n, WallPartner* out) const override;
    /// Planar walls that do not rotate.
    bool guardsPenetration() const override { return !motion_.rotates() && planar_; }
    /// A wall without a plane (made from a region) needs noSlip and betaMax 1.
    void checkParticles(bool planar, const Dictionary& d) override;

    /// Velocity of ghost B seen by soil particle A (n: unit wall normal into the soil).
    static Vec3 ghostVelocity(const Vec3& vA, const Vec3& vWall, const Vec3& n, double dA, double dB, double betaMax,
                              bool noSlip, double dMin) {
        const double beta = std::min(betaMax, 1.0 + dB / std::max(dA, dMin));
        if (noSlip) return (1.0 - beta) * vA + beta * vWall;
        const double vnA = dot(vA, n), vnW = dot(vWall, n);
        return vA + ((1.0 - beta) * vnA + beta * vnW - vnA) * n;
    }

    /// The mirror velocity of ghost B (beta = 2): 2 vWall - vA, or for freeSlip its wall-normal part.
    static Vec3 mirrorVelocity(const Vec3& vA, const Vec3& vWall, const Vec3& n, bool noSlip) {
        if (noSlip) return 2.0 * vWall - vA;
        return vA + 2.0 * (dot(vWall, n) - dot(vA, n)) * n;
    }

private:
    bool noSlip_;
    bool mirrorGradient_ = true; ///< gradientVelocity mirror
    double betaMax_;
    bool planar_ = true; ///< set by checkParticles
};

} // namespace sgf
