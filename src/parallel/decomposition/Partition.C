#include "parallel/decomposition/Partition.H"

#include "core/error/Error.H"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace sgf {

int Partition::owner(const Vec3& p) const {
    int n = 0;
    while (nodes[n].axis >= 0) {
        const Node& nd = nodes[n];
        const auto i = std::upper_bound(nd.cuts.begin(), nd.cuts.end(), p[nd.axis]) - nd.cuts.begin();
        n = nd.children[i];
    }
    return nodes[n].domain;
}

std::vector<int> Partition::owners(const std::vector<Vec3>& points) const {
    std::vector<int> o(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) o[i] = owner(points[i]);
    return o;
}

int Partition::addLeaf(int d) {
    Node n;
    n.domain = d;
    nodes.push_back(n);
    return static_cast<int>(nodes.size()) - 1;
}

int Partition::addNode(int axis, std::vector<double> cuts, std::vector<int> children) {
    Node n;
    n.axis = axis;
    n.cuts = std::move(cuts);
    n.children = std::move(children);
    nodes.push_back(std::move(n));
    return static_cast<int>(nodes.size()) - 1;
}

void Partition::makeLastNodeRoot() {
    std::reverse(nodes.begin(), nodes.end());
    const int last = static_cast<int>(nodes.size()) - 1;
    for (auto& nd : nodes)
        for (int& c : nd.children) c = last - c;
}

std::string Partition::toDictionaryText(int indent) const {
    const std::string pad(indent, ' '), in(indent + 4, ' ');
    auto num = [](double v) {
        char b[40];
        std::snprintf(b, sizeof b, "%.17g", v);
        return std::string(b);
    };
    std::string s = pad + "partition\n" + pad + "{\n" + in + "nodes " + std::to_string(nodes.size()) + ";\n";
    for (std::size_t k = 0; k < nodes.size(); ++k) {
        const Node& n = nodes[k];
        s += in + "node" + std::to_string(k) + " { ";
        if (n.axis < 0) {
            s += "domain " + std::to_string(n.domain) + "; }\n";
            continue;
        }
        s += "axis " + std::to_string(n.axis) + "; cuts (";
        for (std::size_t i = 0; i < n.cuts.size(); ++i) s += (i ? " " : "") + num(n.cuts[i]);
        s += "); children (";
        for (std::size_t i = 0; i < n.children.size(); ++i) s += (i ? " " : "") + std::to_string(n.children[i]);
        s += "); }\n";
    }
    return s + pad + "}\n";
}

Partition Partition::fromDictionary(const Dictionary& d, int nDomains) {
    Partition p;
    p.nDomains = nDomains;
    const int n = d.get<int>("nodes");
    if (n < 1) d.error("nodes", "a partition needs at least one node");
    for (int k = 0; k < n; ++k) {
        const Dictionary& nd = d.subDict("node" + std::to_string(k));
        Node node;
        if (nd.found("domain")) {
            nd.checkKeywords({"domain"});
            node.domain = nd.get<int>("domain");
            if (node.domain < 0 || node.domain >= nDomains)
                nd.error("domain",
                         "domain " + std::to_string(node.domain) + " outside 0.." + std::to_string(nDomains - 1));
        } else {
            nd.checkKeywords({"axis", "cuts", "children"});
            node.axis = nd.get<int>("axis");
            if (node.axis < 0 || node.axis > 2) nd.error("axis", "axis must be 0, 1 or 2");
            node.cuts = nd.get<std::vector<double>>("cuts");
            node.children = nd.get<std::vector<int>>("children");
            if (node.children.size() != node.cuts.size() + 1)
                nd.error("children",
                         "expected " + std::to_string(node.cuts.size() + 1) + " children for " +
                             std::to_string(node.cuts.size()) + " cuts");
            if (!std::is_sorted(node.cuts.begin(), node.cuts.end())) nd.error("cuts", "cuts must be ascending");
            for (int c : node.children)
                if (c <= 0 || c >= n || c == k)
                    nd.error("children",
                             "child " + std::to_string(c) + " is not another node (1.." + std::to_string(n - 1) + ")");
        }
        p.nodes.push_back(std::move(node));
    }
    // every node reached once from the root, every domain one leaf
    std::vector<int> reached(n, 0), leaves(nDomains, 0), stack{0};
    while (!stack.empty()) {
        const int k = stack.back();
        stack.pop_back();
        if (reached[k]++) d.error("node" + std::to_string(k), "node reached twice: the partition is not a tree");
        for (int c : p.nodes[k].children) stack.push_back(c);
        if (p.nodes[k].axis < 0) ++leaves[p.nodes[k].domain];
    }
    for (int dd = 0; dd < nDomains; ++dd)
        if (leaves[dd] != 1)
            d.error("nodes",
                    "domain " + std::to_string(dd) + " has " + std::to_string(leaves[dd]) + " leaves (expected one)");
    return p;
}

std::vector<double> balancedCuts(std::vector<double> c, const std::vector<std::size_t>& targets) {
    std::sort(c.begin(), c.end());
    const std::size_t n = c.size();
    std::vector<double> cuts;
    const double above = n ? std::nextafter(c.back(), std::numeric_limits<double>::infinity()) : 0.0;
    std::size_t want = 0;
    for (std::size_t t = 0; t + 1 < targets.size(); ++t) {
        want += targets[t];
        // the gaps between distinct values nearest to `want`: below (lo) and above (hi)
        std::size_t lo = std::min(want, n), hi = lo;
        while (lo > 0 && lo < n && c[lo - 1] == c[lo]) --lo;
        while (hi > 0 && hi < n && c[hi - 1] == c[hi]) ++hi;
        std::size_t k = (want - lo <= hi - want) ? lo : hi;
        if (k == 0) k = hi; // a cut below every point would leave the lower part empty
        if (k == 0 || k >= n)
            cuts.push_back(above);
        else
            cuts.push_back(0.5 * (c[k - 1] + c[k]));
    }
    for (std::size_t i = 1; i < cuts.size(); ++i) cuts[i] = std::max(cuts[i], cuts[i - 1]);
    return cuts;
}

std::vector<std::vector<std::size_t>> splitByCuts(const std::vector<Vec3>& pts, const std::vector<std::size_t>& idx,
                                                  int axis, const std::vector<double>& cuts) {
    std::vector<std::vector<std::size_t>> parts(cuts.size() + 1);
    for (std::size_t i : idx)
        parts[std::upper_bound(cuts.begin(), cuts.end(), pts[i][axis]) - cuts.begin()].push_back(i);
    return parts;
}

std::vector<double> coordinates(const std::vector<Vec3>& pts, const std::vector<std::size_t>& idx, int axis) {
    std::vector<double> c(idx.size());
    for (std::size_t k = 0; k < idx.size(); ++k) c[k] = pts[idx[k]][axis];
    return c;
}

std::vector<std::size_t> equalShares(std::size_t n, int parts) {
    std::vector<std::size_t> t(parts, n / parts);
    for (std::size_t i = 0; i < n % parts; ++i) ++t[i];
    return t;
}

} // namespace sgf
