// Wall (ghost) particles: layers behind each wall plane on the soil lattice.
#include "caseSetup/CaseSetupDetail.H"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace sgf::caseSetupDetail {

namespace {

/// Points hashed in cells of size h; near(x, r) finds one within r (r <= h).
class PointGrid {
public:
    explicit PointGrid(double h) : h_(h) {}
    void add(const Vec3& x, std::size_t id) { cells_[key(x)].emplace_back(x, id); }
    /// Id of a point closer than r to x, or -1.
    long near(const Vec3& x, double r) const {
        for (int ox = -1; ox <= 1; ++ox)
            for (int oy = -1; oy <= 1; ++oy)
                for (int oz = -1; oz <= 1; ++oz) {
                    auto it = cells_.find(key(x + h_ * Vec3(ox, oy, oz)));
                    if (it == cells_.end()) continue;
                    for (const auto& p : it->second)
                        if (mag(p.first - x) < r) return static_cast<long>(p.second);
                }
        return -1;
    }

private:
    std::int64_t key(const Vec3& x) const {
        const auto ix = static_cast<std::int64_t>(std::floor(x.x / h_)) & 0x1fffff;
        const auto iy = static_cast<std::int64_t>(std::floor(x.y / h_)) & 0x1fffff;
        const auto iz = static_cast<std::int64_t>(std::floor(x.z / h_)) & 0x1fffff;
        return (ix << 42) | (iy << 21) | iz;
    }
    double h_;
    std::unordered_map<std::int64_t, std::vector<std::pair<Vec3, std::size_t>>> cells_;
};

} // namespace

