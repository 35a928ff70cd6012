#include "parallel/decomposition/hierarchical/Hierarchical.H"

#include <algorithm>
#include <numeric>

namespace sgf {

Hierarchical::Hierarchical(const Dictionary& c, int nDomains) : DecompositionMethod(nDomains) {
    c.checkKeywords({"n", "delta", "order"});
    n_ = subdivisions(c, nDomains);
    const std::vector<std::string> orders{"xyz", "xzy", "yxz", "yzx", "zxy", "zyx"};
    const std::string o = c.found("order") ? c.getWord("order", orders) : "xyz";
    for (int k = 0; k < 3; ++k) order_[k] = o[k] - 'x';
}

int Hierarchical::build(Partition& p, const std::vector<Vec3>& pts, const std::vector<std::size_t>& idx, int level,
                        std::array<int, 3> index) const {
    if (level == 3) return p.addLeaf(index[0] + n_[0] * (index[1] + n_[1] * index[2]));
    const int a = order_[level];
    const std::vector<double> cuts = balancedCuts(coordinates(pts, idx, a), equalShares(idx.size(), n_[a]));
    const auto parts = splitByCuts(pts, idx, a, cuts);
    std::vector<int> children;
    for (int i = 0; i < n_[a]; ++i) {
        index[a] = i;
        children.push_back(build(p, pts, parts[i], level + 1, index));
    }
    return p.addNode(a, cuts, children);
}

Partition Hierarchical::fit(const std::vector<Vec3>& pts) const {
    std::vector<std::size_t> all(pts.size());
    std::iota(all.begin(), all.end(), 0);
    Partition p;
    p.nDomains = nDomains_;
    build(p, pts, all, 0, {0, 0, 0});
    p.makeLastNodeRoot();
    return p;
}

SGF_REGISTER(DecompositionMethod, Hierarchical, "hierarchical",
             "equal particle shares along the first direction of `order`, then within each along the next "
             "(OpenFOAM's hierarchical)")

} // namespace sgf
