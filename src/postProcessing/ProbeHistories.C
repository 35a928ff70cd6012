// probeHistories: selecting times, following particles, interpolating at points.
#include "postProcessing/ProbeHistoriesDetail.H"

#include "core/args/ArgList.H"
#include "core/error/Error.H"
#include "io/FoamCloudIO.H"
#include "io/Hdf5CloudIO.H"
#include "submodels/kernels/Kernel.H"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>

namespace sgf {

namespace fs = std::filesystem;
using namespace probeDetail;

namespace {

std::string joinNames(const std::vector<std::pair<double, std::string>>& t, std::size_t max = 40) {
    std::string s;
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (i == max && t.size() > max + 1) {
            s += " ... " + t.back().second;
            break;
        }
        s += (i ? " " : "") + t[i].second;
    }
    return s;
}

std::string numText(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

std::string vecText(const Vec3& v) {
    std::ostringstream s;
    s.precision(6);
    s << '(' << v.x << ' ' << v.y << ' ' << v.z << ')';
    return s.str();
}

int casePrecision(const fs::path& caseDir) {
    const fs::path cd = caseDir / "system" / "controlDict";
    if (!fs::exists(cd)) return 6;
    const Dictionary d = Dictionary::fromFile(cd);
    const int p = d.getOrDefault<int>("writePrecision", 6);
    return p >= 1 && p <= 17 ? p : 6;
}

/// What a point probe sees at one frame: particles inside the support with their weights.
struct PointStencil {
    std::vector<std::size_t> j;
    std::vector<double> w; ///< V_j W(r_j)
    double sumW = 0;
    long nearest = -1; ///< inside the support
    long nearestAll = -1; ///< of all particles, and its squared distance
    double nearestAll2 = std::numeric_limits<double>::infinity();
};

struct ProbeState {
    std::unique_ptr<Kernel> kernel; ///< point probes
    long id = -1; ///< particle probes: origId followed
    bool follow = false; ///< particle probes: there is a particle to follow
    bool warnedVanished = false;
    // point probes: the closest a particle came over the selected times
    double closest2 = std::numeric_limits<double>::infinity();
    Vec3 closestX;
    long closestId = -1;
    std::string closestTime;
    bool sawParticle = false; ///< some particle was inside the support at some time
};

class Runner {
public:
    Runner(const fs::path& caseDir, const Dictionary& dict, const ProbeHistoriesOptions& opt)
        : caseDir_(caseDir), dict_(dict), opt_(opt), s_(readProbeHistoriesSettings(dict)) {}

    ProbeHistoriesResult run();

private:
    void log(const std::string& m) const {
        if (opt_.log) *opt_.log << m << std::flush;
    }
    void warn(const std::string& m) {
        r_.warnings.push_back(m);
        log("Warning: " + m + "\n");
    }
    const Frame& frame(std::size_t idx);
    void setUp(const Frame& f);
    PointStencil stencil(const Frame& f, std::size_t p) const;
    double maxDistance(std::size_t p, std::string& why) const;
    [[noreturn]] void failAtProbe(std::size_t p, const std::string& msg) const;
    void checkPointProbes();

    fs::path caseDir_;
    const Dictionary& dict_;
    ProbeHistoriesOptions opt_;
    ProbeHistoriesSettings s_;
    ProbeHistoriesResult r_;
    std::vector<std::pair<double, std::string>> all_;
    fs::path h5_;
    std::map<std::size_t, std::unique_ptr<Frame>> cache_;
    std::vector<FieldSpec> specs_;
    std::vector<ProbeState> state_;
    Vec3 domainLo_{1e300, 1e300, 1e300}, domainHi_{-1e300, -1e300, -1e300}; ///< soil and walls at the first time
    void measureDomain(const Frame& first);
    double distanceToDomain(const Vec3& x) const;
    std::vector<bool> warnedMissing_;
    double spacing_ = 0;
    int dim_ = 0;
};

const Frame& Runner::frame(std::size_t idx) {
    auto it = cache_.find(idx);
    if (it != cache_.end()) return *it->second;
    auto f = loadFrame(caseDir_, h5_, s_.cloud, all_[idx].first, all_[idx].second);
    const Frame& ref = *f;
    cache_[idx] = std::move(f);
    return ref;
}

void Runner::setUp(const Frame& f) {
    // fields, resolved against the first selected time
    for (const std::string& name : s_.fields) {
        FieldSpec spec;
        if (!resolveField(name, f.cloud, spec)) {
            std::string list;
            for (const auto& n : availableFields(f.cloud)) list += "\n    " + n;
            std::vector<std::string> cand;
            for (const auto& n : availableFields(f.cloud)) cand.push_back(n.substr(0, n.find(' ')));
            const std::string close = closestMatch(name, cand);
            dict_.error("fields",
                        "unknown field '" + name + "'" + (close.empty() ? "" : " (did you mean '" + close + "'?)") +
                            ". Fields of cloud " + s_.cloud + " at time " + f.name + ":" + list);
        }
        specs_.push_back(spec);
        ProbeFieldHistory h;
        h.field = name;
        h.nComponents = spec.nOut;
        h.integer = spec.integer;
        r_.fields.push_back(std::move(h));
    }
    warnedMissing_.assign(specs_.size(), false);

    spacing_ = s_.particleSpacing > 0 ? s_.particleSpacing : f.spacing;
    dim_ = f.dim;
    state_.resize(s_.probes.size());
    for (std::size_t p = 0; p < s_.probes.size(); ++p) {
        const ProbeSpec& ps = s_.probes[p];
        ProbeState& st = state_[p];
        std::ostringstream note;
        note << ps.name << ": ";
        Vec3 loc = ps.location;
        if (ps.type == ProbeSpec::Type::point) {
            if (!(spacing_ > 0))
                dict_.error(s_.probes[p].key == "probeLocations" ? "probeLocations" : "probes",
                            "point probe '" + ps.name + "' needs the particle spacing, but time " + f.name +
                                " has no uniform/lagrangian/" + s_.cloud +
                                "/cloudProperties: give 'particleSpacing <dx>;' in this dictionary");
            const double h = ps.smoothingLengthRatio * spacing_;
            st.kernel = Kernel::New(Dictionary::fromString("type " + s_.kernel + ";", "probeHistories kernel"),
                                    dim_ == 2 ? 2 : 3, h);
            note << "point, " << s_.kernel << " h " << h;
            r_.followedIds.push_back(-1);
        } else {
            if (!f.ids)
                warn("cloud " + s_.cloud + " has no origId field at time " + f.name +
                     ": particle probes follow the particle index");
            if (ps.byId) {
                st.id = ps.origId;
                st.follow = true;
                const long i = f.indexOf(st.id);
                if (i >= 0)
                    loc = f.cloud.positions[i];
                else {
                    const double nan = std::numeric_limits<double>::quiet_NaN();
                    loc = {nan, nan, nan};
                }
                note << "particle origId " << st.id;
            } else if (f.cloud.size() == 0) {
                warn("probe '" + ps.name + "': cloud " + s_.cloud + " is empty at time " + f.name +
                     ": no particle to follow, writing nan");
                st.warnedVanished = true;
                note << "particle (none)";
            } else {
                std::size_t best = 0;
                double bd = std::numeric_limits<double>::infinity();
                for (std::size_t i = 0; i < f.cloud.size(); ++i) {
                    const double d2 = probeDist2(f.cloud.positions[i], ps.location, dim_);
                    if (d2 < bd) {
                        bd = d2;
                        best = i;
                    }
                }
                std::string why;
                const double limit = maxDistance(p, why);
                if (limit > 0 && std::sqrt(bd) > limit)
                    failAtProbe(p,
                                "particle probe '" + ps.name + "' at " + vecText(ps.location) + " is " +
                                    numText(std::sqrt(bd)) + " m from the nearest particle of cloud " + s_.cloud +
                                    " at time " + f.name + " (origId " + std::to_string(f.idOf(best)) + " at " +
                                    vecText(f.cloud.positions[best]) + "), farther than " + why +
                                    ": it would follow a particle that is not there. Check the location "
                                    "(metres), or give a larger maxDistance");
                st.id = f.idOf(best);
                st.follow = true;
                note << "particle origId " << st.id << " at " << vecText(f.cloud.positions[best]);
            }
            note << " at time " << f.name;
            r_.followedIds.push_back(st.id);
        }
        r_.headerLocations.push_back(loc);
        r_.probeNotes.push_back(note.str());
    }
}

PointStencil Runner::stencil(const Frame& f, std::size_t p) const {
    PointStencil st;
    const Kernel& k = *state_[p].kernel;
    const Vec3 x = s_.probes[p].location;
    const double rc = k.cutoff(), rc2 = rc * rc;
    const auto* mass = f.cloud.findScalar("mass");
    const auto* rho = f.cloud.findScalar("rho");
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < f.cloud.size(); ++j) {
        const double r2 = probeDist2(f.cloud.positions[j], x, dim_);
        if (r2 < st.nearestAll2) {
            st.nearestAll2 = r2;
            st.nearestAll = static_cast<long>(j);
        }
        if (r2 >= rc2) continue;
        double V = 1;
        if (mass && rho && (*rho)[j] > 0 && (*mass)[j] > 0) V = (*mass)[j] / (*rho)[j];
        const double w = V * k.W(std::sqrt(r2));
        if (!(w > 0)) continue;
        st.j.push_back(j);
        st.w.push_back(w);
        st.sumW += w;
        if (r2 < nearest) {
            nearest = r2;
            st.nearest = static_cast<long>(j);
        }
    }
    return st;
}

double Runner::maxDistance(std::size_t p, std::string& why) const {
    const ProbeSpec& ps = s_.probes[p];
    std::ostringstream w;
    w.precision(6);
    if (ps.maxDistance > 0) {
        w << "maxDistance " << ps.maxDistance << " m";
        why = w.str();
        return ps.maxDistance;
    }
    if (!(spacing_ > 0)) return 0; // unknown spacing: no default
    double d = 3 * spacing_;
    w << "maxDistance " << d << " m (3 particle spacings of " << spacing_ << " m";
    if (ps.type == ProbeSpec::Type::point && state_[p].kernel->cutoff() > d) {
        d = state_[p].kernel->cutoff();
        w.str("");
        w << "maxDistance " << d << " m (the kernel's support, at least 3 particle spacings of " << spacing_ << " m";
    }
    w << "; the default)";
    why = w.str();
    return d;
}

void Runner::failAtProbe(std::size_t p, const std::string& msg) const {
    const ProbeSpec& ps = s_.probes[p];
    if (ps.key == "probeLocations") dict_.errorAt(dict_.elementPos("probeLocations", p), "probeLocations", msg);
    dict_.subDict("probes").subDict(ps.key).error("location", msg);
}

void Runner::measureDomain(const Frame& first) {
    auto add = [&](const std::vector<Vec3>& xs) {
        for (const Vec3& x : xs)
            for (int d = 0; d < 3; ++d) {
                domainLo_[d] = std::min(domainLo_[d], x[d]);
                domainHi_[d] = std::max(domainHi_[d], x[d]);
            }
    };
    add(first.cloud.positions);
    const fs::path dir = caseDir_ / first.name;
    try { // the walls bound where the soil can go (a point probe beyond the soil may be reached later)
        if (fs::exists(dir / "lagrangian" / "walls" / "positions"))
            add(readFoamCloud(dir, "walls").positions);
        else if (!h5_.empty())
            add(hdf5ReadCloud(h5_, first.name, "walls").positions);
    } catch (const std::exception&) { // no walls: the soil's box
    }
}

double Runner::distanceToDomain(const Vec3& x) const {
    double d2 = 0;
    for (int d = 0; d < 3; ++d) {
        const double out = std::max({domainLo_[d] - x[d], x[d] - domainHi_[d], 0.0});
        d2 += out * out;
    }
    return std::sqrt(d2);
}

void Runner::checkPointProbes() {
    for (std::size_t p = 0; p < s_.probes.size(); ++p) {
        const ProbeSpec& ps = s_.probes[p];
        const ProbeState& st = state_[p];
        if (ps.type != ProbeSpec::Type::point) continue;
        std::string why;
        const double limit = maxDistance(p, why), closest = std::sqrt(st.closest2);
        const std::string nearest = numText(closest) + " m (origId " + std::to_string(st.closestId) + " at " +
            vecText(st.closestX) + ", time " + st.closestTime + ")";
        // beyond the domain (the soil and the walls at the first time): no particle can get there
        if (st.closestId >= 0 && limit > 0 && closest > limit && distanceToDomain(ps.location) > limit)
            failAtProbe(p,
                        "point probe '" + ps.name + "' at " + vecText(ps.location) + " is " +
                            numText(distanceToDomain(ps.location)) +
                            " m outside the domain (the box of the soil and "
                            "walls at the first time), farther than " +
                            why + ", and farther from every particle of cloud " + s_.cloud +
                            " at every selected time: the nearest came " + nearest +
                            "; it would read nan throughout. Check the location (metres), or give a "
                            "larger maxDistance");
        if (!st.sawParticle)
            warn("point probe '" + ps.name + "': no particle came inside its support (" + numText(st.kernel->cutoff()) +
                 " m) at any selected time: it reads nan throughout" +
                 (st.closestId >= 0 ? " (the nearest came " + nearest + ")" : std::string()));
    }
}

ProbeHistoriesResult Runner::run() {
    all_ = probeHistoriesTimes(caseDir_, s_.cloud);
    h5_ = probeHistoriesHdf5File(caseDir_);
    if (all_.empty())
        throw InputError("no written times of cloud '" + s_.cloud + "' in case " + caseDir_.string() +
                         ": expected <time>/lagrangian/" + s_.cloud + "/positions or an HDF5 file <case>.h5");
    std::vector<std::size_t> sel;
    for (std::size_t i = 0; i < all_.size(); ++i)
        if (opt_.timeRange.empty() || timeSelected(opt_.timeRange, all_[i].first)) sel.push_back(i);
    if (opt_.latestTime && !sel.empty()) sel = {sel.back()};
    if (sel.empty())
        throw InputError("no time selected: -time '" + opt_.timeRange + "' matches none of the written times (" +
                         joinNames(all_) + ") of cloud " + s_.cloud);
    {
        std::vector<std::pair<double, std::string>> st;
        for (auto i : sel) st.push_back(all_[i]);
        log("Times: " + joinNames(st) + " (" + std::to_string(sel.size()) + " of " + std::to_string(all_.size()) +
            " written)\n");
    }
    r_.probes = s_.probes;

    bool needNeighbours = false;
    for (std::size_t k = 0; k < sel.size(); ++k) {
        const std::size_t idx = sel[k];
        const Frame& cur = frame(idx);
        if (k == 0) {
            setUp(cur);
            measureDomain(cur);
            for (const auto& sp : specs_) needNeighbours = needNeighbours || sp.source == Source::acceleration;
        }
        const Frame* prev = needNeighbours && idx > 0 ? &frame(idx - 1) : nullptr;
        const Frame* next = needNeighbours && idx + 1 < all_.size() ? &frame(idx + 1) : nullptr;
        log("Time = " + cur.name + "\n");
        r_.timeNames.push_back(cur.name);
        r_.times.push_back(cur.time);
        if (cur.dim && dim_ && cur.dim != dim_) warn("time " + cur.name + ": the cloud dimension changed");

        // where each probe looks at this time
        std::vector<long> particle(s_.probes.size(), -1);
        std::vector<PointStencil> stencils(s_.probes.size());
        for (std::size_t p = 0; p < s_.probes.size(); ++p) {
            if (s_.probes[p].type == ProbeSpec::Type::point) {
                stencils[p] = stencil(cur, p);
                ProbeState& ps = state_[p];
                const PointStencil& st = stencils[p];
                ps.sawParticle = ps.sawParticle || st.sumW > 0;
                if (st.nearestAll >= 0 && st.nearestAll2 < ps.closest2) {
                    ps.closest2 = st.nearestAll2;
                    ps.closestX = cur.cloud.positions[st.nearestAll];
                    ps.closestId = cur.idOf(static_cast<std::size_t>(st.nearestAll));
                    ps.closestTime = cur.name;
                }
                continue;
            }
            ProbeState& ps = state_[p];
            if (ps.follow) particle[p] = cur.indexOf(ps.id);
            if (particle[p] < 0 && !ps.warnedVanished) {
                ps.warnedVanished = true;
                warn("probe '" + s_.probes[p].name + "': particle origId " + std::to_string(ps.id) +
                     " is not in cloud " + s_.cloud + " at time " + cur.name + ": writing nan where it is missing");
            }
        }

        for (std::size_t fi = 0; fi < specs_.size(); ++fi) {
            const BoundField bf(specs_[fi], prev, cur, next);
            if (!bf.ok() && !warnedMissing_[fi]) {
                warnedMissing_[fi] = true;
                warn("field '" + specs_[fi].name + "' is missing at time " + cur.name +
                     ": writing nan where it is missing");
            }
            std::vector<ProbeValue> row(s_.probes.size(), nanValue());
            for (std::size_t p = 0; p < s_.probes.size() && bf.ok(); ++p) {
                if (s_.probes[p].type == ProbeSpec::Type::particle) {
                    if (particle[p] >= 0) row[p] = bf.at(static_cast<std::size_t>(particle[p]));
                    continue;
                }
                const PointStencil& st = stencils[p];
                if (!(st.sumW > 0)) continue;
                if (specs_[fi].integer) {
                    row[p] = bf.at(static_cast<std::size_t>(st.nearest));
                    continue;
                }
                ProbeValue acc{};
                for (std::size_t n = 0; n < st.j.size(); ++n) {
                    const ProbeValue v = bf.at(st.j[n]);
                    for (int c = 0; c < specs_[fi].nOut; ++c) acc[c] += st.w[n] * v[c];
                }
                for (int c = 0; c < specs_[fi].nOut; ++c) row[p][c] = acc[c] / st.sumW;
            }
            r_.fields[fi].values.push_back(std::move(row));
        }
        for (auto it = cache_.begin(); it != cache_.end();) it = it->first < idx ? cache_.erase(it) : std::next(it);
    }

    checkPointProbes();
    subtractWallMotion(caseDir_, dict_, s_, r_);
    if (opt_.write) {
        const int prec = s_.writePrecision > 0 ? s_.writePrecision : casePrecision(caseDir_);
        r_.outputDir = caseDir_ / "postProcessing" / "probeHistories" / r_.timeNames.front();
        r_.files = writeProbeHistories(r_.outputDir, r_, prec);
        log("\nWrote " + std::to_string(r_.files.size()) + " files to " + r_.outputDir.string() + "\n");
    }
    return r_;
}

} // namespace

ProbeHistoriesResult runProbeHistories(const fs::path& caseDir, const Dictionary& dict,
                                       const ProbeHistoriesOptions& opt) {
    return Runner(caseDir, dict, opt).run();
}

ProbeHistoriesResult runProbeHistories(const fs::path& caseDir, const ProbeHistoriesOptions& opt) {
    const fs::path p = caseDir / "system" / "probeHistoriesDict";
    if (!fs::exists(p))
        throw InputError("cannot find " + p.string() +
                         " (fields (U sigma); probes { crest { type particle; location (x y z); } })");
    const Dictionary d = Dictionary::fromFile(p);
    return runProbeHistories(caseDir, d, opt);
}

} // namespace sgf
