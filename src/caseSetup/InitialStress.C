// Initial stress of the soil particles: zero, or geostatic (overburden along gravity).
#include "caseSetup/CaseSetupDetail.H"

#include <algorithm>
#include <cmath>
#include <map>

namespace sgf::caseSetupDetail {

void initialStress(const Dictionary& d, const std::filesystem::path& caseDir, ParticleSetup& s) {
    s.soil.sigma.assign(s.soil.size(), SymmTensor{});
    if (!d.found("initialStress")) return;
    const Dictionary& is = d.subDict("initialStress");
    const std::string type = is.getWord("type", {"zero", "geostatic"});
    if (type == "zero") {
        is.checkKeywords({"type"});
        return;
    }
    is.checkKeywords({"type", "gravity", "K0", "surface"});
    Vec3 g;
    std::string gFrom = "initialStress";
    if (is.found("gravity")) {
        g = is.get<Vec3>("gravity");
    } else {
        const auto cp = caseDir / "constant" / "cloudProperties";
        bool have = false;
        if (std::filesystem::exists(cp)) {
            const Dictionary props = Dictionary::fromFile(cp);
            if (props.found("gravity")) {
                g = props.get<Vec3>("gravity");
                have = true;
                gFrom = cp.string();
            }
        }
        if (!have)
            is.error("",
                     "keyword 'gravity' is missing (e.g. gravity (0 -9.81 0); it may also come from "
                     "constant/cloudProperties)");
    }
    if (!(mag(g) > 0)) is.error(is.found("gravity") ? "gravity" : "", "gravity is zero: no geostatic stress");
    if (s.dim == 2 && g.z != 0) is.error(is.found("gravity") ? "gravity" : "", "a 2-D case needs gravity.z = 0");
    const double K0 = is.get<double>("K0");
    if (!(K0 >= 0)) is.error("K0", "expected K0 >= 0");
    const double gm = mag(g);
    const Vec3 u = (-1.0 / gm) * g; // up
    const double dx = s.dx;

    // lateral directions
    Vec3 t1, t2;
    if (s.dim == 2) {
        t1 = Vec3(-u.y, u.x, 0);
    } else {
        int e = 0;
        for (int q = 1; q < 3; ++q)
            if (std::abs(u[q]) < std::abs(u[e])) e = q;
        Vec3 a;
        a[e] = 1;
        t1 = a - dot(a, u) * u;
        t1 = (1.0 / mag(t1)) * t1;
        t2 = cross(u, t1);
    }
    const std::size_t n = s.soil.size();
    std::vector<double> h(n);
    double hmax = -1e300;
    for (std::size_t p = 0; p < n; ++p) {
        h[p] = dot(s.soil.x[p], u);
        hmax = std::max(hmax, h[p]);
    }
    const bool given = is.found("surface");
    const double surface = given ? is.get<double>("surface") : 0;
    if (given && surface < hmax - 1e-9 * std::max(1.0, std::abs(hmax)))
        is.error("surface",
                 "the surface (" + num(surface) + " m along -gravity) is below the highest particle (" + num(hmax) +
                     " m): particles above it would be in tension. 'surface' is in metres "
                     "(not scaled by convertToMeters); leave it out to use the top of each column");

    // columns: particles on the same lattice line along gravity
    const Vec3 x0 = s.soil.x.front();
    std::map<std::pair<long, long>, std::vector<std::size_t>> columns;
    for (std::size_t p = 0; p < n; ++p) {
        const Vec3 r = s.soil.x[p] - x0;
        columns[{std::lround(dot(r, t1) / dx), s.dim == 3 ? std::lround(dot(r, t2) / dx) : 0L}].push_back(p);
    }
    std::vector<double> sv(n, 0.0);
    for (auto& col : columns) {
        auto& m = col.second;
        std::sort(m.begin(), m.end(), [&](std::size_t a, std::size_t b) { return h[a] > h[b]; });
        const double top = given ? surface : h[m[0]] + 0.5 * dx;
        double load = s.soil.rho[m[0]] * (top - h[m[0]]); // integral of rho dz from the top
        sv[m[0]] = load;
        for (std::size_t k = 1; k < m.size(); ++k) {
            const std::size_t a = m[k - 1], b = m[k];
            const double gap = h[a] - h[b];
            const double filled = gap <= 1.5 * dx ? 0.5 * gap : 0.5 * dx; // a hole carries nothing
            load += s.soil.rho[a] * filled + s.soil.rho[b] * filled;
            sv[b] = load;
        }
    }
    for (std::size_t p = 0; p < n; ++p) {
        const double v = -gm * sv[p]; // compression negative
        const double uu[3] = {u.x, u.y, u.z};
        const double k = K0 * v, c = (1 - K0) * v;
        auto z = [](double x) { return x + 0.0; }; // no -0 in the files
        s.soil.sigma[p] = SymmTensor(z(k + c * uu[0] * uu[0]), z(c * uu[0] * uu[1]), z(c * uu[0] * uu[2]),
                                     z(k + c * uu[1] * uu[1]), z(c * uu[1] * uu[2]), z(k + c * uu[2] * uu[2]));
    }
    s.notes.push_back("initial stress: geostatic, gravity " + str(g) + " (from " + gFrom + "), K0 " + num(K0) +
                      ", surface " + (given ? num(surface) + " m" : std::string("the top of each column")) + ", " +
                      std::to_string(columns.size()) + " columns");
}

} // namespace sgf::caseSetupDetail
