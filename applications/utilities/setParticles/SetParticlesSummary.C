#include "SetParticlesSummary.H"

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>

namespace {

std::string fmt(const char* f, double v) {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}
std::string vec(const sgf::Vec3& v) { return "(" + fmt("%g", v.x) + " " + fmt("%g", v.y) + " " + fmt("%g", v.z) + ")"; }
std::string pad(const std::string& s, std::size_t w) {
    return s.size() >= w ? s + " " : s + std::string(w - s.size(), ' ');
}

} // namespace

void printSetupSummary(std::ostream& os, const sgf::ParticleSetup& s) {
    const auto& p = s.soil;
    os << "\nParticles: " << s.dim << "-D, spacing " << fmt("%g", s.dx) << " m, " << s.nCandidates << " "
       << (s.fromMesh ? "mesh cells" : "lattice points") << ", " << p.size() << " soil particles";
    if (static_cast<long>(p.size()) < s.nCandidates)
        os << " (" << s.nCandidates - static_cast<long>(p.size()) << " deleted by regions)";
    os << "\n\n    " << pad("zone", 16) << pad("material", 16) << pad("particles", 12) << "mass [kg]\n";
    std::map<std::pair<int, int>, std::pair<long, double>> zm;
    for (std::size_t i = 0; i < p.size(); ++i) {
        auto& e = zm[{p.zone[i], p.material[i]}];
        ++e.first;
        e.second += p.mass[i];
    }
    for (const auto& e : zm) {
        const std::string z = e.first.first < 0 ? "(no zone)" : s.zoneNames[e.first.first];
        os << "    " << pad(z, 16) << pad(s.materialNames[e.first.second], 16)
           << pad(std::to_string(e.second.first), 12) << fmt("%.6g", e.second.second) << "\n";
    }
    os << "\nMaterials (index order):\n";
    double soilMass = 0;
    for (std::size_t m = 0; m < s.materialNames.size(); ++m) {
        long n = 0;
        double mass = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
            if (p.material[i] == static_cast<int>(m)) {
                ++n;
                mass += p.mass[i];
            }
        soilMass += mass;
        os << "    " << m << "  " << pad(s.materialNames[m], 16) << "density "
           << pad(fmt("%g", s.materialDensity[m]), 10) << pad(std::to_string(n), 10) << "particles  mass "
           << fmt("%.6g", mass) << " kg\n";
    }
    double wallMass = 0;
    if (!s.wallNames.empty()) {
        os << "\nWalls (wallId order):\n";
        for (std::size_t w = 0; w < s.wallNames.size(); ++w) {
            long n = 0;
            double mass = 0;
            for (std::size_t i = 0; i < s.walls.size(); ++i)
                if (s.walls.wallId[i] == static_cast<int>(w)) {
                    ++n;
                    mass += s.walls.mass[i];
                }
            wallMass += mass;
            os << "    " << w << "  " << pad(s.wallNames[w], 16) << pad(std::to_string(n), 10) << "wall particles, "
               << s.wallLayers[w] << " layers, mass " << fmt("%.6g", mass) << " kg\n";
        }
    } else {
        os << "\nWalls: none\n";
    }
    sgf::Vec3 lo = p.x.front(), hi = p.x.front();
    auto grow = [&](const sgf::Vec3& x) {
        for (int e = 0; e < 3; ++e) {
            lo[e] = std::min(lo[e], x[e]);
            hi[e] = std::max(hi[e], x[e]);
        }
    };
    for (const auto& x : p.x) grow(x);
    os << "\nBounding box of the soil particles: " << vec(lo) << " " << vec(hi) << "\n";
    for (const auto& x : s.walls.x) grow(x);
    if (s.walls.size()) os << "Bounding box with the wall particles: " << vec(lo) << " " << vec(hi) << "\n";
    os << "Total mass: soil " << fmt("%.8g", soilMass) << " kg, walls " << fmt("%.8g", wallMass) << " kg"
       << (s.dim == 2 ? " (per metre of thickness)" : "") << "\n";
    if (!s.notes.empty()) os << "\nNotes:\n";
    for (const auto& n : s.notes) os << "    " << n << "\n";
}
