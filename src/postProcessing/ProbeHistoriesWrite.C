// probeHistories: the files, in the layout of OpenFOAM's probes function object.
#include "postProcessing/ProbeHistories.H"

#include "io/AtomicFiles.H"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

namespace sgf {

namespace fs = std::filesystem;

namespace {

std::string number(double v, int prec, bool integer) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    if (integer && std::abs(v) < 9e15 && v == std::floor(v)) {
        char b[32];
        std::snprintf(b, sizeof b, "%lld", static_cast<long long>(v));
        return b;
    }
    std::ostringstream s;
    s.precision(prec);
    s << (v == 0 ? 0.0 : v); // no "-0"
    return s.str();
}

std::string valueText(const ProbeValue& v, int n, int prec, bool integer) {
    if (n == 1) return number(v[0], prec, integer);
    std::string s = "(";
    for (int c = 0; c < n; ++c) s += (c ? " " : "") + number(v[c], prec, integer);
    return s + ")";
}

} // namespace

std::string probeHistoryText(const ProbeHistoriesResult& r, const ProbeFieldHistory& f, int precision) {
    // OpenFOAM (probesTemplates.C): w = precision + 7; '#' setw(w-1) "Probe", ' ' setw(w) i, ...
    const int w = precision + 7;
    std::ostringstream o;
    const std::size_t np = r.headerLocations.size();
    for (std::size_t p = 0; p < np; ++p) {
        const Vec3& x = r.headerLocations[p];
        o << "# Probe " << p << " (" << number(x.x, precision, false) << ' ' << number(x.y, precision, false) << ' '
          << number(x.z, precision, false) << ')';
        if (p < r.probeNotes.size() && !r.probeNotes[p].empty()) o << "  # " << r.probeNotes[p];
        o << '\n';
    }
    o << '#' << std::setw(w - 1) << "Probe";
    for (std::size_t p = 0; p < np; ++p) o << ' ' << std::setw(w) << p;
    o << '\n' << '#' << std::setw(w - 1) << "Time" << '\n';
    for (std::size_t t = 0; t < r.timeNames.size() && t < f.values.size(); ++t) {
        o << std::setw(w) << r.timeNames[t];
        for (std::size_t p = 0; p < np && p < f.values[t].size(); ++p)
            o << ' ' << std::setw(w) << valueText(f.values[t][p], f.nComponents, precision, f.integer);
        o << '\n';
    }
    return o.str();
}

std::vector<fs::path> writeProbeHistories(const fs::path& dir, const ProbeHistoriesResult& r, int precision) {
    fs::create_directories(dir);
    std::vector<fs::path> files;
    for (const auto& f : r.fields) {
        const fs::path p = dir / f.field;
        writeFileAtomic(p, probeHistoryText(r, f, precision));
        files.push_back(p);
    }
    return files;
}

} // namespace sgf
