#pragma once
/*---------------------------------------------------------------------------*\
Description
    The walls of a cloud: the boundary model of each wall made of particles
    by setParticles (by wall id), and what the cloud does with their
    particles whatever the model: their prescribed motion (WallMotion.H: the
    velocity of each step, the drift, rotation), their removal at a time,
    the loads the soil puts on them, the penetration guard of the walls whose
    model asks for one (PenetrationGuard.H), and the contacts that every pair
    sum uses (sph/WallContacts.H). The wall particles themselves are stored
    with the soil's (ParticleFields: [nSoil, nSoil + nWall)); their normals
    and plane distances are kept here.
\*---------------------------------------------------------------------------*/
#include "cloud/walls/PenetrationGuard.H"
#include "core/dictionary/Dictionary.H"
#include "io/CloudData.H"
#include "particles/NeighbourList.H"
#include "particles/ParticleFields.H"
#include "sph/WallContacts.H"
#include "submodels/boundaryModels/BoundaryModel.H"
#include "submodels/kernels/Kernel.H"

#include <memory>
#include <string>
#include <vector>

namespace sgf {

class Walls {
public:
    /// The wall models of `names` (entries of `boundaries` b) and their particles (may be null),
    /// appended to f.
    void setup(const Dictionary& b, const std::vector<std::string>& names, double dx, const CloudData* particles,
               ParticleFields& f);
    std::size_t size() const { return models_.size(); }
    /// Wall id of a wall name (not removed), or -1.
    int index(const std::string& name) const;
    const std::vector<std::string>& names() const { return names_; }
    /// Warnings of the models (BoundaryModel::notes).
    std::vector<std::string> notes() const;

    // ---- the step ----
    /// Remove the walls whose time has come (f compacted); returns their names.
    std::vector<std::string> remove(double time, ParticleFields& f);
    /// The velocities of the coming step from the walls' motions (t: the step's middle);
    /// true when a wall particle's velocity changed.
    bool setTime(double t, ParticleFields& f);
    /// The time at the step's start: a wall driven by a record moves by its displacement from
    /// here, over the moves of the step (their dt add up); dt: the step (a wall friction's stick
    /// limit, WallParticles::dt).
    void startStep(double t, double dt) {
        clock_ = t;
        stepDt_ = dt;
    }
    /// The time of the walls' positions (the step's start, advanced by each move).
    double clock() const { return clock_; }
    /// The model of wall `wallId` (its motion: record(), velocityAt ...).
    const BoundaryModel& model(int wallId) const { return *models_[static_cast<std::size_t>(wallId)]; }
    /// The removal time of wall `name`, removed or not (-1: no such wall).
    double removeAt(const std::string& name) const;
    /// Move the wall particles over dt; true when one moved. `movedFar` says whether one moved past
    /// half the skin since the last neighbour build.
    bool move(double dt, ParticleFields& f, const NeighbourList& nl);
    bool movedFar() const { return movedFar_; }
    const PenetrationGuard& guard() const { return guard_; }

    // ---- the pair sums ----
    /// The contacts of the walls for the particles f now (dMin: floor of a soil particle's distance).
    WallContacts contacts(const ParticleFields& f, double dMin) const;

    // ---- loads ----
    /// Load that the soil puts on a wall (docs/theory.md Eq. 9.1, the study's Eq. 3-62...3-64): the
    /// reaction of the pair forces, f_j = -sum_i m_i m_j (sigma_i/rho_i^2 + P_j) . grad_i W_ij
    /// with the partner P_j the wall model makes of the wall particle (a ghost's stress is its soil
    /// partner's), less the pushes of a pushing wall; with Binv (`kernelGradientCorrection full`)
    /// the corrected pair force. Summed over the wall's particles in particle order (the same bits
    /// on any thread count); torque about `origin`.
    struct Load {
        Vec3 force, torque;
        long nParticles = 0;
        Vec3 centroid;
    };
    Load load(int wallId, const Vec3& origin, const ParticleFields& f, const NeighbourList& nl, const KernelTable& F,
              const std::vector<long>& ranges, const std::vector<SymmTensor>* Binv, double dMin) const;

    // ---- output ----
    const std::vector<Vec3>& normals() const { return normal_; }
    const std::vector<double>& distances() const { return distance_; }

private:
    void rebuildGuard(const ParticleFields& f);
    double clock_ = 0; ///< time of the walls' positions (startStep, then each move)
    double stepDt_ = 0; ///< the step being taken (startStep)
    std::vector<std::unique_ptr<BoundaryModel>> models_; ///< by wall id
    std::vector<std::string> names_;
    std::vector<char> removed_;
    std::vector<Vec3> velocity_, omega_; ///< by wall id: translation and angular velocity of the step
    std::vector<char> atRest_; ///< by wall id: at rest, its particles already set so (move skips them)
    std::vector<Vec3> normal_; ///< per wall particle
    std::vector<double> distance_;
    PenetrationGuard guard_;
    bool movedFar_ = false;
};

} // namespace sgf
