// The particle lattice of blockMesh-style hex blocks: parsing `blocks`, checking
// orientation and spacing, counting the cells against the budget, one particle per block
// cell, overlap between blocks, the domain (the blocks' bounding box).
#include "caseSetup/CaseSetupDetail.H"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <unordered_map>

namespace sgf::caseSetupDetail {

namespace {

struct Block {
    std::vector<long> verts; ///< 8 vertex labels
    std::string zone; ///< "" = no zone
    long n[3] = {0, 0, 0}; ///< divisions (0 = from the spacing)
    bool hasDivisions = false;
    SourcePos pos; ///< of the `hex` word
    std::string text; ///< "hex (0 1 2 3 4 5 6 7) column" for messages
};

constexpr int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

/// Token cursor over the `blocks` entry.
class BlockParser {
public:
    BlockParser(const Dictionary& d) : d_(d), t_(d.stream("blocks")) {}

    std::vector<Block> parse() {
        std::vector<Block> out;
        long declared = -1;
        if (i_ < t_.size() && t_[i_].isNumber()) declared = static_cast<long>(t_[i_++].number);
        expectPunct('(', "'(' opening the list of blocks");
        while (i_ < t_.size() && !t_[i_].isPunct(')')) out.push_back(block(out.size()));
        expectPunct(')', "')' closing the list of blocks");
        if (i_ != t_.size()) fail(i_, "nothing after the list of blocks");
        if (declared >= 0 && declared != static_cast<long>(out.size()))
            fail(0,
                 "wrong list length: the list says " + std::to_string(declared) + " blocks, found " +
                     std::to_string(out.size()));
        if (out.empty()) fail(0, "the list of blocks is empty");
        return out;
    }

private:
    const Dictionary& d_;
    const TokenList& t_;
    std::size_t i_ = 0;

    [[noreturn]] void fail(std::size_t i, const std::string& msg) const {
        const SourcePos p = t_.empty() ? d_.keyPos("blocks") : t_[std::min(i, t_.size() - 1)].pos;
        failAt(p, "blocks", d_.scope(), msg);
    }
    std::string found(std::size_t i) const {
        return i < t_.size() ? "'" + t_[i].text + "'" : std::string("the end of the entry");
    }
    void expectPunct(char c, const std::string& what) {
        if (i_ >= t_.size() || !t_[i_].isPunct(c)) fail(i_, "expected " + what + ", found " + found(i_));
        ++i_;
    }
    /// ( n n n ... ) of integers; returns them.
    std::vector<long> integers(const std::string& what) {
        expectPunct('(', "'(' opening " + what);
        std::vector<long> v;
        while (i_ < t_.size() && !t_[i_].isPunct(')')) {
            if (!t_[i_].isNumber() || !t_[i_].integer)
                fail(i_, "expected an integer in " + what + ", found " + found(i_));
            if (!(std::fabs(t_[i_].number) < 1e15))
                fail(i_, "expected an integer below 1e15 in " + what + ", found " + found(i_));
            v.push_back(static_cast<long>(t_[i_++].number));
        }
        expectPunct(')', "')' closing " + what);
        return v;
    }

