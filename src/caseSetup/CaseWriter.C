// writeParticleSetup: the start time folder (atomic), the bounding mesh, case.foam, stubs.
#include "caseSetup/CaseSetupDetail.H"
#include "cloud/CaseState.H"
#include "core/time/TimeFolders.H"
#include "io/AtomicFiles.H"
#include "io/FoamCloudIO.H"
#include "io/FoamFile.H"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace sgf {

namespace fs = std::filesystem;
using caseSetupDetail::num;

namespace {

/// nCells from the `note` of an existing owner file; -1 if unknown.
long meshCells(const fs::path& polyMesh) {
    try {
        const FoamHeader h = readFoamHeader(polyMesh / "owner");
        auto it = h.entries.find("note");
        if (it == h.entries.end()) return -1;
        const auto p = it->second.find("nCells:");
        if (p == std::string::npos) return -1;
        return std::atol(it->second.c_str() + p + 7);
    } catch (const std::exception&) { return -1; }
}

} // namespace

std::string startTimeName(const fs::path& caseDir) {
    const fs::path cd = caseDir / "system" / "controlDict";
    if (!fs::exists(cd)) return "0";
    const Dictionary d = Dictionary::fromFile(cd);
    const double t = d.getOrDefault<double>("startTime", 0.0);
    const int prec = d.getOrDefault<int>("timePrecision", 6);
    for (const auto& f : listTimeFolders(caseDir))
        if (std::abs(f.first - t) <= 1e-12 * std::max(1.0, std::abs(t))) return f.second;
    if (std::abs(t) < 1e-15) return "0";
    char b[64];
    std::snprintf(b, sizeof b, "%.*g", std::max(1, prec), t);
    return b;
}

void checkStartFolderReplaceable(const fs::path& caseDir, const std::string& timeName, bool overwrite) {
    if (!fs::exists(caseDir / timeName) || overwrite) return;
    const double t = std::strtod(timeName.c_str(), nullptr);
    std::string later;
    int n = 0;
    for (const auto& f : listTimeFolders(caseDir))
        if (f.first > t + 1e-12 * std::max(1.0, std::abs(t))) {
            if (n < 5) later += (n ? ", " : "") + f.second;
            ++n;
        }
    if (n == 0) return;
    throw InputError("setParticles: the start folder " + (caseDir / timeName).string() + " exists and " +
                     std::to_string(n) + " later time folder" + (n > 1 ? "s hold" : " holds") + " results (" + later +
                     (n > 5 ? ", ..." : "") + "): nothing was written. Use -overwrite to replace " + timeName +
                     " (the later folders are kept), or remove them first");
}

WriteReport writeParticleSetup(const ParticleSetup& s, const fs::path& caseDir, const WriteOptions& opt) {
    WriteReport r;
    r.timeName = startTimeName(caseDir);
    r.timeDir = caseDir / r.timeName;
    checkStartFolderReplaceable(caseDir, r.timeName, opt.overwrite);

    WriteFormat fmt{false, 12};
    const fs::path cd = caseDir / "system" / "controlDict";
    if (fs::exists(cd)) {
        const Dictionary d = Dictionary::fromFile(cd);
        fmt.binary = d.getWordOrDefault("writeFormat", {"ascii", "binary"}, "ascii") == "binary";
        fmt.precision = std::max(12, d.getOrDefault<int>("writePrecision", 6));
    }
    const CloudData soil = s.soilCloud();
    const CloudData walls = s.wallsCloud();
    std::vector<const CloudData*> clouds{&soil};
    if (walls.size() > 0) clouds.push_back(&walls);

    const fs::path polyMesh = caseDir / "constant" / "polyMesh";
    const bool haveMesh = fs::exists(polyMesh / "owner") || fs::exists(polyMesh / "owner.gz");
    const long cells = haveMesh ? meshCells(polyMesh) : 0;
    const bool writeMesh = !s.fromMesh && (!haveMesh || cells == 1);
    const auto box = paddedBoundingBox(clouds);
    if (writeMesh) {
        r.wroteMesh = true;
        r.notes.push_back("constant/polyMesh: one-cell box " + caseSetupDetail::str(box.first) + " " +
                          caseSetupDetail::str(box.second) + " enclosing the particles");
    } else {
        r.notes.push_back("constant/polyMesh kept" +
                          (cells > 0 ? " (" + std::to_string(cells) + " cells)" : std::string()) +
                          (s.fromMesh ? ": the mesh the particles were made from encloses the soil"
                                      : ": it is not setParticles' one-cell box") +
                          "; sphGeoFoam replaces it by the particles' bounding box when it writes");
        if (walls.size() > 0 && s.fromMesh)
            r.notes.push_back("the wall particles lie outside that mesh: foamToVTK snaps them onto its boundary "
                              "until sphGeoFoam writes its bounding mesh (ParaView reads them as they are)");
    }
    if (opt.dryRun) return r;

    if (writeMesh) writeBoundingMesh(caseDir, box.first, box.second);
    TimeFolderTransaction tx(caseDir, r.timeName);
    for (const CloudData* c : clouds) writeFoamCloud(tx.dir(), *c, fmt, r.timeName);
    writeFile(tx.dir() / "uniform" / "lagrangian" / soil.name / "cloudProperties", cloudGeometryText(s.geometry()));
    tx.commit();
    writeCaseFoam(caseDir);
    writeFoamSystemStubs(caseDir);
    return r;
}

} // namespace sgf
