#pragma once
/*---------------------------------------------------------------------------*\
Description
    Cell-linked-list neighbour search, O(N), and a Verlet list with a skin:
    candidates within (cutoff + skin) are kept and reused until some particle
    has moved more than skin/2 since the build. Each step the pair loop
    (particles/PairLoop.H) keeps the candidates inside the support.

    Lists are "full" (i sees j and j sees i) and each particle's candidates are
    sorted by index, so the sums do not depend on when the list was built or on
    the number of threads: a restart and a run on another thread count give the
    same bits.

    Lists are built for the first nCentres particles (the soil); candidates are
    drawn from all particles (soil, walls, images).
\*---------------------------------------------------------------------------*/
#include "core/primitives/Vec3.H"

#include <vector>

namespace sgf {

class NeighbourList {
public:
    /// Build candidate lists for particles [0, nCentres) among all of x. `split` (optional:
    /// nThreads + 1 bounds from 0 to nCentres) gives each thread its centres, e.g. the pair loop's
    /// ranges, which are balanced by cost; the list does not depend on it.
    void build(const std::vector<Vec3>& x, std::size_t nCentres, double cutoff, double skin, int dim,
               const std::vector<long>& split = {});
    /// True when one of the first nCheck particles moved more than skin/2 since the
    /// last build (or the list was never built).
    bool needsRebuild(const std::vector<Vec3>& x, std::size_t nCheck) const;
    /// Same answer as build(), by checking every pair (for tests).
    void buildBruteForce(const std::vector<Vec3>& x, std::size_t nCentres, double cutoff, double skin);

    std::size_t nCentres() const { return nCentres_; }
    const std::vector<std::size_t>& offsets() const { return offsets_; }
    const std::vector<int>& candidates() const { return candidates_; }
    double cutoff() const { return cutoff_; }
    double skin() const { return skin_; }
    long nBuilds() const { return nBuilds_; }
    /// Positions at the last build, and the squared distance (skin/2)^2 past which needsRebuild
    /// says yes: for a caller that checks the particles as it moves them.
    const std::vector<Vec3>& positionsAtBuild() const { return xAtBuild_; }
    double rebuildDistance2() const { return 0.25 * skin_ * skin_; }
    /// Largest candidate count of one centre (for per-thread work buffers).
    std::size_t maxCandidates() const { return maxCandidates_; }

private:
    template <int D> void buildImpl(const std::vector<Vec3>& x, const std::vector<long>& split);
    void countMax();
    std::size_t nCentres_ = 0;
    double cutoff_ = 0, skin_ = 0;
    std::vector<std::size_t> offsets_;
    std::vector<int> candidates_;
    std::vector<Vec3> xAtBuild_;
    long nBuilds_ = 0;
    std::size_t maxCandidates_ = 0;
    int dim_ = 3;
    // work arrays of a build, kept between builds: allocating them anew (large blocks are
    // mapped and unmapped each time) costs page faults that the threads take one at a time
    std::vector<long> cellOf_;
    std::vector<std::size_t> cellStart_, cellFill_;
    std::vector<int> sorted_;
    std::vector<std::vector<int>> chunkCand_;
    std::vector<std::vector<std::size_t>> chunkCount_;
};

} // namespace sgf
