// Loads on a free surface; see SurfaceLoads.H.
#include "cloud/SurfaceLoads.H"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sgf {

namespace {

/// `history triangle (t0 tPeak t1)` or `history table ((t f) ...)` of load l.
std::vector<std::pair<double, double>> readHistory(const Dictionary& l) {
    const TokenList& t = l.stream("history");
    const std::string expected = "expected 'history triangle (t0 tPeak t1);' or 'history table ((t f) ...);' with "
                                 "rising times";
    std::vector<double> nums;
    for (const Token& k : t)
        if (k.isNumber()) nums.push_back(k.number);
    if (t.empty() || !t[0].isWord() || (t[0].text != "triangle" && t[0].text != "table")) l.error("history", expected);
    std::vector<std::pair<double, double>> points;
    if (t[0].text == "triangle") {
        if (nums.size() != 3 || !(nums[0] < nums[1] && nums[1] < nums[2]))
            l.error("history", "a triangle takes three rising times t0 < tPeak < t1; " + expected);
        points = {{nums[0], 0.0}, {nums[1], 1.0}, {nums[2], 0.0}};
    } else {
        if (nums.size() < 4 || nums.size() % 2)
            l.error("history", "a table takes pairs (t f), two or more; " + expected);
        for (std::size_t k = 0; k < nums.size(); k += 2) {
            if (!points.empty() && !(nums[k] > points.back().first))
                l.error("history", "the times must rise; " + expected);
            points.push_back({nums[k], nums[k + 1]});
        }
    }
    return points;
}

} // namespace

double SurfaceLoads::History::at(double time) const {
    if (t.empty()) return 1.0;
    if (time < t.front() || time > t.back()) return 0.0;
    const std::size_t k = std::min<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), time) - t.begin()), t.size() - 1);
    if (k == 0) return f.front();
    const double w = (time - t[k - 1]) / (t[k] - t[k - 1]);
    return (1 - w) * f[k - 1] + w * f[k];
}

std::vector<double> SurfaceLoads::factors(double t) const {
    std::vector<double> f{1.0}; // [0]: a constant load; [h + 1]: history h's factor at t
    for (const History& h : histories_) f.push_back(h.at(t));
    return f;
}

SurfaceLoads::SurfaceLoads(const Dictionary& d, const ParticleFields& f, double dx, int dim) {
    for (const auto& name : d.keys()) {
        if (!d.isDict(name)) d.error(name, "expected a load sub-dictionary '" + name + " { type pressure; ... }'");
        const Dictionary& l = d.subDict(name);
        const std::string type = l.getWord("type", {"pressure", "traction"});
        Vec3 perArea;
        std::ostringstream s;
        if (type == "pressure") {
            l.checkKeywords({"type", "p", "normal", "min", "max", "history"});
            const double p = l.get<double>("p");
            Vec3 n = l.get<Vec3>("normal");
            if (!(mag(n) > 0)) l.error("normal", "the normal is zero");
            perArea = (-p / mag(n)) * n;
            s << "surface load '" << name << "': pressure " << p << " Pa";
        } else {
            l.checkKeywords({"type", "traction", "min", "max", "history"});
            perArea = l.get<Vec3>("traction");
            s << "surface load '" << name << "': traction (" << perArea.x << ' ' << perArea.y << ' ' << perArea.z
              << ") Pa";
        }
        int h = -1;
        if (l.found("history")) {
            History hist;
            for (const auto& [t, v] : readHistory(l)) hist.t.push_back(t), hist.f.push_back(v);
            histories_.push_back(hist);
            h = static_cast<int>(histories_.size()) - 1;
            s << " times a history from " << hist.t.front() << " to " << hist.t.back() << " s";
        }
        const Vec3 lo = l.get<Vec3>("min"), hi = l.get<Vec3>("max");
        const double area = std::pow(dx, dim - 1);
        long count = 0;
        for (std::size_t i = 0; i < f.nSoil; ++i) {
            const Vec3& x = f.x0[i];
            bool in = true;
            for (int e = 0; e < dim; ++e) in = in && x[e] >= lo[e] && x[e] <= hi[e];
            if (!in) continue;
            particle_.push_back(i);
            force_.push_back(area * perArea);
            history_.push_back(h);
            ++count;
        }
        if (count == 0) l.error("min", "no soil particle starts inside the box of load '" + name + "'");
        s << " on " << count << " particles (" << count * area << (dim == 3 ? " m^2)" : " m^2 per m)");
        notes_.push_back(s.str());
    }
}

void SurfaceLoads::addTo(ParticleFields& f, double t) const {
    const std::vector<double> factor = factors(t);
    if (!histories_.empty() && lastTime_ >= 0 && t > lastTime_) timedWork_ += (t - lastTime_) * power(f.v, t);
    lastTime_ = t;
    for (std::size_t k = 0; k < particle_.size(); ++k) {
        const std::size_t i = particle_[k];
        f.dvdt[i] += (factor[static_cast<std::size_t>(history_[k] + 1)] / f.m[i]) * force_[k];
    }
}

double SurfaceLoads::power(const std::vector<Vec3>& v, double t) const {
    const std::vector<double> factor = factors(t);
    double p = 0;
    for (std::size_t k = 0; k < particle_.size(); ++k) {
        p += factor[static_cast<std::size_t>(history_[k] + 1)] * dot(force_[k], v[particle_[k]]);
    }
    return p;
}

double SurfaceLoads::work(const ParticleFields& f) const {
    double w = timedWork_;
    for (std::size_t k = 0; k < particle_.size(); ++k)
        if (history_[k] < 0) w += dot(force_[k], f.x[particle_[k]] - f.x0[particle_[k]]);
    return w;
}

Vec3 SurfaceLoads::force(double t) const {
    const std::vector<double> factor = factors(t);
    Vec3 F;
    for (std::size_t k = 0; k < particle_.size(); ++k)
        F += factor[static_cast<std::size_t>(history_[k] + 1)] * force_[k];
    return F;
}

} // namespace sgf
