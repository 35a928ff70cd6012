// Regions (as setFields' regions): shapes that delete particles, give them another
// material or an initial velocity, or make them wall particles; a region outside the domain
// is an error, one that selects nothing a warning. Also the list-of-dictionaries reader they use.
#include "caseSetup/CaseSetupDetail.H"

#include <algorithm>
#include <cmath>
#include <memory>

namespace sgf::caseSetupDetail {

namespace {

/// Parse `key value;` and `key { ... }` entries from t[i] up to the matching '}'.
void parseEntries(const TokenList& t, std::size_t& i, Dictionary& out, const Dictionary& owner,
                  const std::string& listKey, const SourcePos& open) {
    for (;;) {
        if (i >= t.size()) failAt(open, listKey, owner.scope(), "unbalanced braces: '{' is never closed");
        const Token& k = t[i];
        if (k.isPunct('}')) {
            ++i;
            return;
        }
        if (k.isPunct(';')) {
            ++i;
            continue;
        }
        if (!(k.isWord() || k.kind == Token::Kind::string))
            failAt(k.pos, listKey, owner.scope(),
                   "expected a keyword in '" + out.scope() + "', found '" + k.text + "'");
        for (const auto& e : out.entries())
            if (e.key == k.text)
                failAt(k.pos, listKey, owner.scope(),
                       "duplicate keyword '" + k.text + "' in '" + out.scope() + "' (first at " + e.pos.str() + ")");
        ++i;
        if (i < t.size() && t[i].isPunct('{')) {
            const SourcePos p = t[i].pos;
            ++i;
            auto sub = std::make_shared<Dictionary>();
            sub->setScope(out.scope() + "/" + k.text);
            sub->setPos(k.pos);
            parseEntries(t, i, *sub, owner, listKey, p);
            out.entries().push_back(Dictionary::Entry{k.text, k.pos, {}, sub});
            continue;
        }
        TokenList value;
        int depth = 0;
        for (;;) {
            if (i >= t.size())
                failAt(k.pos, listKey, owner.scope(), "missing ';' after '" + k.text + "' in '" + out.scope() + "'");
            const Token& v = t[i];
            if (depth == 0 && v.isPunct(';')) {
                ++i;
                break;
            }
            if (depth == 0 && v.isPunct('}'))
                failAt(value.empty() ? k.pos : value.back().pos, listKey, owner.scope(),
                       "missing ';' after '" + k.text + "' in '" + out.scope() + "'");
            if (v.isPunct('(') || v.isPunct('[') || v.isPunct('{')) ++depth;
            if (v.isPunct(')') || v.isPunct(']') || v.isPunct('}')) --depth;
            value.push_back(v);
            ++i;
        }
        out.entries().push_back(Dictionary::Entry{k.text, k.pos, std::move(value), nullptr});
    }
}

const std::vector<std::string> kShapes = {"box", "cylinder", "sphere", "polygon", "halfSpace"};
const std::vector<std::string> kActions = {"delete", "material", "setFields", "wall"};

struct Region {
    std::string shape, name;
    Vec3 a, b; // box min/max, cylinder p1/p2, sphere centre, halfSpace point/normal
    double r = 0;
    std::vector<std::pair<double, double>> poly;
    double zMin = -1e300, zMax = 1e300;
    bool invert = false;
    std::string action, material;
    bool hasU = false;
    Vec3 U;
    bool hasGradU = false;
    double gradU[3][3] = {}; ///< OpenFOAM's grad(U): gradU[i][j] = dU_j/dx_i
    Vec3 origin; ///< where U is the given value
    double spacing = 0; ///< > 0: a wall region filled at this spacing instead of the lattice's
    double cells = 0; ///< cells of its bounding box at `spacing` (the points fillWall tries)
    SourcePos spacingPos; ///< of `spacing`, and the region's scope, for messages
    std::string scope;
    SourcePos pos; ///< of its type word

    /// U + (x - origin) . gradU
    Vec3 velocityAt(const Vec3& x) const {
        Vec3 u = U;
        if (hasGradU)
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) u[j] += (x[i] - origin[i]) * gradU[i][j];
        return u;
    }

