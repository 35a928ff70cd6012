#pragma once
/*---------------------------------------------------------------------------*\
Description
    Contiguous ranges of particles, one per thread, cut into chunks that the
    threads claim: each thread first takes the chunks of its own range, front
    to back, and when they are gone helps with the chunks left in the others'.
    The ranges keep each thread on its own particles (their data stay in its
    cache); the claims take up what the ranges cannot foresee, such as a
    thread that is interrupted or a core that runs slower for a while. A
    chunk is claimed with one atomic increment.

    Any thread may do any chunk, so the loop body must write only to its own
    particles (the pair loop writes the rates of its centres): the results
    then do not depend on who did what.
\*---------------------------------------------------------------------------*/
#include <algorithm>
#include <atomic>
#include <memory>
#include <vector>

namespace sgf {

class RangeClaims {
public:
    /// ranges[t] .. ranges[t+1] for thread t; about chunksPerRange chunks in each range, of at
    /// least minChunk particles.
    explicit RangeClaims(const std::vector<long>& ranges, long chunksPerRange = 128, long minChunk = 8)
        : n_(static_cast<int>(ranges.size()) - 1), slots_(new Slot[std::max(n_, 1)]) {
        for (int t = 0; t < n_; ++t) {
            Slot& s = slots_[t];
            s.begin = ranges[t];
            s.end = ranges[t + 1];
            s.chunk = std::max(minChunk, (s.end - s.begin + chunksPerRange - 1) / chunksPerRange);
        }
    }

    /// Thread `me` of a team of `team`: body(b, e) for each chunk it claims, first of its own
    /// ranges (me, me + team, ...), then of the others'. Returns the particles it did.
    template <class Body> long run(int me, int team, Body&& body) {
        long done = 0;
        for (int t = me; t < n_; t += team) done += drain(t, body);
        for (int k = 1; k < n_; ++k) done += drain((me + k) % n_, body);
        return done;
    }

private:
    struct alignas(64) Slot { // one cache line each: the claims of one range do not slow another's
        std::atomic<long> next{0};
        long begin = 0, end = 0, chunk = 1;
    };
    template <class Body> long drain(int t, Body& body) {
        Slot& s = slots_[t];
        long done = 0;
        for (;;) {
            const long b = s.begin + s.next.fetch_add(1, std::memory_order_relaxed) * s.chunk;
            if (b >= s.end) return done;
            const long e = std::min(s.end, b + s.chunk);
            body(b, e);
            done += e - b;
        }
    }
    int n_;
    std::unique_ptr<Slot[]> slots_;
};

} // namespace sgf
