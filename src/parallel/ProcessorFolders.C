#include "parallel/ProcessorFolders.H"

#include "core/args/ArgList.H"
#include "core/error/Error.H"
#include "core/time/TimeFolders.H"
#include "io/AtomicFiles.H"
#include "io/FoamFile.H"
#include "parallel/ListRecords.H"
#include "parallel/decomposition/DecompositionMethod.H"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <ostream>
#include <set>
#include <tuple>

namespace fs = std::filesystem;

namespace sgf {

namespace {

std::vector<std::string> selectTimes(const fs::path& dir, const TimeSelection& s) {
    std::vector<std::string> names;
    for (const auto& [t, name] : listTimeFolders(dir))
        if (s.range.empty() || timeSelected(s.range, t)) names.push_back(name);
    if (s.latestTime && !names.empty()) names.erase(names.begin(), names.end() - 1);
    return names;
}

/// The clouds of a time folder: lagrangian/<cloud> folders holding positions, by name.
std::vector<std::string> cloudsOf(const fs::path& timeDir) {
    std::vector<std::string> c;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(timeDir / "lagrangian", ec))
        if (e.is_directory() && fs::exists(e.path() / "positions")) c.push_back(e.path().filename().string());
    std::sort(c.begin(), c.end());
    return c;
}

/// The field files of a cloud folder (positions among them), by name; hidden and backup files skipped.
std::vector<std::string> fieldFiles(const fs::path& cloudDir) {
    std::vector<std::string> f;
    for (const auto& e : fs::directory_iterator(cloudDir)) {
        const std::string n = e.path().filename().string();
        if (e.is_regular_file() && n[0] != '.' && n.back() != '~') f.push_back(n);
    }
    std::sort(f.begin(), f.end());
    return f;
}

std::uint64_t fnv1a(const std::string& s) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    return h;
}

std::string decompositionId(const Partition& p, int n) {
    char b[24];
    std::snprintf(b, sizeof b, "%016llx",
                  static_cast<unsigned long long>(fnv1a(std::to_string(n) + p.toDictionaryText())));
    return b;
}

void copyTree(const fs::path& from, const fs::path& to) {
    std::error_code ec;
    fs::create_directories(to.parent_path(), ec);
    fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
    if (ec) throw RunError("cannot copy " + from.string() + " to " + to.string() + ": " + ec.message());
}

std::string recordText(const ProcessorFolders& pf, int proc, const std::string& fitted,
                       const std::vector<std::size_t>& counts) {
    std::string s = foamFileHeader("dictionary", "constant", "decomposition");
    s += "// written by decomposeParticles: which particles this processor folder holds\n\n";
    s += "numberOfSubdomains " + std::to_string(pf.nDomains) + ";\n";
    s += "processor       " + std::to_string(proc) + ";\n";
    s += "method          " + pf.method + ";\n";
    s += "decompositionId \"" + pf.id + "\";\n";
    s += "fittedOn        \"" + fitted + "\";\n";
    s += "particles       (";
    for (std::size_t k = 0; k < counts.size(); ++k) s += (k ? " " : "") + std::to_string(counts[k]);
    s += ");\n\n" + pf.partition.toDictionaryText() + foamFileFooter();
    return s;
}

/// Split every field file of `cloudDir` by `owner` into <proc>/<rel>/<file> for each processor.
void splitCloud(const fs::path& cloudDir, const std::vector<int>& owner, int n, const std::vector<fs::path>& procDirs,
                const fs::path& rel) {
    std::vector<std::vector<std::size_t>> pick(n);
    for (std::size_t i = 0; i < owner.size(); ++i) pick[owner[i]].push_back(i);
    for (const std::string& f : fieldFiles(cloudDir)) {
        const ListRecords r = ListRecords::read(cloudDir / f);
        if (r.size() != owner.size())
            throw InputError((cloudDir / f).string() + ": " + std::to_string(r.size()) + " elements, positions has " +
                             std::to_string(owner.size()));
        for (int k = 0; k < n; ++k) {
            fs::create_directories(procDirs[k] / rel);
            writeFile(procDirs[k] / rel / f, r.assemble(pick[k]));
        }
    }
}

} // namespace

std::vector<fs::path> listProcessorFolders(const fs::path& caseDir) {
    std::map<long, fs::path> found;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(caseDir, ec)) {
        const std::string n = e.path().filename().string();
        if (!e.is_directory() || n.rfind("processor", 0) != 0 || n.size() == 9) continue;
        if (n.find_first_not_of("0123456789", 9) != std::string::npos) continue;
        found[std::stol(n.substr(9))] = e.path();
    }
    std::vector<fs::path> p;
    for (auto& kv : found) p.push_back(kv.second);
    return p;
}