    bool inside(Vec3 x, int dim, double eps) const {
        if (dim == 2) x.z = 0;
        if (shape == "box") {
            for (int e = 0; e < dim; ++e)
                if (x[e] < a[e] - eps || x[e] > b[e] + eps) return false;
            return true;
        }
        if (shape == "sphere") {
            Vec3 c = a;
            if (dim == 2) c.z = 0;
            return mag(x - c) <= r + eps;
        }
        if (shape == "cylinder") {
            Vec3 p1 = a, p2 = b;
            if (dim == 2) {
                p1.z = p2.z = 0;
                if (mag(p2 - p1) == 0) return mag(x - p1) <= r + eps; // axis along z: a circle
            }
            const Vec3 ax = p2 - p1;
            const double t = dot(x - p1, ax) / mag2(ax);
            const double L = mag(ax);
            if (t * L < -eps || t * L > L + eps) return false;
            return mag(x - p1 - t * ax) <= r + eps;
        }
        if (shape == "polygon") {
            if (dim == 3 && (x.z < zMin - eps || x.z > zMax + eps)) return false;
            bool in = false;
            for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
                const auto& pi = poly[i];
                const auto& pj = poly[j];
                if ((pi.second > x.y) != (pj.second > x.y) &&
                    x.x < (pj.first - pi.first) * (x.y - pi.second) / (pj.second - pi.second) + pi.first)
                    in = !in;
            }
            return in;
        }
        // halfSpace: the side the normal points to
        Vec3 p = a;
        if (dim == 2) p.z = 0;
        return dot(x - p, b) >= -eps;
    }
};

void boundsOf(const Region& g, Vec3& lo, Vec3& hi);