    Block block(std::size_t k) {
        Block b;
        const std::size_t first = i_;
        const std::string nth = "block " + std::to_string(k);
        if (i_ >= t_.size() || !t_[i_].isWord()) fail(i_, "expected 'hex' starting " + nth + ", found " + found(i_));
        if (t_[i_].text != "hex") fail(i_, nth + ": only 'hex' blocks are supported, found " + found(i_));
        b.pos = t_[i_].pos;
        ++i_;
        const std::size_t at = i_;
        b.verts = integers("the vertex labels of " + nth);
        if (b.verts.size() != 8)
            fail(at,
                 "wrong list length: " + nth + ": hex needs 8 vertex labels, found " + std::to_string(b.verts.size()));
        if (i_ < t_.size() && t_[i_].isWord() && t_[i_].text != "hex" && t_[i_].text != "simpleGrading" &&
            t_[i_].text != "edgeGrading")
            b.zone = t_[i_++].text;
        if (i_ < t_.size() && t_[i_].isPunct('(')) {
            const std::size_t dv = i_;
            const auto n = integers("the divisions (nx ny nz) of " + nth);
            if (n.size() != 3)
                fail(dv,
                     "wrong list length: " + nth + ": divisions need 3 numbers (nx ny nz), found " +
                         std::to_string(n.size()));
            for (int c = 0; c < 3; ++c) {
                if (n[c] < 1) fail(dv, nth + ": divisions must be >= 1, found " + std::to_string(n[c]));
                b.n[c] = n[c];
            }
            b.hasDivisions = true;
        }
        if (i_ < t_.size() && t_[i_].isWord() && t_[i_].text == "edgeGrading")
            fail(i_,
                 nth + ": edgeGrading is not supported: particles need a uniform lattice (use simpleGrading (1 1 1))");
        if (i_ < t_.size() && t_[i_].isWord() && t_[i_].text == "simpleGrading") {
            ++i_;
            const std::size_t g = i_;
            expectPunct('(', "'(' opening the simpleGrading of " + nth);
            int count = 0;
            while (i_ < t_.size() && !t_[i_].isPunct(')')) {
                if (!t_[i_].isNumber() || t_[i_].number != 1.0)
                    fail(i_,
                         nth +
                             ": only simpleGrading (1 1 1) is allowed (particles need a uniform "
                             "lattice), found " +
                             found(i_));
                ++i_;
                ++count;
            }
            expectPunct(')', "')' closing the simpleGrading of " + nth);
            if (count != 3) fail(g, "wrong list length: simpleGrading needs 3 numbers, found " + std::to_string(count));
        }
        for (std::size_t j = first; j < i_; ++j)
            b.text += (j > first && !t_[j].isPunct(')') && !t_[j - 1].isPunct('(') ? " " : "") + t_[j].text;
        return b;
    }
};

// trilinear (3-D) / bilinear (2-D) map of a block
struct BlockMap {
    Vec3 P[8];
    int dim;
    Vec3 at(double u, double v, double w) const {
        Vec3 x;
        const int nv = dim == 3 ? 8 : 4;
        for (int a = 0; a < nv; ++a) {
            double N = (kCorner[a][0] ? u : 1 - u) * (kCorner[a][1] ? v : 1 - v);
            if (dim == 3) N *= kCorner[a][2] ? w : 1 - w;
            x += N * P[a];
        }
        if (dim == 2) x.z = 0;
        return x;
    }
    /// det of the Jacobian d x / d (u v w) (2-D: of the x-y part).
    double det(double u, double v, double w) const {
        Vec3 g[3];
        const int nv = dim == 3 ? 8 : 4;
        const double l[3] = {u, v, w};
        for (int a = 0; a < nv; ++a)
            for (int c = 0; c < dim; ++c) {
                double dN = 1;
                for (int e = 0; e < dim; ++e) {
                    const double f = kCorner[a][e] ? l[e] : 1 - l[e];
                    const double df = kCorner[a][e] ? 1.0 : -1.0;
                    dN *= e == c ? df : f;
                }
                g[c] += dN * P[a];
            }
        if (dim == 2) return g[0].x * g[1].y - g[0].y * g[1].x;
        return dot(cross(g[0], g[1]), g[2]);
    }
    /// Volume (2-D: area) of [u0,u1]x[v0,v1]x[w0,w1] in local coordinates (2-point Gauss: exact).
    double volume(const double lo[3], const double hi[3]) const {
        const double gp = 0.5 / std::sqrt(3.0);
        double s = 0;
        const int nz = dim == 3 ? 2 : 1;
        for (int a = 0; a < 2; ++a)
            for (int b = 0; b < 2; ++b)
                for (int c = 0; c < nz; ++c) {
                    double q[3];
                    const int sg[3] = {a, b, c};
                    for (int e = 0; e < 3; ++e) q[e] = 0.5 * (lo[e] + hi[e]) + (sg[e] ? gp : -gp) * (hi[e] - lo[e]);
                    s += det(q[0], q[1], q[2]);
                }
        double h = (hi[0] - lo[0]) * (hi[1] - lo[1]) / (dim == 3 ? 8.0 : 4.0);
        if (dim == 3) h *= hi[2] - lo[2];
        return s * h;
    }
};

const int kEdges3[3][4][2] = {
    {{0, 1}, {3, 2}, {7, 6}, {4, 5}}, {{0, 3}, {1, 2}, {5, 6}, {4, 7}}, {{0, 4}, {1, 5}, {2, 6}, {3, 7}}};
const char* kDir = "xyz";

/// A whole number as written (no exponent up to 1e15).
std::string whole(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.15g", v);
    return b;
}

} // namespace

Candidates buildBlockLattice(const Dictionary& d, int dim, double scale, double spacing, ParticleBudget& budget) {
    if (!d.found("vertices")) d.error("", "keyword 'vertices' is missing (or use setParticles -mesh)");
    if (!d.found("blocks")) d.error("", "keyword 'blocks' is missing (or use setParticles -mesh)");
    std::vector<Vec3> verts = d.get<std::vector<Vec3>>("vertices");
    for (auto& v : verts) v = scale * v;
    const std::vector<Block> blocks = BlockParser(d).parse();

    Candidates c;
    c.what = "block";
    double dx = spacing;
    std::string dxFrom = spacing > 0 ? "particleSpacing" : "";
    std::vector<BlockMap> maps;
    std::vector<std::array<double, 3>> divs; // cells along each direction (doubles: counted before made)
    std::vector<int> zoneOf;
    for (std::size_t k = 0; k < blocks.size(); ++k) {
        const Block& b = blocks[k];
        const std::string nth = "block " + std::to_string(k) + " (" + b.text + ")";
        BlockMap m;
        m.dim = dim;
        for (int a = 0; a < 8; ++a) {
            const long v = b.verts[a];
            if (v < 0 || v >= static_cast<long>(verts.size()))
                failAt(b.pos, "blocks", d.scope(),
                       nth + ": vertex label " + std::to_string(v) + " is out of range: there are " +
                           std::to_string(verts.size()) + " vertices (0.." + std::to_string(verts.size() - 1) + ")");
            m.P[a] = verts[v];
        }
        // orientation: the Jacobian must be positive at every corner
        double minDet = std::numeric_limits<double>::infinity();
        const int nc = dim == 3 ? 8 : 4;
        for (int a = 0; a < nc; ++a) minDet = std::min(minDet, m.det(kCorner[a][0], kCorner[a][1], kCorner[a][2]));
        if (!(minDet > 0)) {
            const double lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
            const double vol = m.volume(lo, hi);
            failAt(
                b.pos, "blocks", d.scope(),
                nth + " is " +
                    (vol < 0 ? "inverted: its " + std::string(dim == 3 ? "volume" : "area") + " is negative (" +
                             num(vol) + (dim == 3 ? " m^3)" : " m^2)")
                             : std::string("degenerate or twisted: its Jacobian is <= 0 at a corner")) +
                    ". Vertex order " +
                    [&] {
                        std::string s;
                        for (long v : b.verts) s += std::to_string(v) + " ";
                        return s;
                    }() +
                    "must follow blockMesh's convention: " +
                    (dim == 3 ? "0 1 2 3 is the bottom face counter-clockwise seen from above (from 4 5 6 7), "
                                "and 4 5 6 7 the top face in the same order"
                              : "0 1 2 3 counter-clockwise seen from +z (4 5 6 7 the same points at the other z)") +
                    "; e.g. swap the order of the face (0 3 2 1 -> 0 1 2 3)");
        }
        // spacing: every edge / its divisions must be dx
        std::array<double, 3> n{1, 1, 1};
        for (int e = 0; e < dim; ++e) {
            for (int q = 0; q < (dim == 3 ? 4 : 2); ++q) {
                const int a = kEdges3[e][q][0], bb = kEdges3[e][q][1];
                Vec3 diff = m.P[bb] - m.P[a];
                if (dim == 2) diff.z = 0;
                const double len = mag(diff);
                const std::string edge = "edge " + std::to_string(b.verts[a]) + "-" + std::to_string(b.verts[bb]) +
                    " (" + kDir[e] + " direction of the block, " + num(len) + " m)";
                double ne;
                if (b.hasDivisions) {
                    ne = b.n[e];
                } else {
                    if (!(dx > 0))
                        failAt(b.pos, "blocks", d.scope(),
                               nth + " has no divisions (nx ny nz) and there is no particleSpacing: give one of them");
                    ne = std::round(len / dx);
                    if (!(ne >= 1) || !(std::abs(len - ne * dx) <= 1e-6 * len))
                        failAt(b.pos, "blocks", d.scope(),
                               nth + ": " + edge + " is not a multiple of particleSpacing " + num(dx) + " m (" +
                                   num(len / dx) + " spacings): move the vertices or change particleSpacing");
                }
                if (q == 0)
                    n[e] = ne;
                else if (ne != n[e] && !b.hasDivisions)
                    failAt(b.pos, "blocks", d.scope(),
                           nth + ": opposite edges in the " + kDir[e] + " direction differ in length (" + edge + ")");
                const double h = len / ne;
                if (!(dx > 0)) {
                    dx = h;
                    dxFrom = "block " + std::to_string(k) + ", " + edge + " / " + whole(ne);
                } else if (std::abs(h - dx) > 1e-6 * dx) {
                    failAt(
                        b.pos, "blocks", d.scope(),
                        nth + ": the spacing along " + edge + " is " + num(h) + " m (" + num(len) + " / " + whole(ne) +
                            ") but the particle spacing is " + num(dx) + " m (" + dxFrom +
                            "): particles need one spacing in every direction and every block; change the divisions" +
                            (spacing > 0 ? "" : " or give particleSpacing"));
                }
            }
        }
        if (dim == 2 && b.hasDivisions && b.n[2] != 1)
            failAt(b.pos, "blocks", d.scope(),
                   nth + ": in 2-D the divisions in z must be 1, found " + std::to_string(b.n[2]));
        maps.push_back(m);
        divs.push_back(n);
        // zone
        int zi = -1;
        if (!b.zone.empty()) {
            auto it = std::find(c.zoneNames.begin(), c.zoneNames.end(), b.zone);
            if (it == c.zoneNames.end()) {
                c.zoneNames.push_back(b.zone);
                c.zonePos.push_back(b.pos);
                zi = static_cast<int>(c.zoneNames.size()) - 1;
            } else {
                zi = static_cast<int>(it - c.zoneNames.begin());
            }
        }
        zoneOf.push_back(zi);
    }
    // count the lattice points before making them (a mistyped spacing would fill the memory)
    double total = 0, most = -1;
    std::size_t big = 0;
    for (std::size_t k = 0; k < blocks.size(); ++k) {
        const double nk = divs[k][0] * divs[k][1] * (dim == 3 ? divs[k][2] : 1.0);
        total += nk;
        if (!(nk <= most)) {
            most = nk;
            big = k;
        }
    }
    {
        const auto& n = divs[big];
        const std::string msg =
            budget.add(total,
                       "the blocks make " + num(total) + " lattice points (block " + std::to_string(big) + " (" +
                           blocks[big].text + "): " + whole(n[0]) + " x " + whole(n[1]) +
                           (dim == 3 ? " x " + whole(n[2]) : std::string()) + " cells of " + num(dx) + " m)");
        if (!msg.empty()) failAt(blocks[big].pos, "blocks", d.scope(), msg);
    }
    // particles
    for (std::size_t k = 0; k < blocks.size(); ++k) {
        const BlockMap& m = maps[k];
        const long n[3] = {static_cast<long>(divs[k][0]), static_cast<long>(divs[k][1]),
                           dim == 3 ? static_cast<long>(divs[k][2]) : 1L};
        for (long kk = 0; kk < n[2]; ++kk)
            for (long j = 0; j < n[1]; ++j)
                for (long i = 0; i < n[0]; ++i) {
                    const double lo[3] = {double(i) / n[0], double(j) / n[1], double(kk) / n[2]};
                    const double hi[3] = {double(i + 1) / n[0], double(j + 1) / n[1], double(kk + 1) / n[2]};
                    c.x.push_back(m.at(0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])));
                    c.volume.push_back(m.volume(lo, hi));
                    c.zone.push_back(zoneOf[k]);
                    c.source.push_back(static_cast<int>(k));
                }
    }
    c.dx = dx;
    c.latticeRef = c.x.front();
    c.domainLo = c.domainHi = maps.front().P[0];
    for (const BlockMap& m : maps)
        for (int a = 0; a < (dim == 3 ? 8 : 4); ++a)
            for (int e = 0; e < 3; ++e) {
                c.domainLo[e] = std::min(c.domainLo[e], m.P[a][e]);
                c.domainHi[e] = std::max(c.domainHi[e], m.P[a][e]);
            }
    if (dim == 2) c.domainLo.z = c.domainHi.z = 0;

    // overlap between blocks: two particles closer than dx/2
    std::vector<std::size_t> start(blocks.size() + 1, 0);
    for (std::size_t p = 0; p < c.size(); ++p) start[c.source[p] + 1] = p + 1;
    for (std::size_t k = 1; k <= blocks.size(); ++k) start[k] = std::max(start[k], start[k - 1]);
    std::vector<Vec3> blo(blocks.size()), bhi(blocks.size());
    for (std::size_t k = 0; k < blocks.size(); ++k) {
        blo[k] = c.x[start[k]];
        bhi[k] = c.x[start[k]];
        for (std::size_t p = start[k]; p < start[k + 1]; ++p)
            for (int e = 0; e < 3; ++e) {
                blo[k][e] = std::min(blo[k][e], c.x[p][e]);
                bhi[k][e] = std::max(bhi[k][e], c.x[p][e]);
            }
    }
    const double tol = 0.5 * dx * (1 - 1e-6);
    auto key = [&](const Vec3& x) {
        const auto ix = static_cast<std::int64_t>(std::floor(x.x / dx)) & 0x1fffff;
        const auto iy = static_cast<std::int64_t>(std::floor(x.y / dx)) & 0x1fffff;
        const auto iz = static_cast<std::int64_t>(std::floor(x.z / dx)) & 0x1fffff;
        return (ix << 42) | (iy << 21) | iz;
    };
    for (std::size_t a = 0; a < blocks.size(); ++a)
        for (std::size_t b = a + 1; b < blocks.size(); ++b) {
            Vec3 lo, hi;
            bool meet = true;
            for (int e = 0; e < 3; ++e) {
                lo[e] = std::max(blo[a][e], blo[b][e]) - tol;
                hi[e] = std::min(bhi[a][e], bhi[b][e]) + tol;
                meet = meet && lo[e] <= hi[e];
            }
            if (!meet) continue;
            auto inside = [&](const Vec3& x) {
                return x.x >= lo.x && x.x <= hi.x && x.y >= lo.y && x.y <= hi.y && x.z >= lo.z && x.z <= hi.z;
            };
            std::unordered_map<std::int64_t, std::vector<std::size_t>> grid;
            for (std::size_t p = start[b]; p < start[b + 1]; ++p)
                if (inside(c.x[p])) grid[key(c.x[p])].push_back(p);
            for (std::size_t p = start[a]; p < start[a + 1]; ++p) {
                if (!inside(c.x[p])) continue;
                for (int ox = -1; ox <= 1; ++ox)
                    for (int oy = -1; oy <= 1; ++oy)
                        for (int oz = -1; oz <= 1; ++oz) {
                            auto it = grid.find(key(c.x[p] + dx * Vec3(ox, oy, oz)));
                            if (it == grid.end()) continue;
                            for (std::size_t q : it->second) {
                                const double dist = mag(c.x[q] - c.x[p]);
                                if (dist >= tol) continue;
                                failAt(blocks[b].pos, "blocks", d.scope(),
                                       "blocks " + std::to_string(a) + " (" + blocks[a].text + ", line " +
                                           std::to_string(blocks[a].pos.line) + ") and " + std::to_string(b) + " (" +
                                           blocks[b].text + ", line " + std::to_string(blocks[b].pos.line) +
                                           ") overlap: their particles at " + str(c.x[p]) + " and " + str(c.x[q]) +
                                           " are " + num(dist) + " m apart, less than half the particle spacing (" +
                                           num(0.5 * dx) + " m)");
                            }
                        }
            }
        }
    return c;
}

} // namespace sgf::caseSetupDetail
