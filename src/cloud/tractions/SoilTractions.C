#include "cloud/tractions/SoilTractions.H"

#include <algorithm>

namespace sgf {

void SoilTractions::add(std::unique_ptr<BoundaryModel> model, const Dictionary& d, const ParticleFields& f,
                        double reach) {
    model->checkSoil(model->loadsByStartPosition() ? f.x0 : f.x, f.nSoil, reach, d);
    models_.push_back(std::move(model));
    candidates_.emplace_back();
}

std::vector<std::string> SoilTractions::notes() const {
    std::vector<std::string> all;
    for (const auto& m : models_)
        for (auto& line : m->notes()) all.push_back(std::move(line));
    return all;
}

double SoilTractions::incomingSpeed() const {
    double u = 0;
    for (const auto& m : models_) u = std::max(u, m->incomingSpeed());
    return u;
}

void SoilTractions::rebuild(const ParticleFields& f, double pad) {
    for (std::size_t b = 0; b < models_.size(); ++b) {
        auto& c = candidates_[b];
        c.clear();
        const double reach = models_[b]->soilReach() + pad;
        const auto& x = at(*models_[b], f);
        for (std::size_t i = 0; i < f.nSoil; ++i)
            if (models_[b]->soilDistance(x[i]) < reach) c.push_back(i);
    }
}

void SoilTractions::addTo(ParticleFields& f, const StateOf& state, double t) const {
    for (std::size_t b = 0; b < models_.size(); ++b) {
        const BoundaryModel& m = *models_[b];
        const auto& x = at(m, f);
        for (std::size_t i : candidates_[b])
            if (m.soilDistance(x[i]) < m.soilReach()) f.dvdt[i] += m.soilAcceleration(state(i), t);
    }
}

SoilTractions::Power SoilTractions::power(const ParticleFields& f, const StateOf& state, double t) const {
    Power p;
    for (std::size_t b = 0; b < models_.size(); ++b) {
        const BoundaryModel& m = *models_[b];
        const auto& x = at(m, f);
        for (std::size_t i : candidates_[b]) {
            if (!(m.soilDistance(x[i]) < m.soilReach())) continue;
            const SoilParticle s = state(i);
            p.total += f.m[i] * dot(m.soilAcceleration(s, t), s.v);
            p.input += f.m[i] * m.soilInputPower(s, t);
        }
    }
    return p;
}

Vec3 SoilTractions::force(const ParticleFields& f, const StateOf& state, double t) const {
    Vec3 F;
    for (std::size_t b = 0; b < models_.size(); ++b) {
        const BoundaryModel& m = *models_[b];
        const auto& x = at(m, f);
        for (std::size_t i : candidates_[b])
            if (m.soilDistance(x[i]) < m.soilReach()) F += f.m[i] * m.soilAcceleration(state(i), t);
    }
    return F;
}

} // namespace sgf