Region readRegion(const Dictionary& r, const std::string& shape, const SourcePos& shapePos, const Dictionary& top,
                  int dim, double scale, const std::string& name) {
    Region g;
    g.shape = shape;
    g.name = name;
    g.pos = shapePos;
    if (std::find(kShapes.begin(), kShapes.end(), shape) == kShapes.end()) {
        const std::string best = closestMatch(shape, kShapes);
        failAt(shapePos, "regions", top.scope(),
               "unknown region type '" + shape + "'" + (best.empty() ? "." : "; did you mean '" + best + "'?") +
                   " Valid types: box, cylinder, sphere, polygon, halfSpace");
    }
    std::vector<std::string> allowed = {"action", "fields", "invert", "spacing", "type"};
    if (shape == "box") allowed.insert(allowed.end(), {"min", "max"});
    if (shape == "cylinder") allowed.insert(allowed.end(), {"p1", "p2", "radius"});
    if (shape == "sphere") allowed.insert(allowed.end(), {"centre", "radius"});
    if (shape == "polygon") allowed.insert(allowed.end(), {"points", "zMin", "zMax"});
    if (shape == "halfSpace") allowed.insert(allowed.end(), {"point", "normal"});
    r.checkKeywords(allowed);
    auto positive = [&](const std::string& k) {
        const double v = r.get<double>(k);
        if (!(v > 0)) r.error(k, "expected a positive length, found " + num(v));
        return v * scale;
    };
    if (shape == "box") {
        g.a = scale * r.get<Vec3>("min");
        g.b = scale * r.get<Vec3>("max");
        for (int e = 0; e < dim; ++e)
            if (g.a[e] > g.b[e]) r.error("max", std::string("max is below min in ") + "xyz"[e]);
    } else if (shape == "cylinder") {
        g.a = scale * r.get<Vec3>("p1");
        g.b = scale * r.get<Vec3>("p2");
        g.r = positive("radius");
        if (mag(g.b - g.a) == 0) r.error("p2", "p1 and p2 are the same point: the axis has no length");
    } else if (shape == "sphere") {
        g.a = scale * r.get<Vec3>("centre");
        g.r = positive("radius");
    } else if (shape == "polygon") {
        const TokenList& t = r.stream("points");
        std::size_t i = 0;
        auto bad = [&](const std::string& m) {
            failAt(i < t.size() ? t[i].pos : r.keyPos("points"), "points", r.scope(), m);
        };
        if (i < t.size() && t[i].isNumber()) ++i; // optional count
        if (i >= t.size() || !t[i].isPunct('(')) bad("expected a list of points ((x y) (x y) ...)");
        ++i;
        while (i < t.size() && !t[i].isPunct(')')) {
            if (!t[i].isPunct('(')) bad("expected a point (x y), found '" + t[i].text + "'");
            ++i;
            std::vector<double> v;
            while (i < t.size() && t[i].isNumber()) v.push_back(t[i++].number);
            if (i >= t.size() || !t[i].isPunct(')') || v.size() < 2 || v.size() > 3)
                bad("wrong list length: expected a point of 2 numbers (x y) (or 3, z ignored)");
            ++i;
            g.poly.emplace_back(scale * v[0], scale * v[1]);
        }
        if (i >= t.size()) bad("expected ')' closing the list of points");
        if (t[0].isNumber() && static_cast<std::size_t>(t[0].number) != g.poly.size())
            failAt(t[0].pos, "points", r.scope(),
                   "wrong list length: the list says " + t[0].text + " points, found " + std::to_string(g.poly.size()));
        if (g.poly.size() < 3) r.error("points", "a polygon needs at least 3 points");
        if (r.found("zMin")) g.zMin = scale * r.get<double>("zMin");
        if (r.found("zMax")) g.zMax = scale * r.get<double>("zMax");
    } else {
        g.a = scale * r.get<Vec3>("point");
        g.b = r.get<Vec3>("normal");
        if (dim == 2) g.b.z = 0;
        if (mag(g.b) == 0) r.error("normal", "the normal is zero" + std::string(dim == 2 ? " in the x-y plane" : ""));
        g.b = (1.0 / mag(g.b)) * g.b;
    }
    g.invert = r.getOrDefault<bool>("invert", false);

    if (!r.found("action"))
        r.error("", "keyword 'action' is missing: valid actions: delete, material <name>, setFields, wall <name>");
    const TokenList& at = r.stream("action");
    if (at.empty() || !at[0].isWord())
        failAt(r.keyPos("action"), "action", r.scope(), "expected delete, material <name> or setFields");
    g.action = at[0].text;
    if (std::find(kActions.begin(), kActions.end(), g.action) == kActions.end()) {
        const std::string best = closestMatch(g.action, kActions);
        failAt(at[0].pos, "action", r.scope(),
               "unknown action '" + g.action + "'" + (best.empty() ? "." : "; did you mean '" + best + "'?") +
                   " Valid actions: delete, material <name>, setFields (with fields { U (..); }), wall <name>");
    }
    if (g.action == "material" || g.action == "wall") {
        if (at.size() != 2 || !(at[1].isWord() || at[1].kind == Token::Kind::string))
            failAt(at[0].pos, "action", r.scope(),
                   "expected '" + g.action + " <name>', e.g. 'action " + g.action +
                       (g.action == "wall" ? " blade;'" : " clay;'"));
        g.material = at[1].text; // the material's or the wall's name
    } else if (at.size() != 1) {
        failAt(at[1].pos, "action", r.scope(), "'" + g.action + "' takes no argument, found '" + at[1].text + "'");
    }
    if (r.found("spacing")) {
        if (g.action != "wall")
            r.error("spacing", "spacing (a wall filled at its own particle spacing) needs 'action wall <name>'");
        if (shape != "box" && shape != "cylinder" && shape != "sphere")
            r.error("spacing",
                    "spacing (a wall filled at its own particle spacing) is available for box, "
                    "cylinder and sphere regions, not for a " +
                        shape);
        if (g.invert) r.error("spacing", "spacing cannot fill an inverted region (it has no bounds)");
        g.spacing = positive("spacing");
        Vec3 lo, hi;
        boundsOf(g, lo, hi);
        g.cells = 1;
        for (int e = 0; e < dim; ++e) g.cells *= std::max(1.0, std::round((hi[e] - lo[e]) / g.spacing));
        g.spacingPos = r.keyPos("spacing");
        g.scope = r.scope();
    }
    if (r.found("fields")) {
        if (g.action == "delete" || g.action == "wall")
            r.error("fields", "fields cannot be set on particles that action " + g.action + " takes out of the soil");
        const Dictionary& f = r.subDict("fields");
        f.checkKeywords({"U", "gradU", "origin"});
        if (f.found("U")) {
            g.hasU = true;
            g.U = f.get<Vec3>("U");
            if (dim == 2 && g.U.z != 0) f.error("U", "a 2-D case needs U.z = 0");
        }
        if (f.found("gradU")) {
            // a linear field, U + (x - origin) . gradU (OpenFOAM's tensor order xx xy xz yx ... zz)
            const auto t = f.get<std::vector<double>>("gradU");
            if (t.size() != 9)
                f.error("gradU",
                        "expected a tensor of 9 components (xx xy xz yx yy yz zx zy zz) [1/s], found " +
                            std::to_string(t.size()));
            g.hasU = g.hasGradU = true;
            for (int k = 0; k < 9; ++k) g.gradU[k / 3][k % 3] = t[k];
            if (dim == 2 && (t[2] != 0 || t[5] != 0 || t[6] != 0 || t[7] != 0 || t[8] != 0))
                f.error("gradU", "a 2-D case has only the in-plane components xx xy yx yy");
            g.origin = scale * f.getOrDefault<Vec3>("origin", Vec3{});
        } else if (f.found("origin")) {
            f.error("origin", "origin is the point of a linear field: give gradU too");
        }
    } else if (g.action == "setFields") {
        r.error(
            "action",
            "setFields needs a 'fields { U (..); }' sub-dictionary (optionally with gradU and origin: a linear field)");
    }
    return g;
}

