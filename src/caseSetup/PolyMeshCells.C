// Cells of an OpenFOAM polyMesh (ascii, as Debian's blockMesh writes it): centres,
// volumes (face-pyramid decomposition, as OpenFOAM's primitiveMesh) and cellZones.
#include "caseSetup/CaseSetupDetail.H"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace sgf::caseSetupDetail {

namespace fs = std::filesystem;

namespace {

/// A small streaming reader of ascii OpenFOAM list files with line numbers.
class MeshFile {
public:
    explicit MeshFile(const fs::path& p) : name_(p.string()) {
        std::ifstream in(p, std::ios::binary);
        if (!in) {
            fs::path gz = p;
            gz += ".gz";
            if (fs::exists(gz))
                throw InputError(gz.string() +
                                 ": compressed polyMesh files are not supported: set "
                                 "writeCompression off in system/controlDict and run blockMesh again");
            throw InputError(name_ + ": cannot open the file (run blockMesh first?)");
        }
        std::ostringstream ss;
        ss << in.rdbuf();
        buf_ = ss.str();
        header();
    }
    [[noreturn]] void fail(const std::string& m) const {
        throw InputError(name_ + ":" + std::to_string(line_) + ": " + m);
    }
    int peek() {
        ws();
        return pos_ < buf_.size() ? static_cast<unsigned char>(buf_[pos_]) : -1;
    }
    void expect(char c) {
        if (peek() != static_cast<unsigned char>(c)) fail(std::string("expected '") + c + "', found " + found());
        ++pos_;
    }
    std::string word() {
        ws();
        const std::size_t b = pos_;
        while (pos_ < buf_.size() && !delim(buf_[pos_])) ++pos_;
        if (pos_ == b) fail("expected a word, found " + found());
        return buf_.substr(b, pos_ - b);
    }
    long label() {
        const std::string w = word();
        char* end = nullptr;
        const long v = std::strtol(w.c_str(), &end, 10);
        if (*end) fail("expected an integer, found '" + w + "'");
        return v;
    }
    double scalar() {
        const std::string w = word();
        char* end = nullptr;
        const double v = std::strtod(w.c_str(), &end);
        if (*end) fail("expected a number, found '" + w + "'");
        return v;
    }
    std::vector<long> labelList() {
        const long n = label();
        if (n < 0) fail("negative list size");
        if (peek() == '{') {
            ++pos_;
            const long v = label();
            expect('}');
            return std::vector<long>(static_cast<std::size_t>(n), v);
        }
        std::vector<long> r;
        r.reserve(static_cast<std::size_t>(n));
        expect('(');
        for (long i = 0; i < n; ++i) {
            if (peek() == ')') fail("the list says " + std::to_string(n) + " entries, found " + std::to_string(i));
            r.push_back(label());
        }
        if (peek() != ')') fail("the list is longer than its size " + std::to_string(n));
        ++pos_;
        return r;
    }
    const std::string& className() const { return class_; }

private:
    std::string name_, buf_, class_;
    std::size_t pos_ = 0;
    int line_ = 1;
    static bool delim(char c) { return std::isspace(static_cast<unsigned char>(c)) || std::strchr("(){};\"", c); }
    std::string found() {
        return pos_ < buf_.size() ? "'" + std::string(1, buf_[pos_]) + "'" : std::string("the end of the file");
    }
    void ws() {
        while (pos_ < buf_.size()) {
            const char c = buf_[pos_];
            if (c == '\n') {
                ++line_;
                ++pos_;
            } else if (std::isspace(static_cast<unsigned char>(c)))
                ++pos_;
            else if (c == '/' && pos_ + 1 < buf_.size() && buf_[pos_ + 1] == '/') {
                while (pos_ < buf_.size() && buf_[pos_] != '\n') ++pos_;
            } else if (c == '/' && pos_ + 1 < buf_.size() && buf_[pos_ + 1] == '*') {
                const auto e = buf_.find("*/", pos_ + 2);
                if (e == std::string::npos) fail("unterminated comment");
                line_ += static_cast<int>(std::count(buf_.begin() + pos_, buf_.begin() + e, '\n'));
                pos_ = e + 2;
            } else
                break;
        }
    }
    void header() {
        if (word() != "FoamFile") fail("expected a FoamFile header");
        expect('{');
        std::string format = "ascii";
        while (peek() != '}') {
            if (peek() < 0) fail("unterminated FoamFile header");
            const std::string key = word();
            std::string val;
            while (peek() != ';') {
                if (peek() < 0 || peek() == '}') fail("missing ';' after '" + key + "' in the FoamFile header");
                if (peek() == '"') {
                    const auto e = buf_.find('"', pos_ + 1);
                    if (e == std::string::npos) fail("unterminated string");
                    val += buf_.substr(pos_ + 1, e - pos_ - 1);
                    pos_ = e + 1;
                } else {
                    val += word();
                }
            }
            ++pos_;
            if (key == "format") format = val;
            if (key == "class") class_ = val;
        }
        ++pos_;
        if (format != "ascii")
            fail("format '" + format +
                 "': setParticles -mesh reads ascii polyMesh files only; set "
                 "writeFormat ascii in system/controlDict and run blockMesh again");
    }
};

} // namespace

