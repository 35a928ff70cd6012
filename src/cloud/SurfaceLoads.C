// Pressure loads on a free surface; see SurfaceLoads.H.
#include "cloud/SurfaceLoads.H"

#include <cmath>
#include <sstream>

namespace sgf {

SurfaceLoads::SurfaceLoads(const Dictionary& d, const ParticleFields& f, double dx, int dim) {
    for (const auto& name : d.keys()) {
        if (!d.isDict(name)) d.error(name, "expected a load sub-dictionary '" + name + " { type pressure; ... }'");
        const Dictionary& l = d.subDict(name);
        l.checkKeywords({"type", "p", "normal", "min", "max"});
        l.getWord("type", {"pressure"});
        const double p = l.get<double>("p");
        Vec3 n = l.get<Vec3>("normal");
        if (!(mag(n) > 0)) l.error("normal", "the normal is zero");
        n = (1.0 / mag(n)) * n;
        const Vec3 lo = l.get<Vec3>("min"), hi = l.get<Vec3>("max");
        const double area = std::pow(dx, dim - 1);
        long count = 0;
        for (std::size_t i = 0; i < f.nSoil; ++i) {
            const Vec3& x = f.x0[i];
            bool in = true;
            for (int e = 0; e < dim; ++e) in = in && x[e] >= lo[e] && x[e] <= hi[e];
            if (!in) continue;
            particle_.push_back(i);
            force_.push_back((-p * area) * n);
            ++count;
        }
        if (count == 0) l.error("min", "no soil particle starts inside the box of load '" + name + "'");
        std::ostringstream s;
        s << "surface load '" << name << "': pressure " << p << " Pa on " << count << " particles (" << count * area
          << (dim == 3 ? " m^2)" : " m^2 per m)");
        notes_.push_back(s.str());
    }
}

void SurfaceLoads::addTo(ParticleFields& f) const {
    for (std::size_t k = 0; k < particle_.size(); ++k) {
        const std::size_t i = particle_[k];
        f.dvdt[i] += (1.0 / f.m[i]) * force_[k];
    }
}

double SurfaceLoads::work(const ParticleFields& f) const {
    double w = 0;
    for (std::size_t k = 0; k < particle_.size(); ++k) w += dot(force_[k], f.x[particle_[k]] - f.x0[particle_[k]]);
    return w;
}

} // namespace sgf