/// Bounding box of a box, cylinder or sphere region (exact: a cylinder's disc of radius r
/// reaches r sqrt(1 - n_e^2) along axis e, n its unit axis).
void boundsOf(const Region& g, Vec3& lo, Vec3& hi) {
    if (g.shape == "box") {
        lo = g.a;
        hi = g.b;
        return;
    }
    if (g.shape == "sphere") {
        lo = g.a - Vec3{g.r, g.r, g.r};
        hi = g.a + Vec3{g.r, g.r, g.r};
        return;
    }
    const Vec3 n = (1.0 / mag(g.b - g.a)) * (g.b - g.a);
    for (int e = 0; e < 3; ++e) {
        const double reach = g.r * std::sqrt(std::max(0.0, 1.0 - n[e] * n[e]));
        lo[e] = std::min(g.a[e], g.b[e]) - reach;
        hi[e] = std::max(g.a[e], g.b[e]) + reach;
    }
}

/// Why region g selects no point of the domain box [dlo, dhi] whatever the lattice ("" when it
/// may select some): its bounding box misses the box (2-D: in x-y), or a half-space has every
/// corner of the box behind its plane. Not for an inverted region.
std::string missesDomain(const Region& g, const Vec3& dlo, const Vec3& dhi, int dim, double eps,
                         const std::string& domain) {
    if (g.shape == "halfSpace") {
        Vec3 p = g.a;
        if (dim == 2) p.z = 0;
        double best = -1e300;
        Vec3 nearest;
        for (int k = 0; k < (dim == 3 ? 8 : 4); ++k) {
            const Vec3 x((k & 1) ? dhi.x : dlo.x, (k & 2) ? dhi.y : dlo.y, (k & 4) ? dhi.z : dlo.z);
            const double s = dot(x - p, g.b);
            if (s > best) {
                best = s;
                nearest = x;
            }
        }
        if (best >= -eps) return "";
        return "the side of its plane through " + str(p) + " that the normal " + str(g.b) + " points to misses " +
            domain + " " + str(dlo) + " " + str(dhi) + ": its nearest corner " + str(nearest) + " is " + num(-best) +
            " m behind the plane";
    }
    Vec3 lo, hi;
    if (g.shape == "polygon") {
        lo = Vec3{1e300, 1e300, g.zMin};
        hi = Vec3{-1e300, -1e300, g.zMax};
        for (const auto& q : g.poly) {
            lo.x = std::min(lo.x, q.first);
            hi.x = std::max(hi.x, q.first);
            lo.y = std::min(lo.y, q.second);
            hi.y = std::max(hi.y, q.second);
        }
    } else {
        boundsOf(g, lo, hi);
    }
    if (dim == 2) lo.z = hi.z = 0;
    for (int e = 0; e < dim; ++e)
        if (hi[e] < dlo[e] - eps || lo[e] > dhi[e] + eps)
            return "its " + std::string(g.shape == "box" ? "box " : "bounding box ") + str(lo) + " " + str(hi) +
                " does not meet " + domain + " " + str(dlo) + " " + str(dhi) + " (in " + "xyz"[e] + ")";
    return "";
}