PolyMeshCells readPolyMeshCells(const fs::path& dir) {
    PolyMeshCells m;
    std::vector<Vec3> pts;
    {
        MeshFile f(dir / "points");
        const long n = f.label();
        f.expect('(');
        pts.reserve(static_cast<std::size_t>(std::max(0L, n)));
        for (long i = 0; i < n; ++i) {
            f.expect('(');
            Vec3 v;
            for (int e = 0; e < 3; ++e) v[e] = f.scalar();
            f.expect(')');
            pts.push_back(v);
        }
        f.expect(')');
    }
    if (pts.empty()) throw InputError((dir / "points").string() + ": the mesh has no points");
    std::vector<std::vector<long>> faces;
    {
        MeshFile f(dir / "faces");
        if (f.className() == "faceCompactList")
            f.fail("faceCompactList is not supported (ascii faceList only): run blockMesh with writeFormat ascii");
        const long n = f.label();
        f.expect('(');
        faces.resize(static_cast<std::size_t>(std::max(0L, n)));
        for (auto& fc : faces) {
            const long k = f.label();
            if (k < 3) f.fail("a face with fewer than 3 points");
            f.expect('(');
            fc.resize(static_cast<std::size_t>(k));
            for (auto& p : fc) {
                p = f.label();
                if (p < 0 || p >= static_cast<long>(pts.size()))
                    f.fail("point label " + std::to_string(p) + " out of range");
            }
            f.expect(')');
        }
        f.expect(')');
    }
    const std::vector<long> owner = MeshFile(dir / "owner").labelList();
    const std::vector<long> neigh = MeshFile(dir / "neighbour").labelList();
    if (owner.size() != faces.size())
        throw InputError((dir / "owner").string() + ": " + std::to_string(owner.size()) + " owners for " +
                         std::to_string(faces.size()) + " faces");
    if (neigh.size() > faces.size()) throw InputError((dir / "neighbour").string() + ": more neighbours than faces");
    long nCells = 0;
    for (long c : owner) nCells = std::max(nCells, c + 1);
    for (long c : neigh) nCells = std::max(nCells, c + 1);
    for (long c : owner)
        if (c < 0) throw InputError((dir / "owner").string() + ": negative cell label");

    // faces: centres and area vectors (triangles about the point average)
    std::vector<Vec3> fc(faces.size()), fa(faces.size());
    for (std::size_t i = 0; i < faces.size(); ++i) {
        const auto& f = faces[i];
        Vec3 avg;
        for (long p : f) avg += pts[p];
        avg *= 1.0 / f.size();
        Vec3 sumN, sumAc;
        double sumA = 0;
        for (std::size_t k = 0; k < f.size(); ++k) {
            const Vec3& a = pts[f[k]];
            const Vec3& b = pts[f[(k + 1) % f.size()]];
            const Vec3 n = cross(b - a, avg - a);
            const double an = mag(n);
            sumN += n;
            sumA += an;
            sumAc += an * (a + b + avg);
        }
        fc[i] = sumA > 0 ? (1.0 / (3.0 * sumA)) * sumAc : avg;
        fa[i] = 0.5 * sumN;
    }
    // cells: pyramids on each face from the average of the face centres
    std::vector<Vec3> est(nCells);
    std::vector<int> nf(nCells, 0);
    for (std::size_t i = 0; i < faces.size(); ++i) {
        est[owner[i]] += fc[i];
        ++nf[owner[i]];
        if (i < neigh.size()) {
            est[neigh[i]] += fc[i];
            ++nf[neigh[i]];
        }
    }
    for (long c = 0; c < nCells; ++c) est[c] *= 1.0 / std::max(1, nf[c]);
    m.centre.assign(nCells, Vec3{});
    m.volume.assign(nCells, 0.0);
    for (std::size_t i = 0; i < faces.size(); ++i) {
        for (int side = 0; side < (i < neigh.size() ? 2 : 1); ++side) {
            const long c = side == 0 ? owner[i] : neigh[i];
            const double v3 = (side == 0 ? 1.0 : -1.0) * dot(fa[i], fc[i] - est[c]);
            m.centre[c] += v3 * (0.75 * fc[i] + 0.25 * est[c]);
            m.volume[c] += v3;
        }
    }
    for (long c = 0; c < nCells; ++c) {
        if (!(m.volume[c] > 0))
            throw InputError(dir.string() + ": cell " + std::to_string(c) + " has a non-positive volume (" +
                             num(m.volume[c] / 3) + " m^3): is the mesh valid (checkMesh)?");
        m.centre[c] *= 1.0 / m.volume[c];
        m.volume[c] /= 3.0;
    }
    m.lo = m.hi = pts[0];
    for (const Vec3& p : pts)
        for (int e = 0; e < 3; ++e) {
            m.lo[e] = std::min(m.lo[e], p[e]);
            m.hi[e] = std::max(m.hi[e], p[e]);
        }

    // cellZones
    m.zone.assign(nCells, -1);
    if (fs::exists(dir / "cellZones") || fs::exists(dir / "cellZones.gz")) {
        MeshFile f(dir / "cellZones");
        const long nz = f.label();
        f.expect('(');
        for (long z = 0; z < nz; ++z) {
            const std::string name = f.word();
            f.expect('{');
            std::vector<long> cells;
            while (f.peek() != '}') {
                if (f.peek() < 0) f.fail("unterminated cellZone '" + name + "'");
                const std::string key = f.word();
                if (key == "cellLabels") {
                    if (f.peek() == 'L') f.word(); // List<label>
                    cells = f.labelList();
                    f.expect(';');
                    continue;
                }
                int depth = 0;
                while (depth > 0 || f.peek() != ';') {
                    const int c = f.peek();
                    if (c < 0) f.fail("missing ';' after '" + key + "'");
                    if (c == '(' || c == '{') {
                        ++depth;
                        f.expect(static_cast<char>(c));
                    } else if (c == ')' || c == '}') {
                        if (depth == 0) f.fail("missing ';' after '" + key + "'");
                        --depth;
                        f.expect(static_cast<char>(c));
                    } else
                        f.word();
                }
                f.expect(';');
            }
            f.expect('}');
            const int zi = static_cast<int>(m.zoneNames.size());
            m.zoneNames.push_back(name);
            for (long c : cells) {
                if (c < 0 || c >= nCells)
                    f.fail("cellZone '" + name + "': cell " + std::to_string(c) + " out of range");
                if (m.zone[c] >= 0)
                    f.fail("cell " + std::to_string(c) + " is in two cellZones ('" + m.zoneNames[m.zone[c]] +
                           "' and '" + name + "')");
                m.zone[c] = zi;
            }
        }
        f.expect(')');
    }
    return m;
}

