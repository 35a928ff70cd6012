#include "parallel/DecomposedCase.H"

#include "core/error/Error.H"
#include "io/FoamCloudIO.H"
#include "core/Pstream/Pstream.H"

#include <algorithm>
#include <numeric>

namespace fs = std::filesystem;

namespace sgf {

DecomposedCase readDecomposedCase(const fs::path& caseDir) {
    DecomposedCase dc;
    dc.folders = readProcessorFolders(caseDir);
    if (dc.folders.nDomains != Pstream::nProcs())
        throw InputError(caseDir.string() + " is decomposed into " + std::to_string(dc.folders.nDomains) +
                         " processor folders but the run has " + std::to_string(Pstream::nProcs()) +
                         " processes: run mpirun -np " + std::to_string(dc.folders.nDomains) +
                         " sphGeoFoam -parallel, or decomposeParticles -force with numberOfSubdomains " +
                         std::to_string(Pstream::nProcs()));
    dc.processorDir = caseDir / ("processor" + std::to_string(Pstream::rank()));
    return dc;
}

CaseClouds readDecomposedClouds(const fs::path& caseDir, const DecomposedCase& dc, const std::string& timeName) {
    CaseClouds c = readCaseClouds(dc.processorDir, timeName);
    // every processor's wall particles, merged in the order setParticles made them
    std::vector<CloudData> parts;
    for (int k = 0; k < dc.folders.nDomains; ++k) {
        const fs::path t = caseDir / ("processor" + std::to_string(k)) / timeName;
        if (fs::exists(t / "lagrangian" / "walls" / "positions")) parts.push_back(readFoamCloud(t, "walls"));
    }
    if (parts.empty()) return c;
    CloudData all = parts.front();
    for (std::size_t p = 1; p < parts.size(); ++p) {
        const CloudData& q = parts[p];
        all.positions.insert(all.positions.end(), q.positions.begin(), q.positions.end());
        auto join = [](auto& to, const auto& from) {
            for (std::size_t k = 0; k < to.size() && k < from.size(); ++k)
                to[k].second.insert(to[k].second.end(), from[k].second.begin(), from[k].second.end());
        };
        join(all.labelFields, q.labelFields);
        join(all.scalarFields, q.scalarFields);
        join(all.vectorFields, q.vectorFields);
        join(all.symmTensorFields, q.symmTensorFields);
    }
    const std::vector<long>& id = requireField(all.findLabel("origId"), all.size(), "walls origId");
    std::vector<std::size_t> order(all.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return id[a] > id[b]; });
    c.walls = subset(all, order);
    c.walls.name = "walls";
    c.hasWalls = true;
    return c;
}

} // namespace sgf