/// The surface of region g nearest to the wall particle at x: the unit normal pointing out of the
/// wall (into the soil) and the distance to the surface, as a plane wall has them, so the ghosts
/// can extrapolate the soil's velocity (Zhu's beta). Box: its nearest face (inverted: the face the
/// particle lies furthest beyond); cylinder: the side or an end (inverted: the side); sphere:
/// radial; halfSpace: its plane. A polygon gets none (normal 0, distance 0). A box face at or beyond the lattice's extent [lo, hi] has no
/// soil beyond it and is not taken (a wall box at the edge of the domain faces inwards).
void surfaceOf(const Region& g, Vec3 x, int dim, const Vec3& lo, const Vec3& hi, Vec3& n, double& d) {
    n = Vec3{};
    d = 0;
    if (dim == 2) x.z = 0;
    const double sign = g.invert ? -1.0 : 1.0; // inverted: the wall lies outside the shape
    if (g.shape == "box" && !g.invert) {
        d = 1e300;
        for (int e = 0; e < dim; ++e)
            for (int side = 0; side < 2; ++side) {
                if (side ? g.b[e] >= hi[e] : g.a[e] <= lo[e]) continue; // no soil beyond this face
                const double de = side ? g.b[e] - x[e] : x[e] - g.a[e];
                if (de < d) {
                    d = de;
                    n = Vec3{};
                    n[e] = side ? 1.0 : -1.0;
                }
            }
    } else if (g.shape == "box") { // inverted: the soil is inside; the axis the particle is furthest out along
        for (int e = 0; e < dim; ++e) {
            const double below = g.a[e] - x[e], above = x[e] - g.b[e];
            if (below > d) {
                d = below;
                n = Vec3{};
                n[e] = 1.0;
            }
            if (above > d) {
                d = above;
                n = Vec3{};
                n[e] = -1.0;
            }
        }
    } else if (g.shape == "sphere" || g.shape == "cylinder") {
        Vec3 c = g.a, axis{0, 0, 0};
        double t = 0, L = 0;
        if (g.shape == "cylinder") {
            Vec3 p1 = g.a, p2 = g.b;
            if (dim == 2) p1.z = p2.z = 0;
            const Vec3 ax = p2 - p1;
            L = mag(ax);
            if (L > 0) {
                axis = (1.0 / L) * ax;
                t = dot(x - p1, axis);
            }
            c = p1 + t * axis;
        } else if (dim == 2) {
            c.z = 0;
        }
        const Vec3 rad = x - c;
        const double rho = mag(rad);
        if (rho == 0) return;
        n = (sign / rho) * rad;
        d = sign * (g.r - rho);
        if (g.shape == "cylinder" && !g.invert && L > 0 && dim == 3) { // an end nearer than the side
            if (t < d) {
                d = t;
                n = -1.0 * axis;
            }
            if (L - t < d) {
                d = L - t;
                n = axis;
            }
        }
    } else if (g.shape == "halfSpace") {
        Vec3 p = g.a;
        if (dim == 2) p.z = 0;
        d = sign * dot(x - p, g.b);
        n = -sign * g.b;
    }
    if (!(d > 0) || d > 1e299) {
        n = Vec3{};
        d = 0;
    }
}