Candidates meshCandidates(const fs::path& caseDir, const Dictionary& d, int dim, double scale, double spacing,
                          std::vector<std::string>& notes) {
    const fs::path dir = caseDir / "constant" / "polyMesh";
    if (!fs::exists(dir / "owner") && !fs::exists(dir / "owner.gz"))
        throw InputError("setParticles -mesh: there is no mesh in " + dir.string() + " (run blockMesh first)");
    for (const char* k : {"vertices", "blocks"})
        if (d.found(k)) notes.push_back(std::string("-mesh: '") + k + "' in setParticlesDict is ignored");
    const PolyMeshCells m = readPolyMeshCells(dir);
    Candidates c;
    c.what = "cell";
    c.zoneNames = m.zoneNames;
    c.zonePos.assign(m.zoneNames.size(),
                     SourcePos{std::make_shared<const std::string>((dir / "cellZones").string()), 0});
    const double thick = m.hi.z - m.lo.z;
    const std::size_t n = m.centre.size();
    double vmin = 1e300, vmax = 0, vsum = 0;
    for (std::size_t i = 0; i < n; ++i) {
        Vec3 x = m.centre[i];
        double v = m.volume[i];
        if (dim == 2) {
            if (std::abs(x.z - 0.5 * (m.lo.z + m.hi.z)) > 1e-6 * std::max(thick, 1e-300) + 1e-12)
                throw InputError(dir.string() + ": dimension 2 needs a mesh one cell thick in z, but cell " +
                                 std::to_string(i) + " has its centre at z = " + num(x.z) + " (mesh z from " +
                                 num(m.lo.z) + " to " + num(m.hi.z) + ")");
            x.z = 0;
            v /= thick; // area; times 1 m thickness
        }
        c.x.push_back(x);
        c.volume.push_back(v);
        c.zone.push_back(m.zone[i]);
        c.source.push_back(static_cast<int>(i));
        vmin = std::min(vmin, v);
        vmax = std::max(vmax, v);
        vsum += v;
    }
    const double mean = vsum / double(n);
    const double size = std::pow(mean, 1.0 / dim);
    if (spacing > 0) {
        c.dx = spacing;
        if (std::abs(size - spacing) > 0.01 * spacing)
            notes.push_back("Warning: particleSpacing " + num(spacing) + " m differs from the mean cell size " +
                            num(size) + " m");
    } else {
        c.dx = size;
        notes.push_back("-mesh: particle spacing " + num(size) + " m from the mean cell " +
                        (dim == 2 ? "area" : "volume"));
    }
    if (vmax > 1.01 * vmin)
        notes.push_back("Warning: cell " + std::string(dim == 2 ? "areas" : "volumes") + " vary from " + num(vmin) +
                        " to " + num(vmax) + ": particles of unequal size (masses follow the cells)");
    (void)scale;
    c.latticeRef = c.x.front();
    c.domainLo = m.lo;
    c.domainHi = m.hi;
    if (dim == 2) c.domainLo.z = c.domainHi.z = 0;
    return c;
}

} // namespace sgf::caseSetupDetail
