#pragma once
/*---------------------------------------------------------------------------*\
Description
    The one neighbour-loop driver: every sum over the pairs of a soil
    particle (the momentum, density and velocity-gradient sums, the kernel
    correction, conservative smoothing, wall loads) runs through
    forEachCentre. For each centre i of the thread ranges it
        1. reduces the Verlet candidates to those inside the support, with a
           branch-free compaction (no mispredicted branch per rejected
           candidate), keeping their order, and
        2. calls body(i, neighbours) once, with the partners split by kind.
    The candidates of a centre are sorted by index (NeighbourList.H) and the
    particles are stored soil, then walls, then images (ParticleFields.H), so
    the partners come as three contiguous ranges
        [0, soilEnd)         soil particles
        [soilEnd, wallEnd)   wall particles: what they mean is the wall's
                             boundary model's (BoundaryModel.H, contact)
        [wallEnd, n)         images (symmetry and periodic copies of the soil)
    and a body that sums the three in turn sums in candidate order: the same
    bits as one loop over all partners.

    The centres are claimed chunk by chunk (RangeClaims.H): each thread first
    does its own range, then helps the others; the body must write only to its
    centre's results. With `cost` (the modelled work per centre as a prefix
    sum) the seconds and the work of each thread are added to `timing`, for
    the cost balance of the ranges.

Usage
    forEachCentre<D>(nl, ranges, positions, rc2, wallBegin, wallEnd,
                     [&](long i, const PairRanges& nb) {
                         for (int q = 0; q < nb.soilEnd; ++q) { int j = nb.j[q]; double r2 = nb.r2[q]; ... }
                     });
    `positions(j)` returns an object with members x, y (and z in 3-D).
\*---------------------------------------------------------------------------*/
#include "particles/NeighbourList.H"
#include "particles/RangeClaims.H"

#include <algorithm>
#include <omp.h>
#include <vector>

namespace sgf {

/// The partners of one centre inside the support, in index order.
struct PairRanges {
    const int* j; ///< partner indices
    const double* r2; ///< squared distances
    int soilEnd; ///< [0, soilEnd): soil partners
    int wallEnd; ///< [soilEnd, wallEnd): wall particles
    int n; ///< [wallEnd, n): images
    int thread; ///< the thread that runs the body (for per-thread scratch space)
};

/// Seconds and modelled work per thread of a pair loop (for the balance of the ranges).
struct PairLoopTiming {
    std::vector<double>* busy = nullptr; ///< seconds each thread spent in the loop
    std::vector<double>* work = nullptr; ///< modelled work each thread did
    const double* cost = nullptr; ///< modelled work per centre, prefix sums (null: a unit per centre)
};

template <int D, class Positions, class Body>
void forEachCentre(const NeighbourList& nl, const std::vector<long>& ranges, const Positions& pos, double rc2,
                   long wallBegin, long wallEnd, Body&& body, const PairLoopTiming& timing = {}) {
    const auto& off = nl.offsets();
    const int* cand = nl.candidates().data();
    const int nThreads = static_cast<int>(ranges.size()) - 1;
    const int wb = static_cast<int>(wallBegin), we = static_cast<int>(wallEnd);
    RangeClaims claims(ranges); // a centre writes only its own results: any thread may do it
#pragma omp parallel num_threads(nThreads)
    {
        std::vector<int> active(nl.maxCandidates() + 1);
        std::vector<double> activeR2(nl.maxCandidates() + 1);
        const double tStart = omp_get_wtime();
        double work = 0;
        // (a team smaller than asked for still covers every range)
        const int me = omp_get_thread_num();
        claims.run(me, omp_get_num_threads(), [&](long cb, long ce) {
            work += timing.cost ? timing.cost[ce] - timing.cost[cb] : static_cast<double>(ce - cb);
            for (long i = cb; i < ce; ++i) {
                const auto& a = pos(i);
                int nA = 0;
                for (std::size_t k = off[i]; k < off[i + 1]; ++k) {
                    const int j = cand[k];
                    const auto& b = pos(j);
                    const double rx = a.x - b.x, ry = a.y - b.y;
                    double r2 = rx * rx + ry * ry;
                    if constexpr (D == 3) {
                        const double rz = a.z - b.z;
                        r2 += rz * rz;
                    }
                    active[nA] = j;
                    activeR2[nA] = r2;
                    nA += r2 < rc2;
                }
                // the kinds' bounds in the sorted partners (almost always: none past the soil)
                const int* first = active.data();
                int nS = nA, nW = nA;
                if (nA > 0 && first[nA - 1] >= wb) {
                    nS = static_cast<int>(std::lower_bound(first, first + nA, wb) - first);
                    nW = static_cast<int>(std::lower_bound(first + nS, first + nA, we) - first);
                }
                body(i, PairRanges{active.data(), activeR2.data(), nS, nW, nA, me});
            }
        });
        if (timing.busy && me < static_cast<int>(timing.busy->size())) (*timing.busy)[me] += omp_get_wtime() - tStart;
        if (timing.work && me < static_cast<int>(timing.work->size())) (*timing.work)[me] += work;
    }
}

/// Calls run(wallId, first, end) for each stretch [first, end) of the wall partners
/// [nb.soilEnd, nb.wallEnd) that belong to one wall (wallOf(j): the wall id of particle j).
template <class WallOf, class Run> inline void forEachWallRun(const PairRanges& nb, const WallOf& wallOf, Run&& run) {
    int q = nb.soilEnd;
    while (q < nb.wallEnd) {
        const int w = wallOf(nb.j[q]);
        int e = q + 1;
        while (e < nb.wallEnd && wallOf(nb.j[e]) == w) ++e;
        run(w, q, e);
        q = e;
    }
}

} // namespace sgf
