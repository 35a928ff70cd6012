/*---------------------------------------------------------------------------*\
Description
    Implementation of FoamCloudIO.H: OpenFOAM lagrangian clouds (ascii and
    binary), the one-cell bounding mesh and case.foam (the time folders of a
    case: core/time/TimeFolders.H).
\*---------------------------------------------------------------------------*/
#include "io/FoamCloudIO.H"

#include "core/error/Error.H"
#include "io/FoamFile.H"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <unistd.h>

namespace fs = std::filesystem;

namespace sgf {

namespace {

constexpr int nComp(double) { return 1; }
constexpr int nComp(const Vec3&) { return 3; }
constexpr int nComp(const SymmTensor&) { return 6; }
inline const double* comps(const double& v) { return &v; }
inline const double* comps(const Vec3& v) { return &v.x; }
inline const double* comps(const SymmTensor& v) { return &v.xx; }

std::int32_t toLabel32(long v, const std::string& what) {
    if (v < std::numeric_limits<std::int32_t>::min() || v > std::numeric_limits<std::int32_t>::max())
        throw RunError(what + ": label " + std::to_string(v) + " does not fit label=32 output");
    return static_cast<std::int32_t>(v);
}

void checkName(const std::string& n, const std::string& what) {
    if (n.empty() || n[0] == '.' || n.find_first_of("/ \t\n;{}()\"") != std::string::npos)
        throw RunError("invalid " + what + " name '" + n + "'");
}

/// A field file body: `N\n(\n v\n ... )` ascii or `N\n(` raw `)` binary.
/// Bytes to reserve for n entries of nc components (exact for binary).
std::size_t bodySize(std::size_t n, int nc, const WriteFormat& f) {
    return 64 + n * (f.binary ? 8 * nc + 6 : nc * (f.precision + 9) + 4);
}

template <class T> void fieldBody(std::string& s, const std::vector<T>& v, const WriteFormat& f) {
    s.reserve(s.size() + bodySize(v.size(), nComp(T()), f));
    appendLabel(s, static_cast<long>(v.size()));
    s += "\n(";
    if (f.binary) {
        for (const T& x : v) appendRaw(s, comps(x), sizeof(double) * nComp(x));
    } else {
        s += '\n';
        for (const T& x : v) {
            const double* c = comps(x);
            const int n = nComp(x);
            if (n > 1) s += '(';
            for (int k = 0; k < n; ++k) {
                if (k) s += ' ';
                appendScalar(s, c[k], f.precision);
            }
            s += n > 1 ? ")\n" : "\n";
        }
    }
    s += ")\n";
}

void labelBody(std::string& s, const std::vector<long>& v, const WriteFormat& f, const std::string& what) {
    s.reserve(s.size() + bodySize(v.size(), 1, f));
    appendLabel(s, static_cast<long>(v.size()));
    s += "\n(";
    if (f.binary) {
        for (long x : v) {
            const std::int32_t l = toLabel32(x, what);
            appendRaw(s, &l, sizeof l);
        }
    } else {
        s += '\n';
        for (long x : v) {
            appendLabel(s, toLabel32(x, what));
            s += '\n';
        }
    }
    s += ")\n";
}

void positionsBody(std::string& s, const std::vector<Vec3>& p, const WriteFormat& f) {
    s.reserve(s.size() + bodySize(p.size(), 4, f));
    appendLabel(s, static_cast<long>(p.size()));
    s += "\n(\n";
    const std::int32_t celli = 0;
    for (const Vec3& x : p) {
        s += '(';
        if (f.binary) {
            appendRaw(s, &x.x, 3 * sizeof(double));
            appendRaw(s, &celli, sizeof celli);
            s += ")\n";
        } else {
            for (int k = 0; k < 3; ++k) {
                if (k) s += ' ';
                appendScalar(s, x[k], f.precision);
            }
            s += ") 0\n";
        }
    }
    s += ")\n";
}

template <class V> void checkFields(const V& fields, const CloudData& c, std::set<std::string>& seen) {
    for (const auto& [name, vals] : fields) {
        checkName(name, "field");
        if (name == "positions" || !seen.insert(name).second)
            throw RunError("cloud '" + c.name + "': duplicate or reserved field name '" + name + "'");
        if (vals.size() != c.size())
            throw RunError("cloud '" + c.name + "': field '" + name + "' has " + std::to_string(vals.size()) +
                           " values for " + std::to_string(c.size()) + " particles");
    }
}

} // namespace

void writeFoamCloud(const fs::path& timeDir, const CloudData& c, const WriteFormat& f, const std::string& timeName) {
    checkName(c.name, "cloud");
    std::set<std::string> seen;
    checkFields(c.labelFields, c, seen);
    checkFields(c.scalarFields, c, seen);
    checkFields(c.vectorFields, c, seen);
    checkFields(c.symmTensorFields, c, seen);

    const std::string tn = timeName.empty() ? timeNameOfFolder(timeDir) : timeName;
    const fs::path dir = timeDir / "lagrangian" / c.name;
    const fs::path uni = timeDir / "uniform" / "lagrangian" / c.name;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (!ec) fs::create_directories(uni, ec);
    if (ec) throw RunError("cannot create '" + dir.string() + "': " + ec.message());

    const std::string loc = tn + "/lagrangian/" + c.name;
    std::string s; // one buffer, reused: header + body + footer
    auto put = [&](const std::string& cls, const std::string& obj, auto&& body) {
        s.clear();
        s += foamFileHeader(cls, loc, obj, f.binary);
        body(s);
        s += foamFileFooter();
        writeFile(dir / obj, s);
    };
    put("Cloud<passiveParticle>", "positions", [&](std::string& o) { positionsBody(o, c.positions, f); });
    for (const auto& [n, v] : c.labelFields)
        put("labelField", n, [&](std::string& o) { labelBody(o, v, f, c.name + "/" + n); });
    for (const auto& [n, v] : c.scalarFields) put("scalarField", n, [&](std::string& o) { fieldBody(o, v, f); });
    for (const auto& [n, v] : c.vectorFields) put("vectorField", n, [&](std::string& o) { fieldBody(o, v, f); });
    for (const auto& [n, v] : c.symmTensorFields)
        put("symmTensorField", n, [&](std::string& o) { fieldBody(o, v, f); });

    writeFile(uni / "cloudProperties",
              foamFileHeader("dictionary", tn + "/uniform/lagrangian/" + c.name, "cloudProperties") +
                  "geometry        positions;\n" + foamFileFooter());
}

CloudData readFoamCloud(const fs::path& timeDir, const std::string& cloudName) {
    const fs::path dir = timeDir / "lagrangian" / cloudName;
    if (!fs::is_directory(dir)) throw InputError(dir.string() + ": no such cloud folder");
    CloudData c;
    c.name = cloudName;
    if (!fs::exists(dir / "positions")) {
        if (fs::exists(dir / "positions.gz"))
            throw InputError((dir / "positions.gz").string() + ": compressed files are not supported");
        throw InputError((dir / "positions").string() + ": missing positions file");
    }
    c.positions = FoamFileReader(dir / "positions").readPositionsList();

    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string n = e.path().filename().string();
        if (!e.is_regular_file() || n == "positions" || n[0] == '.' || n.back() == '~') continue;
        if (n.size() > 3 && n.compare(n.size() - 3, 3, ".gz") == 0)
            throw InputError(e.path().string() + ": compressed files are not supported");
        files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());

