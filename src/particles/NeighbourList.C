#include "particles/NeighbourList.H"

#include <algorithm>
#include <cmath>
#include <omp.h>
#include <sstream>
#include <stdexcept>

namespace sgf {

bool NeighbourList::needsRebuild(const std::vector<Vec3>& x, std::size_t nCheck) const {
    if (nBuilds_ == 0 || nCheck > xAtBuild_.size() || nCheck > x.size()) return true;
    const double lim2 = rebuildDistance2();
    const long n = static_cast<long>(nCheck);
    int moved = 0;
#pragma omp parallel for reduction(| : moved) schedule(static)
    for (long i = 0; i < n; ++i) moved |= mag2(x[i] - xAtBuild_[i]) > lim2;
    return moved != 0;
}

void NeighbourList::build(const std::vector<Vec3>& x, std::size_t nCentres, double cutoff, double skin, int dim,
                          const std::vector<long>& split) {
    nCentres_ = nCentres;
    cutoff_ = cutoff;
    skin_ = skin;
    dim_ = dim;
    if (dim == 2)
        buildImpl<2>(x, split);
    else
        buildImpl<3>(x, split);
    ++nBuilds_;
}

template <int D> void NeighbourList::buildImpl(const std::vector<Vec3>& x, const std::vector<long>& split) {
    const std::size_t n = x.size();
    const double rc = cutoff_ + skin_, rc2 = rc * rc;
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    bool finite = true;
    for (const auto& p : x)
        for (int d = 0; d < D; ++d) {
            lo[d] = std::min(lo[d], p[d]);
            hi[d] = std::max(hi[d], p[d]);
            finite = finite && std::isfinite(p[d]);
        }
    // a run gone unstable throws particles far away (or to NaN): a clear error instead of a grid
    // that does not fit in memory
    double cells = 1;
    for (int d = 0; d < D; ++d) cells *= std::isfinite(hi[d] - lo[d]) ? (hi[d] - lo[d]) / rc + 1 : 1e300;
    if (!finite || !(cells <= std::max(1e7, 64.0 * static_cast<double>(n)))) {
        std::ostringstream m;
        m << "neighbour search: the particles spread over (";
        for (int d = 0; d < D; ++d) m << (d ? " " : "") << lo[d];
        m << ") ... (";
        for (int d = 0; d < D; ++d) m << (d ? " " : "") << hi[d];
        m << "), or a position is not finite: the run has become unstable. Reduce deltaT, or use "
          << "adjustTimeStep yes with maxCo <= 0.3 (system/controlDict)";
        throw std::runtime_error(m.str());
    }
    long nc[3] = {1, 1, 1};
    for (int d = 0; d < D; ++d) nc[d] = std::max(1L, static_cast<long>((hi[d] - lo[d]) / rc) + 1);
    const long nCells = nc[0] * nc[1] * nc[2];

    // counting sort of particles into cells (stable: increasing index within a cell)
    std::vector<long>& cellOf = cellOf_;
    std::vector<std::size_t>& cellStart = cellStart_;
    cellOf.resize(n);
    cellStart.assign(nCells + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        long c[3] = {0, 0, 0};
        for (int d = 0; d < D; ++d) c[d] = std::min(nc[d] - 1, static_cast<long>((x[i][d] - lo[d]) / rc));
        cellOf[i] = (c[2] * nc[1] + c[1]) * nc[0] + c[0];
        ++cellStart[cellOf[i] + 1];
    }
    for (long c = 0; c < nCells; ++c) cellStart[c + 1] += cellStart[c];
    std::vector<int>& sorted = sorted_;
    sorted.resize(n);
    cellFill_.assign(cellStart.begin(), cellStart.end() - 1);
    for (std::size_t i = 0; i < n; ++i) sorted[cellFill_[cellOf[i]]++] = static_cast<int>(i);

    // per-thread chunks of centres, then each thread copies its chunk into the list: a thread's
    // part of the list (and of xAtBuild) is written by that thread, which is the one that reads
    // it in the pair loop (and the rebuild check); a copy by one thread for all would leave the
    // other's part in the wrong cache, and it pays for that at every write to it
    const long nCen = static_cast<long>(nCentres_);
    const bool given =
        split.size() >= 2 && split.front() == 0 && split.back() == nCen && std::is_sorted(split.begin(), split.end());
    const int nThreads = given ? static_cast<int>(split.size()) - 1 : omp_get_max_threads();
    chunkCand_.resize(nThreads);
    chunkCount_.resize(nThreads);
    auto& chunkCand = chunkCand_;
    auto& chunkCount = chunkCount_;
    std::vector<std::size_t> chunkStart(nThreads + 1, 0), chunkMax(nThreads, 0);
    offsets_.resize(nCentres_ + 1);
    offsets_[0] = 0;
    xAtBuild_.resize(n);
    const auto rangeOf = [&](int t, long& b, long& e) {
        b = given ? split[t] : nCen * t / nThreads;
        e = given ? split[t + 1] : nCen * (t + 1) / nThreads;
    };
#pragma omp parallel num_threads(nThreads)
    {
        for (int t = omp_get_thread_num(); t < nThreads; t += omp_get_num_threads()) { // (a smaller team covers all)
            long b, e;
            rangeOf(t, b, e);
            // the thread's buffers are moved into vectors of its own while it fills them: the
            // vectors' headers lie side by side in chunkCand, and a push_back of each thread to
            // the same cache line would make them fight over it
            std::vector<int> cand;
            std::vector<std::size_t> cnt;
            cand.swap(chunkCand[t]);
            cnt.swap(chunkCount[t]);
            std::size_t most = 0;
            cnt.assign(e - b, 0);
            cand.clear();
            cand.reserve((e - b) * (D == 2 ? 24 : 64));
            for (long i = b; i < e; ++i) {
                const Vec3 xi = x[i];
                const long ci = cellOf[i];
                const long cx = ci % nc[0], cy = (ci / nc[0]) % nc[1], cz = ci / (nc[0] * nc[1]);
                const std::size_t start = cand.size();
                for (long dz = (D == 3 ? -1 : 0); dz <= (D == 3 ? 1 : 0); ++dz) {
                    const long z = cz + dz;
                    if (z < 0 || z >= nc[2]) continue;
                    for (long dy = -1; dy <= 1; ++dy) {
                        const long y = cy + dy;
                        if (y < 0 || y >= nc[1]) continue;
                        for (long dx = -1; dx <= 1; ++dx) {
                            const long xx = cx + dx;
                            if (xx < 0 || xx >= nc[0]) continue;
                            const long c = (z * nc[1] + y) * nc[0] + xx;
                            for (std::size_t k = cellStart[c]; k < cellStart[c + 1]; ++k) {
                                const int j = sorted[k];
                                if (j == i) continue;
                                const Vec3 r = xi - x[j];
                                double r2 = r.x * r.x + r.y * r.y;
                                if (D == 3) r2 += r.z * r.z;
                                if (r2 < rc2) cand.push_back(j);
                            }
                        }
                    }
                }
                std::sort(cand.begin() + start, cand.end());
                cnt[i - b] = cand.size() - start;
                most = std::max(most, cnt[i - b]);
            }
            chunkMax[t] = most;
            cand.swap(chunkCand[t]);
            cnt.swap(chunkCount[t]);
        }
#pragma omp barrier
#pragma omp single
        {
            for (int t = 0; t < nThreads; ++t) chunkStart[t + 1] = chunkStart[t] + chunkCand[t].size();
            candidates_.resize(chunkStart[nThreads]);
        }
        for (int t = omp_get_thread_num(); t < nThreads; t += omp_get_num_threads()) {
            long b, e;
            rangeOf(t, b, e);
            std::copy(chunkCand[t].begin(), chunkCand[t].end(), candidates_.begin() + chunkStart[t]);
            std::size_t o = chunkStart[t];
            for (long i = b; i < e; ++i) offsets_[i + 1] = (o += chunkCount[t][i - b]);
            std::copy(x.begin() + b, x.begin() + e, xAtBuild_.begin() + b);
            if (t == 0) std::copy(x.begin() + nCen, x.end(), xAtBuild_.begin() + nCen); // walls, images
        }
    }
    maxCandidates_ = 0;
    for (std::size_t m : chunkMax) maxCandidates_ = std::max(maxCandidates_, m);
}

void NeighbourList::countMax() {
    maxCandidates_ = 0;
    for (std::size_t i = 0; i < nCentres_; ++i)
        maxCandidates_ = std::max(maxCandidates_, offsets_[i + 1] - offsets_[i]);
}

void NeighbourList::buildBruteForce(const std::vector<Vec3>& x, std::size_t nCentres, double cutoff, double skin) {
    nCentres_ = nCentres;
    cutoff_ = cutoff;
    skin_ = skin;
    const double rc2 = (cutoff + skin) * (cutoff + skin);
    offsets_.assign(nCentres + 1, 0);
    candidates_.clear();
    for (std::size_t i = 0; i < nCentres; ++i) {
        for (std::size_t j = 0; j < x.size(); ++j)
            if (j != i && mag2(x[i] - x[j]) < rc2) candidates_.push_back(static_cast<int>(j));
        offsets_[i + 1] = candidates_.size();
    }
    countMax();
    xAtBuild_ = x;
    ++nBuilds_;
}

} // namespace sgf
