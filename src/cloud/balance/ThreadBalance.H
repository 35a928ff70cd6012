#pragma once
/*---------------------------------------------------------------------------*\
Description
    The split of the soil particles among the threads: contiguous ranges, one
    per thread, that every loop over the soil keeps to (a particle's data stay
    in one thread's cache), balanced by cost:
      - the pair loops' ranges by the modelled pair work of each centre (one
        unit per candidate, two per wall candidate: a wall partner is made on
        the fly) times the cost per unit that each thread measured;
      - the constitutive update's ranges by its own measured times (its cost
        lies in the yielding particles, not in the pairs), moved half way at a
        time so that noise in the times does not make them jump.
    The results of every loop do not depend on the split.
\*---------------------------------------------------------------------------*/
#include "particles/NeighbourList.H"

#include <vector>

namespace sgf {

/// Modelled work of each centre, as a prefix sum (prefix[i] = work of centres before i): one
/// unit per candidate, two per wall candidate, one per centre.
std::vector<double> pairCostPrefix(const NeighbourList& nl, long wallBegin, long wallEnd);

/// Contiguous ranges of centres, one per thread, of equal work: the modelled work of each
/// centre times the measured cost per unit (`scale`) of the thread that has it now (`owners`,
/// the current ranges).
std::vector<long> splitByCost(const std::vector<double>& prefix, const std::vector<long>& owners,
                              const std::vector<double>& scale, int nThreads);

class ThreadBalance {
public:
    /// Thread t's pair-loop range: ranges()[t] .. ranges()[t + 1].
    const std::vector<long>& ranges() const { return ranges_; }
    /// Thread t's constitutive-update range.
    const std::vector<long>& stressRanges() const { return stressRanges_; }
    const std::vector<double>& costPrefix() const { return costPrefix_; }
    /// An even split of n particles over the threads (until the first neighbour build).
    void evenSplit(long n, const std::vector<double>& stressBusy);
    /// After a neighbour build: the modelled costs, and the ranges split by them.
    void afterBuild(const NeighbourList& nl, long wallBegin, long wallEnd, const std::vector<double>& pairBusy,
                    const std::vector<double>& pairWork, const std::vector<double>& stressBusy);
    /// Every 16 evaluations: follow the measured thread times (busy seconds and modelled work
    /// of the pair loops, busy seconds of the constitutive updates). True when the
    /// constitutive ranges changed.
    bool afterEvaluation(const std::vector<double>& pairBusy, const std::vector<double>& pairWork,
                         const std::vector<double>& stressBusy);

private:
    void setRanges(std::vector<long> r, const std::vector<double>& stressBusy);
    void rebalance(bool measure, const std::vector<double>& pairBusy, const std::vector<double>& pairWork,
                   const std::vector<double>& stressBusy);
    bool rebalanceStress(const std::vector<double>& stressBusy);
    std::vector<long> ranges_; ///< centres per thread for the pair loops
    std::vector<double> costPrefix_; ///< modelled pair work per centre (prefix sums)
    std::vector<double> threadScale_; ///< measured cost per modelled unit, per thread
    std::vector<double> busyAtBalance_; ///< thread busy times at the last balance
    std::vector<double> workAtBalance_; ///< thread work (modelled units) at the last balance
    std::vector<long> stressRanges_;
    std::vector<double> stressBusyAtBalance_;
    int evaluationsSinceBalance_ = 0;
    bool stressChanged_ = false;
};

} // namespace sgf
