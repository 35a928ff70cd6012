#include "cloud/balance/ThreadBalance.H"

#include <omp.h>

namespace sgf {

std::vector<double> pairCostPrefix(const NeighbourList& nl, long wallBegin, long wallEnd) {
    const auto& off = nl.offsets();
    const auto& cand = nl.candidates();
    const long n = static_cast<long>(nl.nCentres());
    std::vector<double> prefix(n + 1, 0.0);
    for (long i = 0; i < n; ++i) {
        double c = 1.0;
        for (std::size_t k = off[i]; k < off[i + 1]; ++k) c += (cand[k] >= wallBegin && cand[k] < wallEnd) ? 2.0 : 1.0;
        prefix[i + 1] = prefix[i] + c;
    }
    return prefix;
}

std::vector<long> splitByCost(const std::vector<double>& prefix, const std::vector<long>& owners,
                              const std::vector<double>& scale, int nThreads) {
    const long n = static_cast<long>(prefix.size()) - 1;
    const bool useScale = owners.size() == scale.size() + 1 && owners.back() == n;
    std::vector<double> w(n + 1, 0.0);
    std::size_t t = 0;
    for (long i = 0; i < n; ++i) {
        double s = 1.0;
        if (useScale) {
            while (t + 2 < owners.size() && i >= owners[t + 1]) ++t;
            s = scale[t];
        }
        w[i + 1] = w[i] + s * (prefix[i + 1] - prefix[i]);
    }
    std::vector<long> r(nThreads + 1, n);
    r[0] = 0;
    long i = 0;
    for (int k = 1; k < nThreads; ++k) {
        const double target = w[n] * k / nThreads;
        while (i < n && w[i] < target) ++i;
        r[k] = i;
    }
    return r;
}

void ThreadBalance::evenSplit(long n, const std::vector<double>& stressBusy) {
    const int T = omp_get_max_threads();
    std::vector<long> r(T + 1);
    for (int t = 0; t <= T; ++t) r[t] = n * t / T;
    setRanges(std::move(r), stressBusy);
}

void ThreadBalance::setRanges(std::vector<long> r, const std::vector<double>& stressBusy) {
    ranges_ = std::move(r);
    // the constitutive ranges start as these and then follow their own measured times
    if (stressRanges_.size() != ranges_.size() || stressRanges_.back() != ranges_.back()) {
        stressRanges_ = ranges_;
        stressBusyAtBalance_ = stressBusy;
        stressChanged_ = true;
    }
}

void ThreadBalance::afterBuild(const NeighbourList& nl, long wallBegin, long wallEnd,
                               const std::vector<double>& pairBusy, const std::vector<double>& pairWork,
                               const std::vector<double>& stressBusy) {
    costPrefix_ = pairCostPrefix(nl, wallBegin, wallEnd);
    rebalance(false, pairBusy, pairWork, stressBusy);
}

bool ThreadBalance::afterEvaluation(const std::vector<double>& pairBusy, const std::vector<double>& pairWork,
                                    const std::vector<double>& stressBusy) {
    if (++evaluationsSinceBalance_ >= 16) { // follow the measured thread times
        rebalance(true, pairBusy, pairWork, stressBusy);
        rebalanceStress(stressBusy);
    }
    const bool changed = stressChanged_;
    stressChanged_ = false;
    return changed;
}

bool ThreadBalance::rebalanceStress(const std::vector<double>& busy) {
    // each thread's measured update time since the last balance, spread evenly over its range,
    // gives a cost density; the new boundaries split that cost evenly (moved half way, so that
    // noise in the times does not make them jump)
    const std::size_t T = stressRanges_.size() - 1;
    if (T < 2 || busy.size() < T) return false;
    if (stressBusyAtBalance_.size() < T) {
        stressBusyAtBalance_ = busy;
        return false;
    }
    std::vector<double> c(T);
    double total = 0;
    for (std::size_t t = 0; t < T; ++t) {
        c[t] = busy[t] - stressBusyAtBalance_[t];
        if (!(c[t] > 0) || stressRanges_[t + 1] <= stressRanges_[t]) return false; // nothing measured yet
        total += c[t];
    }
    if (total < 1e-3) return false; // too little to go by
    std::vector<long> r = stressRanges_;
    std::size_t t = 0;
    double below = 0; // cost of the ranges before t
    for (std::size_t k = 1; k < T; ++k) {
        const double target = total * static_cast<double>(k) / static_cast<double>(T);
        while (t + 1 < T && below + c[t] < target) below += c[t++];
        const double frac = (target - below) / c[t];
        const long split =
            stressRanges_[t] + static_cast<long>(frac * static_cast<double>(stressRanges_[t + 1] - stressRanges_[t]));
        r[k] = std::max(r[k - 1], (stressRanges_[k] + split) / 2);
    }
    stressBusyAtBalance_ = busy;
    if (r == stressRanges_) return false;
    stressRanges_ = std::move(r);
    stressChanged_ = true;
    return true;
}

void ThreadBalance::rebalance(bool measure, const std::vector<double>& pairBusy, const std::vector<double>& pairWork,
                              const std::vector<double>& stressBusy) {
    const int T = omp_get_max_threads();
    if (costPrefix_.size() != static_cast<std::size_t>(ranges_.empty() ? 0 : ranges_.back()) + 1) return;
    if (measure && ranges_.size() == static_cast<std::size_t>(T) + 1 && busyAtBalance_.size() == pairBusy.size() &&
        busyAtBalance_.size() >= static_cast<std::size_t>(T) && workAtBalance_.size() == pairWork.size() &&
        workAtBalance_.size() >= static_cast<std::size_t>(T)) {
        // cost per modelled unit that each thread measured since the last balance (the work it
        // did: its own chunks and those it took over from a slower thread)
        std::vector<double> s(T, 1.0);
        double mean = 0;
        for (int t = 0; t < T; ++t) {
            const double model = pairWork[t] - workAtBalance_[t];
            const double busy = pairBusy[t] - busyAtBalance_[t];
            s[t] = model > 0 && busy > 0 ? busy / model : 0.0;
            mean += s[t] / T;
        }
        if (mean > 0)
            for (int t = 0; t < T; ++t) threadScale_[t] = s[t] > 0 ? s[t] / mean : 1.0;
    }
    if (threadScale_.size() != static_cast<std::size_t>(T)) threadScale_.assign(T, 1.0);
    setRanges(splitByCost(costPrefix_, ranges_, threadScale_, T), stressBusy);
    busyAtBalance_ = pairBusy;
    workAtBalance_ = pairWork;
    evaluationsSinceBalance_ = 0;
}

} // namespace sgf