    for (const fs::path& file : files) {
        FoamFileReader r(file);
        const std::string& cls = r.header().className;
        const std::string name = r.header().object.empty() ? file.filename().string() : r.header().object;
        std::size_t n = 0;
        if (cls == "labelField") {
            c.labelFields.emplace_back(name, r.readLabelList());
            n = c.labelFields.back().second.size();
        } else if (cls == "scalarField") {
            c.scalarFields.emplace_back(name, r.readScalarList());
            n = c.scalarFields.back().second.size();
        } else if (cls == "vectorField") {
            c.vectorFields.emplace_back(name, r.readVectorList());
            n = c.vectorFields.back().second.size();
        } else if (cls == "symmTensorField") {
            c.symmTensorFields.emplace_back(name, r.readSymmTensorList());
            n = c.symmTensorFields.back().second.size();
        } else {
            continue; // other classes (tensorField, coordinates, ...) are not CloudData
        }
        if (n != c.size())
            throw InputError(file.string() + ": field '" + name + "' has " + std::to_string(n) +
                             " values but positions has " + std::to_string(c.size()) + " particles");
    }
    return c;
}

void writeBoundingMesh(const fs::path& caseDir, Vec3 lo, Vec3 hi) {
    double ext = 0;
    for (int k = 0; k < 3; ++k) {
        if (!(hi[k] >= lo[k]) || !std::isfinite(lo[k]) || !std::isfinite(hi[k]))
            throw InputError("bounding mesh: invalid box, component " + std::to_string(k));
        ext = std::max(ext, hi[k] - lo[k]);
    }
    for (int k = 0; k < 3; ++k) {
        if (hi[k] == lo[k]) {
            const double p = ext > 0 ? 0.5 * ext : 1.0;
            lo[k] -= 0.5 * p;
            hi[k] += 0.5 * p;
        }
    }
    const fs::path constant = caseDir / "constant";
    const fs::path tmp = constant / (".polyMesh.tmp-" + std::to_string(static_cast<long>(::getpid())));
    std::error_code ec;
    fs::remove_all(tmp, ec);
    fs::create_directories(tmp, ec);
    if (ec) throw RunError("cannot create '" + tmp.string() + "': " + ec.message());
    try {
        const std::string loc = "constant/polyMesh";
        const char* note = "nPoints:8 nCells:1 nFaces:6 nInternalFaces:0";
        std::string pts = "8\n(\n";
        for (int i = 0; i < 8; ++i) {
            pts += '(';
            appendScalar(pts, (i & 1) ? hi.x : lo.x, 17);
            pts += ' ';
            appendScalar(pts, (i & 2) ? hi.y : lo.y, 17);
            pts += ' ';
            appendScalar(pts, (i & 4) ? hi.z : lo.z, 17);
            pts += ")\n";
        }
        pts += ")\n";
        const std::string foot = foamFileFooter();
        writeFile(tmp / "points", foamFileHeader("vectorField", loc, "points") + pts + foot);
        writeFile(tmp / "faces",
                  foamFileHeader("faceList", loc, "faces") +
                      "6\n(\n4(0 2 3 1)\n4(4 5 7 6)\n4(0 4 6 2)\n4(1 3 7 5)\n4(0 1 5 4)\n"
                      "4(2 6 7 3)\n)\n" +
                      foot);
        writeFile(tmp / "owner", foamFileHeader("labelList", loc, "owner", false, note) + "6{0}\n" + foot);
        writeFile(tmp / "neighbour", foamFileHeader("labelList", loc, "neighbour", false, note) + "0()\n" + foot);
        writeFile(tmp / "boundary",
                  foamFileHeader("polyBoundaryMesh", loc, "boundary") +
                      "1\n(\n    walls\n    {\n        type            wall;\n"
                      "        inGroups        1(wall);\n        nFaces          6;\n"
                      "        startFace       0;\n    }\n)\n" +
                      foot);
        syncTree(tmp);
        replaceDirectoryAtomic(tmp, constant / "polyMesh");
    } catch (...) {
        fs::remove_all(tmp, ec);
        throw;
    }
}