/// Fill wall region g with particles at (about) its own spacing: its bounding box is cut into
/// n = round(L / spacing) cells along each edge of length L, and the cell centres inside the
/// region become particles with the cell's volume (a box is filled exactly). Points inside an
/// earlier filled region (the centre of a cross-shaped blade) are not repeated.
long fillWall(const Region& g, const std::vector<Region>& regions, int dim, int wi, const Vec3& latLo,
              const Vec3& latHi, RegionResult& res) {
    Vec3 lo, hi;
    boundsOf(g, lo, hi);
    int n[3] = {1, 1, 1};
    double h[3] = {1, 1, 1}, volume = 1;
    for (int e = 0; e < dim; ++e) {
        const double L = hi[e] - lo[e];
        n[e] = std::max(1, static_cast<int>(std::lround(L / g.spacing)));
        h[e] = L / n[e];
        volume *= h[e];
    }
    const double eps = 1e-6 * g.spacing;
    long made = 0;
    for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j)
            for (int i = 0; i < n[0]; ++i) {
                const int idx[3] = {i, j, k};
                Vec3 x;
                for (int e = 0; e < dim; ++e) x[e] = lo[e] + (idx[e] + 0.5) * h[e];
                if (!g.inside(x, dim, eps)) continue;
                bool earlier = false;
                for (const Region& o : regions) {
                    if (&o == &g) break;
                    if (o.spacing > 0 && o.inside(x, dim, eps)) earlier = true;
                }
                if (earlier) continue;
                res.extraWallX.push_back(x);
                res.extraWallVolume.push_back(volume);
                Vec3 n;
                double dist;
                surfaceOf(g, x, dim, latLo, latHi, n, dist);
                res.extraWallNormal.push_back(n);
                res.extraWallDistance.push_back(dist);
                res.extraWall.push_back(wi);
                ++made;
            }
    return made;
}

} // namespace

std::vector<Dictionary> dictList(const Dictionary& d, const std::string& key, std::vector<std::string>& types,
                                 std::vector<SourcePos>& typePos) {
    const TokenList& t = d.stream(key);
    std::vector<Dictionary> out;
    std::size_t i = 0;
    auto bad = [&](const std::string& m) { failAt(i < t.size() ? t[i].pos : d.keyPos(key), key, d.scope(), m); };
    long declared = -1;
    if (i < t.size() && t[i].isNumber()) declared = static_cast<long>(t[i++].number);
    if (i >= t.size() || !t[i].isPunct('(')) bad("expected a list ( type { ... } type { ... } )");
    ++i;
    while (i < t.size() && !t[i].isPunct(')')) {
        if (!t[i].isWord()) bad("expected a type word (e.g. box) followed by { ... }, found '" + t[i].text + "'");
        const Token& w = t[i++];
        if (i >= t.size() || !t[i].isPunct('{')) bad("expected '{' after '" + w.text + "'");
        const SourcePos open = t[i].pos;
        ++i;
        Dictionary r;
        r.setScope(key + "/" + w.text + " (" + key + " " + std::to_string(out.size()) + ")");
        r.setPos(w.pos);
        parseEntries(t, i, r, d, key, open);
        types.push_back(w.text);
        typePos.push_back(w.pos);
        out.push_back(std::move(r));
    }
    if (i >= t.size()) bad("expected ')' closing the list");
    ++i;
    if (i != t.size()) bad("nothing after the list");
    if (declared >= 0 && declared != static_cast<long>(out.size()))
        failAt(t[0].pos, key, d.scope(),
               "wrong list length: the list says " + std::to_string(declared) + " elements, found " +
                   std::to_string(out.size()));
    return out;
}

