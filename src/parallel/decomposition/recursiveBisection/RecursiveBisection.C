#include "parallel/decomposition/recursiveBisection/RecursiveBisection.H"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sgf {

RecursiveBisection::RecursiveBisection(const Dictionary& c, int nDomains) : DecompositionMethod(nDomains) {
    c.checkKeywords(std::vector<std::string>{});
}

int RecursiveBisection::build(Partition& p, const std::vector<Vec3>& pts, const std::vector<std::size_t>& idx,
                              int first, int count) const {
    if (count == 1) return p.addLeaf(first);
    int axis = 0;
    double longest = -1;
    for (int a = 0; a < 3; ++a) {
        double lo = HUGE_VAL, hi = -HUGE_VAL;
        for (std::size_t i : idx) {
            lo = std::min(lo, pts[i][a]);
            hi = std::max(hi, pts[i][a]);
        }
        if (!idx.empty() && hi - lo > longest) {
            longest = hi - lo;
            axis = a;
        }
    }
    const int low = count / 2;
    const std::size_t nLow = static_cast<std::size_t>(std::llround(double(idx.size()) * low / count));
    const std::vector<double> cuts = balancedCuts(coordinates(pts, idx, axis), {nLow, idx.size() - nLow});
    const auto parts = splitByCuts(pts, idx, axis, cuts);
    const int a = build(p, pts, parts[0], first, low);
    const int b = build(p, pts, parts[1], first + low, count - low);
    return p.addNode(axis, cuts, {a, b});
}

Partition RecursiveBisection::fit(const std::vector<Vec3>& pts) const {
    std::vector<std::size_t> all(pts.size());
    std::iota(all.begin(), all.end(), 0);
    Partition p;
    p.nDomains = nDomains_;
    build(p, pts, all, 0, nDomains_);
    p.makeLastNodeRoot();
    return p;
}

SGF_REGISTER(DecompositionMethod, RecursiveBisection, "recursiveBisection",
             "cuts across the longest side at the particle count of floor(d/2) of d subdomains, recursively")

} // namespace sgf
