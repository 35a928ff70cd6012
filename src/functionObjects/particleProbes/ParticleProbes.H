#pragma once
/*---------------------------------------------------------------------------*\
Description
    particleProbes: histories of particle fields at every executed step, in
    the layout of OpenFOAM's probes function object (the same as the
    probeHistories utility, which reads written time folders only). Each
    probe is the soil particle nearest its location at the start, followed by
    its id. Use it where the written times are too sparse: a vibration period,
    an acceleration record.

    A location farther than maxDistance from every soil particle at the start
    (of a restart too) is an error naming the file, line, probe, the distance
    and the nearest particle: it would follow a particle that is not there.
    Default 3 particle spacings: on the lattice any point inside the soil or
    on its surface lies within sqrt(dim)/2 spacings of a particle, and the
    kernel sees nothing beyond 2 h (2.4 spacings at h = 1.2 dx), so 3 spacings
    leave room for a probe just off the surface and catch a location in the
    wrong units. In 2-D distances are in x-y.

Usage
    top
    {
        type            particleProbes;
        fields          (displacement U);   // U displacement acceleration sigma rho epsilonP,
                                            // or any per-particle model state
        probeLocations  ((0.1 1.0 0));
        relativeTo      base;               // optional: U, displacement, acceleration relative to
        executeInterval 1;                  // the prescribed motion of wall `base`
    }
    -> postProcessing/top/<startTime>/displacement, .../U:
       # Probe 0 (x y z)  # particle origId
       #   Probe  0
       #    Time
       t  (dx dy dz)

    | keyword        | meaning                                        | default |
    | fields         | fields to record                               | -       |
    | probeLocations | points in the initial configuration (x0); the soil particle that started nearest is followed | - |
    | maxDistance    | farthest a location may be from it [m]        | 3 dx    |
    | relativeTo     | a wall: U, displacement and acceleration less its prescribed motion (WallMotion.H; the displacement since time 0) | none |

    Filtered accelerations: give the probe file to responseSpectrum or motionInfo (-probe FILE
    -column N -lowpass HZ ...), which filter it after the run, zero phase.
\*---------------------------------------------------------------------------*/
#include "cloud/SphCloud.H"
#include "functionObjects/FunctionObject.H"
#include "core/Pstream/Pstream.H"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace sgf {

class ParticleProbes : public FunctionObject {
public:
    ParticleProbes(const std::string& name, const Dictionary& d, const FunctionObjectContext& ctx)
        : FunctionObject(name, d, ctx) {
        if (Pstream::parallel())
            d.error("type",
                    "particleProbes is not yet run in a parallel run (docs/parallel.md): run probeHistories "
                    "on the reconstructed time folders, or run without -parallel");
        auto keys = commonKeywords();
        keys.insert(keys.end(), {"fields", "probeLocations", "maxDistance", "relativeTo"});
        d.checkKeywords(keys);
        const auto& f = ctx.cloud->fields();
        const auto locations = d.get<std::vector<Vec3>>("probeLocations");
        if (locations.empty()) d.error("probeLocations", "expected at least one point");
        if (f.nSoil == 0) d.error("", "the cloud has no soil particles to probe");
        const double dx = ctx.cloud->geometry().spacing;
        const double maxDistance = d.getOrDefault<double>("maxDistance", 3 * dx);
        if (!(maxDistance > 0)) d.error("maxDistance", "expected a positive distance [m]");
        const std::string limit = "maxDistance " + text(maxDistance) + " m" +
            (d.found("maxDistance") ? "" : " (3 particle spacings of " + text(dx) + " m; the default)");
        const int dim = ctx.cloud->dim();
        auto dist2 = [dim](const Vec3& a, const Vec3& b) {
            Vec3 r = a - b;
            if (dim == 2) r.z = 0;
            return mag2(r);
        };
        // the locations are in the initial configuration (x0, kept across restarts): a restarted run
        // follows the particles the first run followed, wherever the shaking has carried them
        for (std::size_t k = 0; k < locations.size(); ++k) {
            const Vec3& x = locations[k];
            std::size_t best = 0;
            for (std::size_t i = 1; i < f.nSoil; ++i)
                if (dist2(f.x0[i], x) < dist2(f.x0[best], x)) best = i;
            const double r = std::sqrt(dist2(f.x0[best], x));
            if (r > maxDistance)
                d.errorAt(d.elementPos("probeLocations", k), "probeLocations",
                          "probe " + std::to_string(k) + " at " + text(x) + " is " + text(r) +
                              " m from the nearest soil particle (origId " + std::to_string(f.origId[best]) +
                              ", which started at " + text(f.x0[best]) + "), farther than " + limit +
                              ": it would follow a particle that is not there. Check the location (metres), "
                              "or give a larger maxDistance");
            index_.push_back(best);
            id_.push_back(f.origId[best]);
        }
        if (d.found("relativeTo")) {
            const std::string wall = d.get<std::string>("relativeTo");
            relativeTo_ = ctx.cloud->wallIndex(wall);
            if (relativeTo_ < 0) d.error("relativeTo", "no wall '" + wall + "' in the cloud's boundaries");
            if (ctx.cloud->wallMotion(relativeTo_).rotates())
                d.error("relativeTo", "wall '" + wall + "' rotates: motion relative to it is not a translation");
        }
        fields_ = d.get<std::vector<std::string>>("fields");
        std::vector<std::string> valid = {"U", "displacement", "acceleration", "sigma", "rho"};
        for (const auto& kv : f.scalarState) valid.push_back(kv.first);
        for (const auto& kv : f.tensorState) valid.push_back(kv.first);
        const auto dir = ctx.caseDir / "postProcessing" / name_ / ctx.startTimeName;
        std::filesystem::create_directories(dir);
        for (const auto& field : fields_) {
            if (std::find(valid.begin(), valid.end(), field) == valid.end()) {
                std::string list;
                for (const auto& v : valid) list += " " + v;
                const std::string close = closestMatch(field, valid);
                d.error("fields",
                        "unknown field '" + field + "'" + (close.empty() ? "" : " (did you mean '" + close + "'?)") +
                            ". Valid fields:" + list);
            }
            files_.emplace_back(dir / field);
            paths_.push_back(dir / field);
            auto& o = files_.back();
            if (!o) throw RunError("cannot write " + (dir / field).string());
            o.precision(10);
            for (std::size_t p = 0; p < index_.size(); ++p)
                o << "# Probe " << p << " (" << f.x0[index_[p]].x << ' ' << f.x0[index_[p]].y << ' '
                  << f.x0[index_[p]].z << ")  # particle origId " << id_[p] << '\n';
            o << '#' << std::setw(16) << "Probe";
            for (std::size_t p = 0; p < index_.size(); ++p) o << ' ' << std::setw(17) << p;
            o << "\n#" << std::setw(16) << "Time" << '\n';
        }
    }