RegionResult applyRegions(const Dictionary& d, const Candidates& c, int dim, double scale, ParticleBudget& budget) {
    RegionResult res;
    res.keep.assign(c.size(), 1);
    res.material.assign(c.size(), -1);
    res.U.assign(c.size(), Vec3{});
    res.wall.assign(c.size(), -1);
    res.wallNormal.assign(c.size(), Vec3{});
    res.wallDistance.assign(c.size(), 0.0);
    if (!d.found("regions")) return res;

    std::vector<Region> regions;
    if (d.isDict("regions")) {
        const Dictionary& rd = d.subDict("regions");
        for (const auto& k : rd.keys()) {
            if (!rd.isDict(k)) rd.error(k, "expected a region sub-dictionary '" + k + " { type box; ... }'");
            const Dictionary& r = rd.subDict(k);
            if (!r.found("type")) r.error("", "keyword 'type' is missing (box, cylinder, sphere, polygon, halfSpace)");
            const std::string type = r.get<std::string>("type");
            regions.push_back(readRegion(r, type, r.stream("type")[0].pos, d, dim, scale, k + " (" + type + ")"));
        }
    } else {
        std::vector<std::string> types;
        std::vector<SourcePos> pos;
        const auto dicts = dictList(d, "regions", types, pos);
        for (std::size_t k = 0; k < dicts.size(); ++k)
            regions.push_back(
                readRegion(dicts[k], types[k], pos[k], d, dim, scale, std::to_string(k) + " (" + types[k] + ")"));
    }

    for (const Region& g : regions) { // count the filled regions' particles before making them
        if (!(g.spacing > 0)) continue;
        const std::string msg = budget.add(g.cells,
                                           "region " + g.name + ": spacing " + num(g.spacing) +
                                               " m cuts its bounding box into " + num(g.cells) + " cells");
        if (!msg.empty()) failAt(g.spacingPos, "spacing", g.scope, msg);
    }
    const double eps = 1e-6 * c.dx;
    const std::string domain = "the bounding box of the " + std::string(c.what == "cell" ? "mesh" : "blocks");
    for (const Region& g : regions) { // a region that can select nothing is a mistake (a filled one makes its own)
        if (g.invert || g.spacing > 0) continue;
        const std::string why = missesDomain(g, c.domainLo, c.domainHi, dim, eps, domain);
        if (!why.empty())
            failAt(g.pos, "regions", d.scope(),
                   "region " + g.name + " (action " + g.action + (g.material.empty() ? "" : " " + g.material) +
                       ") lies entirely outside the domain: " + why +
                       ". Check its coordinates (in the units of the vertices, scaled by convertToMeters)" +
                       (dim == 2 ? "; in 2-D only x and y count" : ""));
    }
    Vec3 latLo{1e300, 1e300, 1e300}, latHi{-1e300, -1e300, -1e300}; // the lattice's extent
    for (const Vec3& x : c.x)
        for (int e = 0; e < 3; ++e) {
            latLo[e] = std::min(latLo[e], x[e]);
            latHi[e] = std::max(latHi[e], x[e]);
        }
    for (const Region& g : regions) {
        int mi = -1, wi = -1;
        if (g.action == "wall") {
            auto it = std::find(res.wallNames.begin(), res.wallNames.end(), g.material);
            wi = static_cast<int>(it - res.wallNames.begin());
            if (it == res.wallNames.end()) res.wallNames.push_back(g.material);
        }
        if (g.action == "material") {
            auto it = std::find(res.materialNames.begin(), res.materialNames.end(), g.material);
            mi = static_cast<int>(it - res.materialNames.begin());
            if (it == res.materialNames.end()) res.materialNames.push_back(g.material);
        }
        long n = 0;
        for (std::size_t p = 0; p < c.size(); ++p) {
            if (!res.keep[p] || g.inside(c.x[p], dim, eps) == g.invert) continue;
            ++n;
            if (g.action == "delete" || g.action == "wall") {
                res.keep[p] = 0;
                if (g.action == "wall" && g.spacing == 0) {
                    res.wall[p] = wi;
                    surfaceOf(g, c.x[p], dim, latLo, latHi, res.wallNormal[p], res.wallDistance[p]);
                }
                continue;
            }
            if (mi >= 0) res.material[p] = mi;
            if (g.hasU) res.U[p] = g.velocityAt(c.x[p]);
        }
        if (g.spacing > 0) n = fillWall(g, regions, dim, wi, latLo, latHi, res);
        const std::string name = "region " + g.name + " " + g.action + (g.material.empty() ? "" : " " + g.material) +
            (g.spacing > 0 ? " filled at spacing " + num(g.spacing) + " m" : "");
        const std::string point = c.what == "cell" ? "cell centre" : "lattice point";
        if (n > 0)
            res.notes.push_back(name + ": " + std::to_string(n) + " particles");
        else if (g.spacing > 0)
            res.notes.push_back("Warning: " + name + " (" + g.pos.str() +
                                ") makes no particle: the centres of its cells " +
                                "lie outside it or in earlier filled regions");
        else
            res.notes.push_back("Warning: " + name + " (" + g.pos.str() + ") selects no particle: no " + point +
                                " that the regions before it left lies " + (g.invert ? "outside" : "inside") + " it");
    }
    return res;
}

} // namespace sgf::caseSetupDetail
