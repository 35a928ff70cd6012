// buildParticleSetup: the setParticlesDict top level (units, dimension, spacing, zones ->
// materials, densities) around the lattice/mesh, regions, walls and initial stress.
#include "caseSetup/CaseSetupDetail.H"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

namespace sgf {

namespace caseSetupDetail {

void failAt(const SourcePos& pos, const std::string& key, const std::string& scope, const std::string& msg) {
    throw InputError(pos.str() + ": keyword '" + key + "'" + (scope.empty() ? "" : " in '" + scope + "'") + ": " + msg);
}

std::string num(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

std::string str(const Vec3& v) { return "(" + num(v.x) + " " + num(v.y) + " " + num(v.z) + ")"; }

} // namespace caseSetupDetail

using namespace caseSetupDetail;

namespace {

std::string zoneWhere(const Candidates& c, int z) {
    if (z < 0 || z >= static_cast<int>(c.zonePos.size()) || c.zonePos[z].line <= 0) return "";
    return " (" + c.what + " at " + c.zonePos[z].str() + ")";
}

int indexOf(std::vector<std::string>& names, const std::string& n) {
    auto it = std::find(names.begin(), names.end(), n);
    if (it != names.end()) return static_cast<int>(it - names.begin());
    names.push_back(n);
    return static_cast<int>(names.size()) - 1;
}

} // namespace

ParticleSetup buildParticleSetup(const Dictionary& d, const SetupOptions& opt) {
    d.checkKeywordsAllowingVariables({"convertToMeters", "scale", "dimension", "particleSpacing", "vertices", "blocks",
                                      "edges", "boundary", "patches", "defaultPatch", "mergePatchPairs", "materials",
                                      "defaultMaterial", "density", "initialStress", "regions", "walls",
                                      "maxParticles"});
    ParticleSetup s;
    s.fromMesh = opt.fromMesh;
    if (!d.found("dimension")) d.error("", "keyword 'dimension' is missing: 2 (plane strain, x-y) or 3");
    s.dim = d.get<int>("dimension");
    if (s.dim != 2 && s.dim != 3) d.error("dimension", "expected 2 (plane strain, x-y) or 3");
    if (d.found("convertToMeters") && d.found("scale")) d.error("scale", "give convertToMeters or scale, not both");
    const std::string scaleKey = d.found("scale") ? "scale" : "convertToMeters";
    const double scale = d.getOrDefault<double>(scaleKey, 1.0);
    if (!(scale > 0)) d.error(scaleKey, "expected a positive factor");
    double spacing = 0;
    if (d.found("particleSpacing")) {
        spacing = d.get<double>("particleSpacing") * scale;
        if (!(spacing > 0)) d.error("particleSpacing", "expected a positive spacing");
    }
    if (d.found("edges")) {
        const TokenList& t = d.stream("edges");
        const bool empty = (t.size() == 2 && t[0].isPunct('(') && t[1].isPunct(')')) ||
            (t.size() == 3 && t[0].isNumber() && t[0].number == 0);
        if (!empty) d.error("edges", "curved edges are not supported: particles need straight blocks (use edges ();)");
    }

    ParticleBudget budget = particleBudget(d);
    Candidates c = opt.fromMesh ? meshCandidates(opt.caseDir, d, s.dim, scale, spacing, s.notes)
                                : buildBlockLattice(d, s.dim, scale, spacing, budget);
    if (opt.fromMesh) {
        const std::string msg =
            budget.add(double(c.size()), "constant/polyMesh has " + std::to_string(c.size()) + " cells");
        if (!msg.empty()) d.error("", msg);
    }
    s.dx = c.dx;
    s.nCandidates = static_cast<long>(c.size());
    s.zoneNames = c.zoneNames;

    // zones -> materials
    if (!d.found("materials"))
        d.error("",
                "keyword 'materials' is missing: give each zone a material, e.g. materials { " +
                    (c.zoneNames.empty() ? std::string("zone") : c.zoneNames[0]) + " sand; }");
    const Dictionary& md = d.subDict("materials");
    std::vector<std::string> all; // every material named, in order
    std::vector<int> zoneMat(c.zoneNames.size(), -1);
    for (const std::string& k : md.keys()) {
        auto it = std::find(c.zoneNames.begin(), c.zoneNames.end(), k);
        if (it == c.zoneNames.end()) {
            const std::string best = closestMatch(k, c.zoneNames);
            std::string zones;
            for (const auto& z : c.zoneNames) zones += (zones.empty() ? "" : ", ") + z;
            md.error(k,
                     "'" + k + "' is not a zone of the " + c.what + "s" +
                         (best.empty() ? "" : "; did you mean '" + best + "'?") +
                         " Zones: " + (zones.empty() ? std::string("none") : zones));
        }
        if (md.isDict(k)) md.error(k, "expected 'zone material;', e.g. '" + k + " sand;'");
        zoneMat[it - c.zoneNames.begin()] = indexOf(all, md.get<std::string>(k));
    }
    for (std::size_t z = 0; z < c.zoneNames.size(); ++z)
        if (zoneMat[z] < 0)
            md.error("",
                     "zone '" + c.zoneNames[z] + "'" + zoneWhere(c, static_cast<int>(z)) + " has no material: add '" +
                         c.zoneNames[z] + " <material>;' to materials");
    int defaultMat = -1;
    if (d.found("defaultMaterial")) defaultMat = indexOf(all, d.get<std::string>("defaultMaterial"));
    long unzoned = 0;
    for (int z : c.zone) unzoned += z < 0;
    if (unzoned > 0 && defaultMat < 0)
        d.error("materials",
                std::to_string(unzoned) + " " + c.what + (opt.fromMesh ? "s" : " particles") + " are in no zone" +
                    (opt.fromMesh ? " (cellZone)" : " (a block without a zone name)") +
                    ": name the zone or give them a material with 'defaultMaterial sand;'");

    // regions
    const RegionResult rr = applyRegions(d, c, s.dim, scale, budget);
    std::vector<int> regionMat;
    for (const auto& n : rr.materialNames) regionMat.push_back(indexOf(all, n));
    std::vector<int> matOf(c.size(), -1);
    std::vector<long> used(all.size(), 0);
    long kept = 0;
    for (std::size_t p = 0; p < c.size(); ++p) {
        if (!rr.keep[p]) continue;
        ++kept;
        matOf[p] = rr.material[p] >= 0 ? regionMat[rr.material[p]] : c.zone[p] >= 0 ? zoneMat[c.zone[p]] : defaultMat;
        ++used[matOf[p]];
    }
    s.notes.insert(s.notes.end(), rr.notes.begin(), rr.notes.end());
    if (kept == 0)
        d.error(d.found("regions") ? "regions" : "",
                "no soil particles are left (" + std::to_string(c.size()) +
                    (opt.fromMesh ? " cells" : " lattice points") +
                    (d.found("regions") ? ", all deleted by the regions)" : ")"));

    // material index order: as named (zones, defaultMaterial, regions); unused ones dropped
    std::vector<int> newIndex(all.size(), -1);
    for (std::size_t m = 0; m < all.size(); ++m) {
        if (!used[m]) {
            s.notes.push_back("material '" + all[m] + "' has no particles and is left out");
            continue;
        }
        newIndex[m] = static_cast<int>(s.materialNames.size());
        s.materialNames.push_back(all[m]);
    }
    // densities
    std::unique_ptr<Dictionary> props;
    const auto propsFile = opt.caseDir / "constant" / "cloudProperties";
    const Dictionary* dens = d.findDict("density");
    if (d.found("density") && !dens) d.subDict("density"); // throws: not a dictionary
    for (const std::string& m : s.materialNames) {
        double rho = 0;
        if (dens && dens->found(m)) {
            rho = dens->get<double>(m);
            if (!(rho > 0)) dens->error(m, "expected a positive density [kg/m^3]");
        } else {
            if (!props && std::filesystem::exists(propsFile))
                props = std::make_unique<Dictionary>(Dictionary::fromFile(propsFile));
            const std::string key = "materials/" + m + "/rho";
            if (props && props->found(key)) {
                rho = props->get<double>(key);
                s.notes.push_back("density of '" + m + "' (" + num(rho) + " kg/m^3) from " + propsFile.string());
            } else if (dens) {
                dens->error("", "no density for material '" + m + "': add '" + m + " 2650;' (kg/m^3)");
            } else {
                d.error("",
                        "keyword 'density' is missing: give the density of each material, e.g. density { " + m +
                            " 2650; } (kg/m^3)");
            }
        }
        s.materialDensity.push_back(rho);
    }

    // soil particles
    for (std::size_t p = 0; p < c.size(); ++p) {
        if (!rr.keep[p]) continue;
        const int m = newIndex[matOf[p]];
        const double rho = s.materialDensity[m];
        s.soil.x.push_back(c.x[p]);
        s.soil.mass.push_back(rho * c.volume[p]);
        s.soil.rho.push_back(rho);
        s.soil.material.push_back(m);
        s.soil.zone.push_back(c.zone[p]);
        s.soil.U.push_back(rr.U[p]);
    }
    initialStress(d, opt.caseDir, s);
    buildWalls(d, s.dim, scale, c, s.materialDensity[0], budget, s);
    // walls made of lattice points by regions (action wall <name>): a container of any shape, a
    // vane blade. Each particle gets the normal and distance of its region's nearest surface
    // (Regions.C, surfaceOf); a polygon's get none (the solver then needs noSlip and betaMax 1)
    for (std::size_t k = 0; k < rr.wallNames.size(); ++k) {
        if (std::find(s.wallNames.begin(), s.wallNames.end(), rr.wallNames[k]) != s.wallNames.end())
            d.error("regions", "wall '" + rr.wallNames[k] + "' is made by a region and in walls { } too: use one");
        const int id = static_cast<int>(s.wallNames.size());
        s.wallNames.push_back(rr.wallNames[k]);
        s.wallLayers.push_back(0);
        long made = 0;
        auto add = [&](const Vec3& x, double volume, const Vec3& n, double dist) {
            s.walls.x.push_back(x);
            s.walls.wallId.push_back(id);
            s.walls.normal.push_back(n);
            s.walls.distance.push_back(dist);
            s.walls.mass.push_back(s.materialDensity[0] * volume);
            s.walls.U.push_back(Vec3{});
            ++made;
        };
        for (std::size_t p = 0; p < c.size(); ++p)
            if (rr.wall[p] == static_cast<int>(k)) add(c.x[p], c.volume[p], rr.wallNormal[p], rr.wallDistance[p]);
        for (std::size_t p = 0; p < rr.extraWall.size(); ++p) // box/cylinder/sphere filled at their own spacing
            if (rr.extraWall[p] == static_cast<int>(k))
                add(rr.extraWallX[p], rr.extraWallVolume[p], rr.extraWallNormal[p], rr.extraWallDistance[p]);
        s.notes.push_back("wall '" + rr.wallNames[k] + "': " + std::to_string(made) + " particles made from a region");
    }
    return s;
}

CloudData ParticleSetup::soilCloud() const {
    CloudData c;
    c.name = "soil";
    c.positions = soil.x;
    std::vector<long> mat(soil.material.begin(), soil.material.end()), id(soil.size());
    for (std::size_t i = 0; i < id.size(); ++i) id[i] = static_cast<long>(i);
    c.labelFields = {{"material", mat}, {"origId", id}};
    // the start folder carries the fields the solver writes, so probes and ParaView see them from t0
    const std::size_t n = soil.size();
    c.scalarFields = {{"mass", soil.mass}, {"rho", soil.rho}, {"epsilonP", std::vector<double>(n, 0.0)}};
    c.vectorFields = {{"U", soil.U}, {"displacement", std::vector<Vec3>(n)}};
    c.symmTensorFields = {{"sigma", soil.sigma}};
    return c;
}

CloudData ParticleSetup::wallsCloud() const {
    CloudData c;
    c.name = "walls";
    c.positions = walls.x;
    std::vector<long> wid(walls.wallId.begin(), walls.wallId.end()), id(walls.size());
    for (std::size_t i = 0; i < id.size(); ++i) id[i] = -1 - static_cast<long>(i);
    c.labelFields = {{"wallId", wid}, {"origId", id}};
    c.scalarFields = {{"mass", walls.mass}, {"wallDistance", walls.distance}};
    c.vectorFields = {{"wallNormal", walls.normal}};
    if (walls.hasU) c.vectorFields.emplace_back("U", walls.U);
    return c;
}

CloudGeometry ParticleSetup::geometry() const {
    CloudGeometry g;
    g.dim = dim;
    g.spacing = dx;
    g.materialNames = materialNames;
    g.wallNames = wallNames;
    return g;
}

} // namespace sgf
