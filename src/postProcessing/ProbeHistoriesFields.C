// probeHistories: written times, reading one time of a cloud, fields by name.
#include "postProcessing/ProbeHistoriesDetail.H"

#include "cloud/CaseState.H"
#include "core/error/Error.H"
#include "core/time/TimeFolders.H"
#include "io/FoamCloudIO.H"
#include "io/Hdf5CloudIO.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace sgf {

namespace fs = std::filesystem;

namespace {

bool hasFoamCloud(const fs::path& timeDir, const std::string& cloud) {
    const fs::path d = timeDir / "lagrangian" / cloud;
    return fs::exists(d / "positions") || fs::exists(d / "positions.gz");
}

struct BaseInfo {
    probeDetail::Source source;
    std::string base;
    int n;
    bool integer;
};

bool resolveBase(const std::string& name, const CloudData& c, BaseInfo& b) {
    using probeDetail::Source;
    if (name == "positions")
        b = {Source::positions, name, 3, false};
    else if (c.findLabel(name))
        b = {Source::label, name, 1, true};
    else if (c.findScalar(name))
        b = {Source::scalar, name, 1, false};
    else if (c.findVector(name))
        b = {Source::vector, name, 3, false};
    else if (c.findSymmTensor(name))
        b = {Source::symmTensor, name, 6, false};
    else if (name == "acceleration" && c.findVector("U"))
        b = {Source::acceleration, "U", 3, false};
    else if (name == "p" && c.findSymmTensor("sigma"))
        b = {Source::p, "sigma", 1, false};
    else if (name == "q" && c.findSymmTensor("sigma"))
        b = {Source::q, "sigma", 1, false};
    else
        return false;
    return true;
}

} // namespace

fs::path probeHistoriesHdf5File(const fs::path& caseDir) {
    fs::path abs = fs::absolute(caseDir).lexically_normal();
    if (abs.filename().empty()) abs = abs.parent_path();
    const fs::path named = caseDir / (abs.filename().string() + ".h5");
    if (fs::exists(named)) return named;
    fs::path only;
    int n = 0;
    std::error_code ec;
    for (fs::directory_iterator it(caseDir, ec), end; !ec && it != end; it.increment(ec))
        if (it->path().extension() == ".h5" && it->is_regular_file(ec)) {
            only = it->path();
            ++n;
        }
    return n == 1 ? only : fs::path();
}

