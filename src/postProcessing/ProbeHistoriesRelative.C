// probeHistories: U, displacement and acceleration relative to a wall's prescribed motion
// (`relativeTo WALL`; WallMotion.H), as particleProbes' relativeTo gives them live.
#include "postProcessing/ProbeHistories.H"
#include "submodels/boundaryModels/WallMotion.H"

#include <cstdlib>

namespace sgf {

void subtractWallMotion(const std::filesystem::path& caseDir, const Dictionary& dict, const ProbeHistoriesSettings& s,
                        ProbeHistoriesResult& r) {
    if (s.relativeTo.empty()) return;
    const auto file = caseDir / "constant" / "cloudProperties";
    if (!std::filesystem::exists(file))
        dict.error("relativeTo", "no " + file.string() + " to read the motion of wall '" + s.relativeTo + "' from");
    const Dictionary props = Dictionary::fromFile(file);
    const Dictionary* b = props.findDict("boundaries");
    if (!b || !b->isDict(s.relativeTo)) {
        std::string walls;
        for (const auto& k : b ? b->keys() : std::vector<std::string>{})
            if (b->isDict(k)) walls += " " + k;
        dict.error("relativeTo",
                   "no boundary '" + s.relativeTo + "' in " + file.string() +
                       "; its boundaries:" + (walls.empty() ? " none" : walls));
    }
    const WallMotion motion(b->subDict(s.relativeTo));
    if (motion.rotates())
        dict.error("relativeTo", "wall '" + s.relativeTo + "' rotates: motion relative to it is not a translation");
    for (auto& f : r.fields) {
        const auto us = f.field.rfind('_');
        const std::string base = us == std::string::npos ? f.field : f.field.substr(0, us);
        const std::string comp = us == std::string::npos ? "" : f.field.substr(us + 1);
        if (base != "U" && base != "displacement" && base != "acceleration") continue;
        const int c = comp == "x" ? 0 : comp == "y" ? 1 : comp == "z" ? 2 : -1;
        for (std::size_t t = 0; t < f.values.size() && t < r.times.size(); ++t) {
            const double time = r.times[t];
            const Vec3 w = base == "U"   ? motion.velocityAt(time)
                : base == "displacement" ? motion.displacementAt(time)
                                         : motion.accelerationAt(time);
            for (ProbeValue& v : f.values[t]) {
                if (comp.empty())
                    for (int k = 0; k < 3; ++k) v[k] -= w[k];
                else
                    v[0] -= w[c];
            }
        }
    }
}

} // namespace sgf
