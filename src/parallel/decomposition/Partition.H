#pragma once
/*---------------------------------------------------------------------------*\
Description
    Which subdomain owns a point: a tree of axis-aligned cuts. Each inner node
    cuts one axis at k-1 positions into k children (a point with coordinate
    c goes to child i where cuts[i-1] <= c < cuts[i]); each leaf is one
    subdomain. The decomposition methods (DecompositionMethod.H) fit a tree to
    the particles; decomposeParticles writes it with each processor folder, so
    that wall particles, particles that move across a cut and a restart all
    find their owner from the same cuts.

    balancedCuts places cuts so that the parts hold given numbers of points,
    each cut halfway between two distinct coordinates: points of the same
    coordinate (a lattice's rows) are never split, so a part may differ from
    its target by up to one row, and the owner of a point is a property of its
    position alone.

Usage
    sgf::Partition p = method.fit(points);
    int proc = p.owner(x);
    std::string text = p.toDictionaryText();   // "partition { ... }"
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "core/primitives/Vec3.H"

#include <cstddef>
#include <string>
#include <vector>

namespace sgf {

struct Partition {
    struct Node {
        int axis = -1; ///< 0, 1, 2 for an inner node; -1 for a leaf
        std::vector<double> cuts; ///< ascending, children.size() - 1 of them
        std::vector<int> children; ///< node indices
        int domain = -1; ///< the subdomain of a leaf
    };
    std::vector<Node> nodes; ///< nodes[0] is the root
    int nDomains = 0;

    int owner(const Vec3& p) const;
    std::vector<int> owners(const std::vector<Vec3>& points) const;

    /// A leaf for domain d; an inner node over `children`; both return the new node's index.
    int addLeaf(int d);
    int addNode(int axis, std::vector<double> cuts, std::vector<int> children);
    /// Reverse the node order, so that a tree built bottom-up (the root added last) has its root first.
    void makeLastNodeRoot();

    /// `partition { nodes N; node0 { axis 0; cuts (...); children (...); } node1 { domain 0; } ... }`,
    /// the cuts to 17 digits (read back exactly).
    std::string toDictionaryText(int indent = 0) const;
    /// Read what toDictionaryText wrote; a located InputError where the tree is not one (a cycle, a
    /// child out of range, a domain missing or twice, cuts not ascending).
    static Partition fromDictionary(const Dictionary& partition, int nDomains);
};

/// Cuts splitting `coords` into parts of `targets[i]` points (sum = coords.size()), each halfway
/// between the two distinct sorted coordinates nearest the target's cumulative count (ties: the lower
/// one). Where no gap is left the cut lies above every point, so the parts above are empty.
std::vector<double> balancedCuts(std::vector<double> coords, const std::vector<std::size_t>& targets);

/// The points `idx` of `pts` in the parts that `cuts` along `axis` make (as Partition::owner does).
std::vector<std::vector<std::size_t>> splitByCuts(const std::vector<Vec3>& pts, const std::vector<std::size_t>& idx,
                                                  int axis, const std::vector<double>& cuts);

/// The coordinates along `axis` of the points `idx`.
std::vector<double> coordinates(const std::vector<Vec3>& pts, const std::vector<std::size_t>& idx, int axis);

/// Targets for `parts` equal shares of n points (the first n % parts get one more).
std::vector<std::size_t> equalShares(std::size_t n, int parts);

} // namespace sgf