std::vector<std::pair<double, std::string>> probeHistoriesTimes(const fs::path& caseDir, const std::string& cloud) {
    std::vector<std::pair<double, std::string>> out;
    for (const auto& t : listTimeFolders(caseDir))
        if (hasFoamCloud(caseDir / t.second, cloud)) out.push_back(t);
    const fs::path h5 = probeHistoriesHdf5File(caseDir);
    if (!h5.empty()) {
        for (const auto& t : hdf5ListTimes(h5)) {
            bool have = false;
            for (const auto& o : out) have = have || o.second == t.second;
            // (hdf5ListClouds is not used here: reading the time fails clearly if the cloud is absent)
            if (!have) out.push_back(t);
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

namespace probeDetail {

long Frame::indexOf(long id) const {
    if (!ids) return id >= 0 && static_cast<std::size_t>(id) < cloud.size() ? id : -1;
    auto it = idIndex.find(id);
    return it == idIndex.end() ? -1 : static_cast<long>(it->second);
}

std::unique_ptr<Frame> loadFrame(const fs::path& caseDir, const fs::path& h5, const std::string& cloud, double time,
                                 const std::string& name) {
    auto f = std::make_unique<Frame>();
    f->time = time;
    f->name = name;
    const fs::path dir = caseDir / name;
    if (hasFoamCloud(dir, cloud)) {
        f->cloud = readFoamCloud(dir, cloud);
    } else {
        if (h5.empty())
            throw InputError("time " + name + " has no " + (dir / "lagrangian" / cloud / "positions").string() +
                             " and the case has no HDF5 file");
        f->cloud = hdf5ReadCloud(h5, name, cloud);
    }
    f->cloud.name = cloud;
    if (fs::exists(dir / "uniform" / "lagrangian" / cloud / "cloudProperties")) {
        const CloudGeometry g = readCloudGeometry(dir, cloud);
        f->spacing = g.spacing;
        f->dim = g.dim;
    }
    f->ids = f->cloud.findLabel("origId");
    if (f->ids) {
        f->idIndex.reserve(f->ids->size());
        for (std::size_t i = 0; i < f->ids->size(); ++i) f->idIndex.emplace((*f->ids)[i], i);
    }
    return f;
}

bool resolveField(const std::string& name, const CloudData& c, FieldSpec& out) {
    BaseInfo b;
    out = FieldSpec{};
    out.name = name;
    if (resolveBase(name, c, b)) {
        out.source = b.source;
        out.base = b.base;
        out.nOut = b.n;
        out.integer = b.integer;
        return true;
    }
    const auto us = name.rfind('_');
    if (us == std::string::npos || us == 0) return false;
    if (!resolveBase(name.substr(0, us), c, b)) return false;
    const std::string comp = name.substr(us + 1);
    static const std::vector<std::string> vc{"x", "y", "z"};
    static const std::vector<std::string> tc{"xx", "xy", "xz", "yy", "yz", "zz"};
    int k = -1;
    if (b.n == 3) {
        auto it = std::find(vc.begin(), vc.end(), comp);
        if (it != vc.end())
            k = static_cast<int>(it - vc.begin());
        else if (comp == "mag")
            k = 6;
    } else if (b.n == 6) {
        auto it = std::find(tc.begin(), tc.end(), comp);
        if (it != tc.end()) k = static_cast<int>(it - tc.begin());
    }
    if (k < 0) return false;
    out.source = b.source;
    out.base = b.base;
    out.component = k;
    out.nOut = 1;
    return true;
}

std::vector<std::string> availableFields(const CloudData& c) {
    std::vector<std::string> n{"positions"};
    for (const auto& f : c.labelFields) n.push_back(f.first);
    for (const auto& f : c.scalarFields) n.push_back(f.first);
    for (const auto& f : c.vectorFields) n.push_back(f.first + " (" + f.first + "_x|_y|_z|_mag)");
    for (const auto& f : c.symmTensorFields) n.push_back(f.first + " (" + f.first + "_xx.._zz)");
    if (c.findVector("U") && !c.findVector("acceleration") && !c.findScalar("acceleration"))
        n.push_back("acceleration (derived from U)");
    if (c.findSymmTensor("sigma")) {
        if (!c.findScalar("p")) n.push_back("p (derived: -tr(sigma)/3)");
        if (!c.findScalar("q")) n.push_back("q (derived: sqrt(3 J2))");
    }
    return n;
}

ProbeValue nanValue() {
    ProbeValue v;
    v.fill(std::numeric_limits<double>::quiet_NaN());
    return v;
}

BoundField::BoundField(const FieldSpec& s, const Frame* prev, const Frame& cur, const Frame* next)
    : s_(s), prev_(prev), cur_(cur), next_(next) {
    const CloudData& c = cur.cloud;
    switch (s.source) {
    case Source::label:
        l_ = c.findLabel(s.base);
        ok_ = l_ != nullptr;
        break;
    case Source::scalar:
        sc_ = c.findScalar(s.base);
        ok_ = sc_ != nullptr;
        break;
    case Source::vector:
        v_ = c.findVector(s.base);
        ok_ = v_ != nullptr;
        break;
    case Source::positions:
        v_ = &c.positions;
        ok_ = true;
        break;
    case Source::symmTensor:
    case Source::p:
    case Source::q:
        t_ = c.findSymmTensor(s.base);
        ok_ = t_ != nullptr;
        break;
    case Source::acceleration:
        v_ = c.findVector(s.base);
        ok_ = v_ != nullptr;
        if (prev_) Uprev_ = prev_->cloud.findVector(s.base);
        if (next_) Unext_ = next_->cloud.findVector(s.base);
        break;
    }
}

Vec3 BoundField::acceleration(std::size_t i) const {
    const long id = cur_.idOf(i);
    const Vec3 u = (*v_)[i];
    const long ip = Uprev_ ? prev_->indexOf(id) : -1;
    const long in = Unext_ ? next_->indexOf(id) : -1;
    if (ip >= 0 && in >= 0) {
        // 3-point derivative at the middle of a non-uniform stencil (exact for quadratics)
        const double dm = cur_.time - prev_->time, dp = next_->time - cur_.time;
        const Vec3 gm = (1.0 / dm) * (u - (*Uprev_)[ip]), gp = (1.0 / dp) * ((*Unext_)[in] - u);
        return (1.0 / (dm + dp)) * (dp * gm + dm * gp);
    }
    if (in >= 0) return (1.0 / (next_->time - cur_.time)) * ((*Unext_)[in] - u);
    if (ip >= 0) return (1.0 / (cur_.time - prev_->time)) * (u - (*Uprev_)[ip]);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan};
}

ProbeValue BoundField::full(std::size_t i) const {
    ProbeValue r = nanValue();
    auto putV = [&](const Vec3& v) {
        r[0] = v.x;
        r[1] = v.y;
        r[2] = v.z;
    };
    switch (s_.source) {
    case Source::label: r[0] = static_cast<double>((*l_)[i]); break;
    case Source::scalar: r[0] = (*sc_)[i]; break;
    case Source::vector:
    case Source::positions: putV((*v_)[i]); break;
    case Source::acceleration: putV(acceleration(i)); break;
    case Source::symmTensor: {
        const SymmTensor& t = (*t_)[i];
        r = {t.xx, t.xy, t.xz, t.yy, t.yz, t.zz};
        break;
    }
    case Source::p: r[0] = -(*t_)[i].tr() / 3.0; break;
    case Source::q: {
        const SymmTensor d = dev((*t_)[i]);
        r[0] = std::sqrt(1.5 * ddot(d, d));
        break;
    }
    }
    return r;
}

ProbeValue BoundField::at(std::size_t i) const {
    if (!ok_) return nanValue();
    const ProbeValue f = full(i);
    if (s_.component < 0) return f;
    ProbeValue r = nanValue();
    r[0] = s_.component == 6 ? std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]) : f[s_.component];
    return r;
}

} // namespace probeDetail
} // namespace sgf
