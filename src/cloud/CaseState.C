#include "cloud/CaseState.H"
#include "core/Pstream/Pstream.H"
#include "cloud/SphCloud.H"
#include "io/AtomicFiles.H"
#include "io/FoamFile.H"
#include "io/Hdf5CloudIO.H"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace sgf {

namespace fs = std::filesystem;

namespace {
std::string num(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}
std::string wordList(const std::vector<std::string>& w) {
    std::string s = "(";
    for (std::size_t i = 0; i < w.size(); ++i) s += (i ? " " : "") + w[i];
    return s + ")";
}
/// <case>/<caseName>.h5, the run's HDF5 file (caseName: the case folder's own name).
fs::path h5Path(const fs::path& caseDir) {
    fs::path abs = fs::absolute(caseDir).lexically_normal();
    if (abs.filename().empty()) abs = abs.parent_path(); // "case/" and "." end in a separator
    return caseDir / (abs.filename().string() + ".h5");
}
} // namespace

CloudGeometry readCloudGeometry(const fs::path& timeDir, const std::string& cloud) {
    const fs::path p = timeDir / "uniform" / "lagrangian" / cloud / "cloudProperties";
    if (!fs::exists(p)) throw InputError("cannot find " + p.string() + " (written by setParticles with the particles)");
    const Dictionary d = Dictionary::fromFile(p);
    CloudGeometry g;
    g.dim = d.get<int>("dimension");
    if (g.dim != 2 && g.dim != 3) d.error("dimension", "expected 2 or 3");
    g.spacing = d.get<double>("particleSpacing");
    g.materialNames = d.get<std::vector<std::string>>("materials");
    g.wallNames = d.getOrDefault<std::vector<std::string>>("walls", {});
    return g;
}

std::string cloudGeometryText(const CloudGeometry& g) {
    std::ostringstream s;
    s << foamFileHeader("dictionary", "", "cloudProperties") << "geometry        positions;\n"
      << "dimension       " << g.dim << ";\nparticleSpacing " << num(g.spacing) << ";\n"
      << "materials       " << wordList(g.materialNames) << ";\nwalls           " << wordList(g.wallNames) << ";\n";
    return s.str();
}

RestartInfo readRestartInfo(const fs::path& timeDir) {
    RestartInfo r;
    const fs::path p = timeDir / "uniform" / "time";
    if (!fs::exists(p)) return r;
    const Dictionary d = Dictionary::fromFile(p);
    r.value = d.get<double>("value");
    r.index = d.getOrDefault<long>("index", 0);
    r.deltaT = d.getOrDefault<double>("deltaT", 0.0);
    r.integratorMemory = d.getOrDefault<double>("integratorMemory", 0.0);
    r.found = true;
    return r;
}

CaseClouds readCaseClouds(const fs::path& caseDir, const std::string& timeName, const std::string& cloud) {
    CaseClouds c;
    const fs::path dir = caseDir / timeName;
    c.geometry = readCloudGeometry(dir, cloud);
    if (fs::exists(dir / "lagrangian" / cloud / "positions")) {
        c.soil = readFoamCloud(dir, cloud);
        if (fs::exists(dir / "lagrangian" / "walls" / "positions")) {
            c.walls = readFoamCloud(dir, "walls");
            c.hasWalls = true;
        }
    } else {
        const fs::path h5 = h5Path(caseDir);
        if (!fs::exists(h5))
            throw InputError("time " + timeName + " has no " + (dir / "lagrangian" / cloud / "positions").string() +
                             " and there is no " + h5.string());
        c.soil = hdf5ReadCloud(h5, timeName, cloud);
        auto clouds = hdf5ListClouds(h5, timeName);
        if (std::find(clouds.begin(), clouds.end(), "walls") != clouds.end()) {
            c.walls = hdf5ReadCloud(h5, timeName, "walls");
            c.hasWalls = true;
        }
    }
    c.soil.name = cloud;
    c.walls.name = "walls";
    return c;
}

StateWriter::StateWriter(const Time& runTime, const SphCloud& cloud) : cloud_(cloud) {
    if (runTime.outputFormat() != "foam") {
        if (runTime.timesDir() != runTime.caseDir())
            throw InputError(runTime.controlDictPath().string() +
                             ": outputFormat hdf5 or both is not yet supported in a parallel run (docs/parallel.md); "
                             "use outputFormat foam");
        const fs::path h5 = h5Path(runTime.caseDir());
        h5_ = std::make_unique<Hdf5CloudWriter>(h5, true, runTime.value());
        // the start state goes into the run file too, so ParaView's XDMF view starts at it
        bool haveStart = false;
        for (const auto& t : hdf5ListTimes(h5)) haveStart |= t.second == runTime.startTimeName();
        if (!haveStart) {
            const CloudData soil = cloud_.soilData(), walls = cloud_.wallsData();
            std::vector<const CloudData*> clouds{&soil};
            if (walls.size() > 0) clouds.push_back(&walls);
            h5_->write(runTime.value(), runTime.startTimeName(), clouds);
        }
    }
    if (Pstream::master()) { // (the case's, once)
        writeCaseFoam(runTime.caseDir());
        writeFoamSystemStubs(runTime.caseDir());
    }
}

StateWriter::~StateWriter() = default;

fs::path StateWriter::write(const Time& runTime, const std::string& name) {
    const CloudData soil = cloud_.soilData();
    const CloudData walls = cloud_.wallsData();
    std::vector<const CloudData*> clouds{&soil};
    if (walls.size() > 0 || !cloud_.geometry().wallNames.empty()) clouds.push_back(&walls);

    // grow the bounding mesh so it encloses every particle of every written time
    auto box = paddedBoundingBox(clouds);
    bool grow = !haveBox_;
    for (int d = 0; d < 3; ++d)
        if (box.first[d] < lo_[d] || box.second[d] > hi_[d]) grow = true;
    if (grow) {
        if (haveBox_)
            for (int d = 0; d < 3; ++d) {
                box.first[d] = std::min(box.first[d], lo_[d]);
                box.second[d] = std::max(box.second[d], hi_[d]);
            }
        lo_ = box.first;
        hi_ = box.second;
        haveBox_ = true;
        writeBoundingMesh(runTime.timesDir(), lo_, hi_);
    }

    TimeFolderTransaction tx(runTime.timesDir(), name);
    if (runTime.outputFormat() != "hdf5") {
        const WriteFormat fmt{runTime.binary(), runTime.writePrecision()};
        for (const CloudData* c : clouds) writeFoamCloud(tx.dir(), *c, fmt, name);
    }
    if (h5_) h5_->write(runTime.value(), name, clouds);
    fs::create_directories(tx.dir() / "uniform" / "lagrangian" / soil.name);
    writeFile(tx.dir() / "uniform" / "lagrangian" / soil.name / "cloudProperties",
              cloudGeometryText(cloud_.geometry()));
    std::ostringstream t;
    t << foamFileHeader("dictionary", name + "/uniform", "time") << "value           " << num(runTime.value())
      << ";\nname            \"" << name << "\";\nindex           " << runTime.timeIndex() << ";\ndeltaT          "
      << num(runTime.deltaT()) << ";\nintegratorMemory " << num(cloud_.integratorMemory()) << ";\n";
    writeFile(tx.dir() / "uniform" / "time", t.str());
    tx.commit();
    return tx.target();
}

} // namespace sgf
