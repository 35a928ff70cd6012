#pragma once
/*---------------------------------------------------------------------------*\
Description
    The boundaries without particles that load the soil next to them
    (BoundaryModel::loadsSoil: the quiet boundary), and the soil particles
    each may load: those within its reach plus the neighbour skin, found
    again at every neighbour build, so that an evaluation costs the
    boundary's particles only. Their accelerations are added to the rates
    after the SPH sums; the power they exchange with the soil is measured
    for the energy balance (functionObjects/energyBalance).
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "particles/ParticleFields.H"
#include "submodels/boundaryModels/BoundaryModel.H"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sgf {

class SoilTractions {
public:
    /// A boundary model that loads soil (entry d of `boundaries`): checked against the soil.
    void add(std::unique_ptr<BoundaryModel> model, const Dictionary& d, const ParticleFields& f, double reach);
    bool empty() const { return models_.empty(); }
    std::vector<std::string> notes() const;
    /// The largest BoundaryModel::incomingSpeed of the boundaries (0: none carries a motion).
    double incomingSpeed() const;
    /// The candidates of each boundary: soil within its reach plus `pad`.
    void rebuild(const ParticleFields& f, double pad);

    /// The state a boundary sees of soil particle i (its velocity at the evaluation time).
    using StateOf = std::function<SoilParticle(std::size_t i)>;
    /// Add each boundary's acceleration at time t to f.dvdt.
    void addTo(ParticleFields& f, const StateOf& state, double t) const;
    /// The power the boundaries exchange with the soil now: total (sum m a . v, negative when
    /// they absorb) and the part of it their incoming motions put in.
    struct Power {
        double total = 0, input = 0;
    };
    Power power(const ParticleFields& f, const StateOf& state, double t) const;
    /// Their total force on the soil now, sum m a.
    Vec3 force(const ParticleFields& f, const StateOf& state, double t) const;

private:
    /// The positions boundary m measures its reach in: current, or start (loadsByStartPosition).
    static const std::vector<Vec3>& at(const BoundaryModel& m, const ParticleFields& f) {
        return m.loadsByStartPosition() ? f.x0 : f.x;
    }
    std::vector<std::unique_ptr<BoundaryModel>> models_;
    std::vector<std::vector<std::size_t>> candidates_; ///< per boundary
};

} // namespace sgf