std::pair<Vec3, Vec3> paddedBoundingBox(const std::vector<const CloudData*>& clouds, double pad) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    Vec3 lo(inf, inf, inf), hi(-inf, -inf, -inf);
    for (const CloudData* c : clouds)
        for (const Vec3& p : c->positions)
            for (int k = 0; k < 3; ++k) {
                lo[k] = std::min(lo[k], p[k]);
                hi[k] = std::max(hi[k], p[k]);
            }
    if (!(lo.x <= hi.x)) return {Vec3(-1, -1, -1), Vec3(1, 1, 1)}; // no particles
    double ext = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    const double d = ext > 0 ? pad * ext : 0.5;
    return {lo - Vec3(d, d, d), hi + Vec3(d, d, d)};
}

void writeCaseFoam(const fs::path& caseDir) {
    const fs::path f = caseDir / "case.foam";
    std::error_code ec;
    if (fs::exists(f, ec)) return;
    fs::create_directories(caseDir, ec);
    writeFile(f, "");
}

void writeFoamSystemStubs(const fs::path& caseDir) {
    const fs::path sys = caseDir / "system";
    std::error_code ec;
    fs::create_directories(sys, ec);
    if (ec) throw RunError("cannot create '" + sys.string() + "': " + ec.message());
    if (!fs::exists(sys / "fvSchemes"))
        writeFileAtomic(sys / "fvSchemes",
                        foamFileHeader("dictionary", "system", "fvSchemes") +
                            "ddtSchemes {}\ngradSchemes {}\ndivSchemes {}\nlaplacianSchemes {}\n"
                            "interpolationSchemes {}\nsnGradSchemes {}\n" +
                            foamFileFooter());
    if (!fs::exists(sys / "fvSolution"))
        writeFileAtomic(sys / "fvSolution",
                        foamFileHeader("dictionary", "system", "fvSolution") + "solvers {}\n" + foamFileFooter());
}

} // namespace sgf