    void execute(double time) override {
        const auto& f = ctx_.cloud->fields();
        for (std::size_t p = 0; p < index_.size(); ++p)
            if (index_[p] >= f.nSoil || f.origId[index_[p]] != id_[p]) { // the soil was reordered: find it again
                for (std::size_t i = 0; i < f.nSoil; ++i)
                    if (f.origId[i] == id_[p]) {
                        index_[p] = i;
                        break;
                    }
            }
        Vec3 baseU, baseD, baseA; // the wall's prescribed motion (relativeTo), else zero
        if (relativeTo_ >= 0) {
            const WallMotion& mo = ctx_.cloud->wallMotion(relativeTo_);
            baseU = mo.velocityAt(time), baseD = mo.displacementAt(time), baseA = mo.accelerationAt(time);
        }
        for (std::size_t k = 0; k < fields_.size(); ++k) {
            auto& o = files_[k];
            o << std::setw(17) << time;
            for (std::size_t i : index_) {
                o << ' ';
                const std::string& field = fields_[k];
                if (field == "U")
                    vec(o, f.v[i] - baseU);
                else if (field == "displacement")
                    vec(o, f.x[i] - f.x0[i] - baseD);
                else if (field == "acceleration")
                    vec(o, f.dvdt[i] - baseA);
                else if (field == "rho")
                    o << f.rho[i];
                else if (field == "sigma")
                    ten(o, f.sigma[i]);
                else if (auto s = f.scalarState.find(field); s != f.scalarState.end())
                    o << s->second[i];
                else
                    ten(o, f.tensorState.at(field)[i]);
            }
            o << '\n';
            o.flush();
        }
    }

private:
    void checkOutput() const override {
        for (std::size_t k = 0; k < files_.size(); ++k) checkStream(files_[k], paths_[k]);
    }
    static std::string text(double v) {
        std::ostringstream s;
        s.precision(6);
        s << v;
        return s.str();
    }
    static std::string text(const Vec3& v) { return "(" + text(v.x) + " " + text(v.y) + " " + text(v.z) + ")"; }
    static void vec(std::ostream& o, const Vec3& v) { o << '(' << v.x << ' ' << v.y << ' ' << v.z << ')'; }
    static void ten(std::ostream& o, const SymmTensor& t) {
        o << '(' << t.xx << ' ' << t.xy << ' ' << t.xz << ' ' << t.yy << ' ' << t.yz << ' ' << t.zz << ')';
    }
    std::vector<std::size_t> index_;
    std::vector<long> id_;
    int relativeTo_ = -1; ///< wall id of relativeTo, or -1
    std::vector<std::string> fields_;
    std::vector<std::ofstream> files_;
    std::vector<std::filesystem::path> paths_;
};

} // namespace sgf
