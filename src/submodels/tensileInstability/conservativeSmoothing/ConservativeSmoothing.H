#pragma once
/*---------------------------------------------------------------------------*\
Description
    Conservative smoothing (Randles & Libersky 1996; docs/theory.md Eq. 2.11, study
    App. B): at the start of every step the soil's velocity and density are
    relaxed towards their neighbour average,
        v_i <- v_i + alpha sum_j (2 m_j / (rho_i + rho_j)) (v_j - v_i) W_ij
        rho_i <- rho_i + alpha sum_j (2 m_j / (rho_i + rho_j)) (rho_j - rho_i) W_ij
    over soil neighbours, symmetry images and wall particles as their
    boundary models make them partners (WallContacts.H): a ghost takes part
    with the velocity it has in the momentum sums (Zhu's no-slip or free-slip
    value, GhostParticles.H) and the soil particle's density, so a clamped
    end stays clamped; a repulsive wall particle takes no part. (Leaving the walls out pulls the
    particles at a clamp towards the free-moving ones above: a clamped beam
    then swings as if pinned, at twice its period.) Between soil particles
    the pair weight m_i m_j / rhobar_ij W_ij is symmetric: momentum is
    conserved except for what the walls take.
    It needs no artificial viscosity (App. B), but dissipates: the study
    measures 4.5 % damping of a free cantilever against 0.5 % for artificial
    stress.

    With `linearCorrection yes` only the part of the velocity difference that
    the velocity gradient does not explain is smoothed,
        v_j - v_i - 1/2 (L_i + L_j)(x_j - x_i)     (L from the last evaluation),
    so a linear velocity field is left alone everywhere, also at free surfaces
    and walls, where the plain average is one-sided and damps it. What is
    smoothed is the particle-scale part: the odd-even and tensile modes. The
    residual is antisymmetric in i, j, so momentum is still conserved. Use
    it with kernelGradientCorrection, which makes L exact for linear fields at
    surfaces too.

Usage
    tensileInstability { type conservativeSmoothing; alpha 0.05; linearCorrection no; }

    | keyword          | meaning                                          | default |
    | alpha            | relaxation coefficient (< 0.5)                   | 0.05    |
    | linearCorrection | smooth only what the velocity gradient does not  | no      |
    |                  | explain (keeps linear fields exactly)            |         |
\*---------------------------------------------------------------------------*/
#include "submodels/tensileInstability/TensileInstability.H"

#include <vector>

namespace sgf {

class ConservativeSmoothing : public TensileInstability {
public:
    explicit ConservativeSmoothing(const Dictionary& d);
    std::string describe() const override;
    double alpha() const { return alpha_; }

    /// Smooth v and rho of the soil [0, nSoil), each thread over its range of centres.
    bool passesBeforeStep() const override { return true; }
    void beforeStep(const NeighbourPass& pass) override;

private:
    /// 1/2 (L_i + L_j) d, L the velocity gradient of the last evaluation.
    static Vec3 gradientTimes(const ParticleFields& f, int i, int j, const Vec3& d);
    template <int D> void smooth(const NeighbourPass& pass);
    double alpha_ = 0.05;
    bool linear_ = false;
    std::vector<Vec3> dv_;
    std::vector<double> drho_;
};

} // namespace sgf