ProcessorFolders readProcessorFolders(const fs::path& caseDir) {
    const auto dirs = listProcessorFolders(caseDir);
    if (dirs.empty())
        throw InputError("the case " + caseDir.string() + " has no processor folders: run decomposeParticles first");
    ProcessorFolders pf;
    for (std::size_t k = 0; k < dirs.size(); ++k) {
        const fs::path expect = caseDir / ("processor" + std::to_string(k));
        if (dirs[k] != expect)
            throw InputError(
                expect.string() + " is missing (" + std::to_string(dirs.size()) +
                " processor folders found): the decomposition is incomplete; run decomposeParticles -force");
        const fs::path rec = expect / "constant" / "decomposition";
        if (!fs::exists(rec))
            throw InputError(rec.string() + " is missing: " + expect.string() +
                             " was not written by decomposeParticles; run decomposeParticles -force");
        const Dictionary d = Dictionary::fromFile(rec);
        const int n = d.get<int>("numberOfSubdomains");
        const std::string id = d.get<std::string>("decompositionId");
        if (d.get<int>("processor") != static_cast<int>(k))
            d.error("processor",
                    "this record is of processor " + std::to_string(d.get<int>("processor")) +
                        ", its folder is processor" + std::to_string(k));
        if (k == 0) {
            pf.nDomains = n;
            pf.id = id;
            pf.method = d.get<std::string>("method");
            pf.partition = Partition::fromDictionary(d.subDict("partition"), n);
        } else if (id != pf.id || n != pf.nDomains) {
            d.error("decompositionId",
                    expect.string() + " is of another decomposition (" + std::to_string(n) + " subdomains, id " + id +
                        ") than processor0 (" + std::to_string(pf.nDomains) + ", id " + pf.id +
                        "); run decomposeParticles -force");
        }
    }
    if (pf.nDomains != static_cast<int>(dirs.size()))
        throw InputError(caseDir.string() + ": the decomposition has " + std::to_string(pf.nDomains) +
                         " subdomains but " + std::to_string(dirs.size()) +
                         " processor folders are there; run decomposeParticles -force");
    return pf;
}

DecomposeResult decomposeCase(const fs::path& caseDir, const Dictionary& dict, const DecomposeOptions& opt) {
    const int n = numberOfSubdomains(dict);
    const std::vector<std::string> times = selectTimes(caseDir, opt.times);
    if (times.empty()) throw InputError("no time folders selected in " + caseDir.string() + ": nothing to decompose");
    const auto existing = listProcessorFolders(caseDir);
    if (!existing.empty() && !opt.force)
        throw InputError("the case is already decomposed (" + existing.front().filename().string() + " .. " +
                         existing.back().filename().string() +
                         "): use -force to replace the processor folders. Nothing was written.");

    // the cuts, fitted on the first time's clouds other than the walls
    const fs::path first = caseDir / times.front();
    const auto clouds = cloudsOf(first);
    std::vector<Vec3> fitPoints;
    std::string fitted = times.front();
    for (const std::string& c : clouds) {
        if (c == "walls") continue;
        const auto p = FoamFileReader(first / "lagrangian" / c / "positions").readPositionsList();
        fitPoints.insert(fitPoints.end(), p.begin(), p.end());
        fitted += " " + c;
    }
    if (fitPoints.empty())
        throw InputError(first.string() + " has no particle cloud (lagrangian/<cloud>/positions) to decompose");
    Decomposition dec = decompose(dict, fitPoints);
    ProcessorFolders pf;
    pf.nDomains = n;
    pf.method = dict.get<std::string>("method");
    pf.partition = std::move(dec.partition);
    pf.id = decompositionId(pf.partition, n);

    std::vector<std::unique_ptr<TimeFolderTransaction>> tx;
    std::vector<fs::path> procDirs;
    for (int k = 0; k < n; ++k) {
        tx.push_back(std::make_unique<TimeFolderTransaction>(caseDir, "processor" + std::to_string(k)));
        procDirs.push_back(tx.back()->dir());
        if (fs::exists(caseDir / "constant" / "polyMesh"))
            copyTree(caseDir / "constant" / "polyMesh", procDirs[k] / "constant" / "polyMesh");
        writeFile(procDirs[k] / "constant" / "decomposition", recordText(pf, k, fitted, dec.counts));
    }
    for (const std::string& t : times) {
        const fs::path td = caseDir / t;
        for (const std::string& c : cloudsOf(td)) {
            const auto pos = FoamFileReader(td / "lagrangian" / c / "positions").readPositionsList();
            splitCloud(td / "lagrangian" / c, pf.partition.owners(pos), n, procDirs, fs::path(t) / "lagrangian" / c);
        }
        if (fs::exists(td / "uniform"))
            for (int k = 0; k < n; ++k) copyTree(td / "uniform", procDirs[k] / t / "uniform");
        if (opt.log) *opt.log << "Time = " << t << "\n";
    }
    for (auto& x : tx) x->commit();
    for (const fs::path& old : existing) // a former decomposition into more subdomains
        if (std::stol(old.filename().string().substr(9)) >= n) fs::remove_all(old);

    DecomposeResult r;
    r.nDomains = n;
    r.times = times;
    r.counts = dec.counts;
    return r;
}