void buildWalls(const Dictionary& d, int dim, double scale, const Candidates& lattice, double defaultDensity,
                ParticleBudget& budget, ParticleSetup& s) {
    if (!d.found("walls")) return;
    const Dictionary& walls = d.subDict("walls");
    const double dx = s.dx;
    const double tol = 1e-6 * dx;
    const double tooClose = 0.5 * dx * (1 - 1e-6);

    // soil bounding box (cell faces): default wall extent
    Vec3 slo = s.soil.x.front(), shi = s.soil.x.front();
    for (const Vec3& x : s.soil.x)
        for (int e = 0; e < 3; ++e) {
            slo[e] = std::min(slo[e], x[e]);
            shi[e] = std::max(shi[e], x[e]);
        }
    slo -= 0.5 * dx * Vec3(1, 1, 1);
    shi += 0.5 * dx * Vec3(1, 1, 1);

    PointGrid soilGrid(dx);
    for (std::size_t p = 0; p < s.soil.size(); ++p) soilGrid.add(s.soil.x[p], p);
    PointGrid wallGrid(dx);
    std::size_t nAccepted = 0;

    for (const std::string& name : walls.keys()) {
        if (!walls.isDict(name))
            walls.error(name, "expected a wall sub-dictionary '" + name + " { type plane; point (..); normal (..); }'");
        const Dictionary& w = walls.subDict(name);
        w.checkKeywords({"type", "point", "normal", "min", "max", "layers", "overhang", "density", "U"});
        w.getWordOrDefault("type", {"plane"}, "plane");
        Vec3 n = w.get<Vec3>("normal");
        if (dim == 2 && n.z != 0) w.error("normal", "a 2-D wall needs a normal in the x-y plane (z = 0)");
        if (!(mag(n) > 0)) w.error("normal", "the normal is zero");
        n = (1.0 / mag(n)) * n;
        Vec3 point = scale * w.get<Vec3>("point");
        if (dim == 2) point.z = 0;
        const int layers = w.getOrDefault<int>("layers", 3);
        if (layers < 1 || layers > 20) w.error("layers", "expected a number of layers in [1, 20]");
        if (w.found("min") != w.found("max"))
            w.error(w.found("min") ? "min" : "max", "give both min and max (or neither: the soil's extent)");
        Vec3 lo = w.found("min") ? scale * w.get<Vec3>("min") : slo;
        Vec3 hi = w.found("max") ? scale * w.get<Vec3>("max") : shi;
        for (int e = 0; e < dim; ++e)
            if (lo[e] > hi[e]) w.error("max", std::string("max is below min in ") + "xyz"[e]);
        // the layers go behind the plane; along the plane the wall reaches `overhang` spacings
        // beyond min/max (default: as many as layers, to close the corners of a box)
        const int overhang = w.getOrDefault<int>("overhang", layers);
        if (overhang < 0 || overhang > 20) w.error("overhang", "expected a number of spacings in [0, 20]");
        for (int e = 0; e < 3; ++e) {
            const double ext = (std::abs(n[e]) > 1e-12 ? layers : overhang) * dx;
            lo[e] -= ext;
            hi[e] += ext;
        }
        if (dim == 2) lo.z = hi.z = 0;
        const double density = w.getOrDefault<double>("density", defaultDensity);
        if (!(density > 0)) w.error("density", "expected a positive density [kg/m^3]");
        const bool hasU = w.found("U");
        const Vec3 U = hasU ? w.get<Vec3>("U") : Vec3{};
        if (dim == 2 && U.z != 0) w.error("U", "a 2-D case needs U.z = 0");
        s.walls.hasU = s.walls.hasU || hasU;

        // in-plane lattice directions, through the soil lattice
        Vec3 t1, t2;
        if (dim == 2) {
            t1 = Vec3(-n.y, n.x, 0);
        } else {
            int e = 0;
            for (int q = 1; q < 3; ++q)
                if (std::abs(n[q]) < std::abs(n[e])) e = q;
            Vec3 a;
            a[e] = 1;
            t1 = a - dot(a, n) * n;
            t1 = (1.0 / mag(t1)) * t1;
            t2 = cross(n, t1);
        }
        const Vec3 P0 = lattice.latticeRef - dot(lattice.latticeRef - point, n) * n;
        double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
        for (int c = 0; c < (dim == 3 ? 8 : 4); ++c) {
            const Vec3 corner((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z);
            const double a = dot(corner - P0, t1), b = dot(corner - P0, t2);
            amin = std::min(amin, a);
            amax = std::max(amax, a);
            bmin = std::min(bmin, b);
            bmax = std::max(bmax, b);
        }
        // lattice lines i0..i1 (and j0..j1) along the plane: counted before they are made (and cast)
        const double a0 = std::ceil(amin / dx - 1e-6), a1 = std::floor(amax / dx + 1e-6);
        const double b0 = dim == 3 ? std::ceil(bmin / dx - 1e-6) : 0, b1 = dim == 3 ? std::floor(bmax / dx + 1e-6) : 0;
        const double na = std::max(0.0, a1 - a0 + 1), nb = std::max(0.0, b1 - b0 + 1);
        const std::string msg =
            budget.add(na * nb * layers,
                       "wall '" + name + "' would have about " + num(na * nb * layers) + " particles (" + num(na) +
                           (dim == 3 ? " x " + num(nb) : std::string()) + " along the plane x " +
                           std::to_string(layers) + " layers; check min/max)");
        if (!msg.empty()) w.error("", msg);
        const long i0 = static_cast<long>(a0), i1 = static_cast<long>(a1);
        const long j0 = static_cast<long>(b0), j1 = static_cast<long>(b1);

        const int id = static_cast<int>(s.wallNames.size());
        s.wallNames.push_back(name);
        s.wallLayers.push_back(layers);
        long skipped = 0, made = 0;
        auto inside = [&](const Vec3& x) {
            for (int e = 0; e < dim; ++e)
                if (x[e] < lo[e] - tol || x[e] > hi[e] + tol) return false;
            return true;
        };
        for (int k = 0; k < layers; ++k)
            for (long j = j0; j <= j1; ++j)
                for (long i = i0; i <= i1; ++i) {
                    Vec3 x = P0 + (i * dx) * t1 + (j * dx) * t2 - ((k + 0.5) * dx) * n;
                    if (dim == 2) x.z = 0;
                    if (!inside(x)) continue;
                    if (wallGrid.near(x, tooClose) >= 0) {
                        ++skipped;
                        continue;
                    }
                    const long q = soilGrid.near(x, tooClose);
                    if (q >= 0)
                        w.error("normal",
                                "wall '" + name + "': its particle at " + str(x) + " is " + num(mag(x - s.soil.x[q])) +
                                    " m from the soil particle at " + str(s.soil.x[q]) +
                                    ", closer than half the particle spacing. "
                                    "Does the normal " +
                                    str(n) +
                                    " point into the soil, and is the soil "
                                    "on that side of the plane through " +
                                    str(point) + "?");
                    wallGrid.add(x, nAccepted++);
                    s.walls.x.push_back(x);
                    s.walls.wallId.push_back(id);
                    s.walls.normal.push_back(n);
                    s.walls.distance.push_back((k + 0.5) * dx);
                    s.walls.mass.push_back(density * std::pow(dx, dim));
                    s.walls.U.push_back(U);
                    ++made;
                }
        if (skipped > 0)
            s.notes.push_back("wall '" + name + "': " + std::to_string(skipped) +
                              " particles left out where earlier walls already have particles (corners)");
        if (made == 0) s.notes.push_back("Warning: wall '" + name + "' has no particles (check point, min and max)");
    }
}

} // namespace sgf::caseSetupDetail
