#include "parallel/decomposition/simple/Simple.H"

#include <numeric>

namespace sgf {

Simple::Simple(const Dictionary& c, int nDomains) : DecompositionMethod(nDomains) {
    c.checkKeywords({"n", "delta"});
    n_ = subdivisions(c, nDomains);
}

Partition Simple::fit(const std::vector<Vec3>& pts) const {
    std::vector<std::size_t> all(pts.size());
    std::iota(all.begin(), all.end(), 0);
    std::vector<double> cuts[3];
    for (int a = 0; a < 3; ++a) cuts[a] = balancedCuts(coordinates(pts, all, a), equalShares(pts.size(), n_[a]));
    Partition p;
    p.nDomains = nDomains_;
    p.nodes.reserve(1);
    p.addNode(0, {}, {}); // the root first (node 0), filled below
    // box (i, j, k): the z node's leaves under the y node under the root's child i
    std::vector<int> xs;
    for (int i = 0; i < n_[0]; ++i) {
        std::vector<int> ys;
        for (int j = 0; j < n_[1]; ++j) {
            std::vector<int> zs;
            for (int k = 0; k < n_[2]; ++k) zs.push_back(p.addLeaf(i + n_[0] * (j + n_[1] * k)));
            ys.push_back(p.addNode(2, cuts[2], zs));
        }
        xs.push_back(p.addNode(1, cuts[1], ys));
    }
    p.nodes[0].axis = 0;
    p.nodes[0].cuts = cuts[0];
    p.nodes[0].children = xs;
    return p;
}

SGF_REGISTER(DecompositionMethod, Simple, "simple",
             "nx x ny x nz boxes, each direction's cuts at equal particle shares (OpenFOAM's simple)")

} // namespace sgf