ReconstructResult reconstructCase(const fs::path& caseDir, const ReconstructOptions& opt) {
    const ProcessorFolders pf = readProcessorFolders(caseDir);
    const int n = pf.nDomains;
    const fs::path p0 = caseDir / "processor0";
    std::vector<std::string> times = selectTimes(p0, opt.times);
    if (opt.newTimes)
        times.erase(
            std::remove_if(times.begin(), times.end(), [&](const std::string& t) { return fs::exists(caseDir / t); }),
            times.end());
    ReconstructResult r;
    r.nDomains = n;
    for (const std::string& t : times) {
        std::set<std::string> clouds;
        for (int k = 0; k < n; ++k) {
            const fs::path td = caseDir / ("processor" + std::to_string(k)) / t;
            if (!fs::is_directory(td))
                throw InputError(td.string() + " is missing (processor0 has time " + t +
                                 "): the processor folders disagree; nothing was written for this time");
            for (const std::string& c : cloudsOf(td)) clouds.insert(c);
        }
        TimeFolderTransaction tx(caseDir, t);
        for (const std::string& c : clouds) {
            // every processor's elements of this cloud in the serial order: that of |origId|, as
            // setParticles numbers them (soil 0, 1, 2, ...; wall particles -1, -2, ...)
            std::vector<std::tuple<long, std::size_t, std::size_t>> order; // (serial index, processor, element)
            std::vector<fs::path> dirs;
            for (int k = 0; k < n; ++k) {
                const fs::path cd = caseDir / ("processor" + std::to_string(k)) / t / "lagrangian" / c;
                if (!fs::exists(cd / "positions")) continue;
                if (!fs::exists(cd / "origId"))
                    throw InputError(cd.string() + " has no origId: the particles cannot be put back in order");
                const auto ids = FoamFileReader(cd / "origId").readLabelList();
                for (std::size_t i = 0; i < ids.size(); ++i) // soil 0, 1, 2 ...; walls -1, -2, ...
                    order.emplace_back(ids[i] < 0 ? -1 - ids[i] : ids[i], dirs.size(), i);
                dirs.push_back(cd);
            }
            std::sort(order.begin(), order.end());
            for (std::size_t i = 1; i < order.size(); ++i)
                if (std::get<0>(order[i]) == std::get<0>(order[i - 1]))
                    throw InputError("cloud '" + c + "' at time " + t + ": particle " +
                                     std::to_string(std::get<0>(order[i])) + " (by origId) is held by " +
                                     dirs[std::get<1>(order[i - 1])].string() + " and " +
                                     dirs[std::get<1>(order[i])].string());
            std::vector<std::pair<std::size_t, std::size_t>> pick;
            for (const auto& o : order) pick.push_back({std::get<1>(o), std::get<2>(o)});
            const auto files = fieldFiles(dirs.front());
            fs::create_directories(tx.dir() / "lagrangian" / c);
            for (const std::string& f : files) {
                std::vector<ListRecords> parts;
                parts.reserve(dirs.size());
                for (const fs::path& d : dirs) {
                    if (!fs::exists(d / f))
                        throw InputError((d / f).string() + " is missing (" + (dirs.front() / f).string() +
                                         " is there)");
                    parts.push_back(ListRecords::read(d / f));
                }
                std::vector<const ListRecords*> ptr;
                for (const auto& p : parts) ptr.push_back(&p);
                writeFile(tx.dir() / "lagrangian" / c / f, ListRecords::assemble(ptr, pick));
            }
        }
        if (fs::exists(p0 / t / "uniform")) copyTree(p0 / t / "uniform", tx.dir() / "uniform");
        tx.commit();
        r.times.push_back(t);
        if (opt.log) *opt.log << "Time = " << t << "\n";
    }
    return r;
}

} // namespace sgf
