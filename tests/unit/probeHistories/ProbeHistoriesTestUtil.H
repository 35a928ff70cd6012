#pragma once
/*---------------------------------------------------------------------------*\
Description
    Helpers for the probeHistories unit tests: a self-removing temp folder and
    synthetic cases (time folders of one cloud written with writeFoamCloud,
    ascii or binary, or with Hdf5CloudWriter), plus the cloudProperties that
    give the particle spacing.
\*---------------------------------------------------------------------------*/
#include "cloud/CaseState.H"
#include "core/error/Error.H"
#include "io/AtomicFiles.H"
#include "io/FoamCloudIO.H"
#include "io/Hdf5CloudIO.H"
#include "postProcessing/ProbeHistories.H"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace sgf {
namespace probeTest {

namespace fs = std::filesystem;

class TempCase {
public:
    explicit TempCase(const std::string& tag) {
        static int counter = 0;
        // the case folder's name is also the HDF5 file's name
        path_ = fs::temp_directory_path() /
            ("sgf-probe-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        fs::remove_all(path_);
        fs::create_directories(path_ / "system");
    }
    ~TempCase() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    TempCase(const TempCase&) = delete;
    TempCase& operator=(const TempCase&) = delete;
    const fs::path& path() const { return path_; }
    fs::path operator/(const std::string& s) const { return path_ / s; }

private:
    fs::path path_;
};

inline std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline void writeText(const fs::path& p, const std::string& s) {
    fs::create_directories(p.parent_path());
    std::ofstream out(p, std::ios::binary);
    out << s;
}

inline std::vector<std::string> lines(const std::string& s) {
    std::vector<std::string> out;
    std::istringstream in(s);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

/// Time folder name as the solver writes it (%g, 6 digits).
inline std::string timeName(double t) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", t);
    return b;
}

enum class Format { ascii, binary, hdf5 };

/// A cloud with the solver's soil fields; the caller fills positions and
/// whatever fields it checks, the rest are zero.
inline CloudData soilCloud(std::size_t n) {
    CloudData c;
    c.name = "soil";
    c.positions.resize(n);
    std::vector<long> id(n);
    for (std::size_t i = 0; i < n; ++i) id[i] = static_cast<long>(i);
    c.labelFields = {{"material", std::vector<long>(n, 0)}, {"origId", id}};
    c.scalarFields = {{"epsilonP", std::vector<double>(n, 0.0)},
                      {"mass", std::vector<double>(n, 0.2)},
                      {"rho", std::vector<double>(n, 2000.0)}};
    c.vectorFields = {{"U", std::vector<Vec3>(n)}, {"displacement", std::vector<Vec3>(n)}};
    c.symmTensorFields = {{"sigma", std::vector<SymmTensor>(n)}};
    return c;
}

template <class V> V& field(std::vector<std::pair<std::string, V>>& fs, const std::string& n) {
    for (auto& f : fs)
        if (f.first == n) return f.second;
    fs.push_back({n, V{}});
    return fs.back().second;
}

/// Write the case: one time folder per time (with cloudProperties), clouds
/// from make(t), as foam ascii (17 digits), foam binary, or HDF5 only.
inline void writeCase(const fs::path& caseDir, const std::vector<double>& times,
                      const std::function<CloudData(double)>& make, Format fmt, double spacing = 0.01, int dim = 2) {
    CloudGeometry g;
    g.dim = dim;
    g.spacing = spacing;
    g.materialNames = {"sand"};
    std::unique_ptr<Hdf5CloudWriter> h5;
    if (fmt == Format::hdf5)
        h5 = std::make_unique<Hdf5CloudWriter>(caseDir / (caseDir.filename().string() + ".h5"), false);
    for (double t : times) {
        const std::string name = timeName(t);
        const CloudData c = make(t);
        TimeFolderTransaction tx(caseDir, name);
        if (fmt != Format::hdf5)
            writeFoamCloud(tx.dir(), c, {fmt == Format::binary, 17}, name);
        else
            h5->write(t, name, {&c});
        fs::create_directories(tx.dir() / "uniform" / "lagrangian" / "soil");
        writeFile(tx.dir() / "uniform" / "lagrangian" / "soil" / "cloudProperties", cloudGeometryText(g));
        tx.commit();
    }
}

/// Run with the dictionary text (written as system/probeHistoriesDict).
inline ProbeHistoriesResult run(const fs::path& caseDir, const std::string& dictText, const std::string& timeRange = "",
                                bool latest = false, bool write = true) {
    writeText(caseDir / "system" / "probeHistoriesDict", dictText);
    ProbeHistoriesOptions o;
    o.timeRange = timeRange;
    o.latestTime = latest;
    o.write = write;
    return runProbeHistories(caseDir, o);
}

/// The InputError message of f (or "<no InputError>").
inline std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) { return e.what(); }
    return "<no InputError>";
}

inline const ProbeFieldHistory& historyOf(const ProbeHistoriesResult& r, const std::string& f) {
    for (const auto& h : r.fields)
        if (h.field == f) return h;
    throw std::runtime_error("no field " + f);
}

} // namespace probeTest
} // namespace sgf
