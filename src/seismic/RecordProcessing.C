#include "seismic/RecordProcessing.H"
#include "core/error/Error.H"
#include "core/primitives/FormatNumber.H"
#include "seismic/Butterworth.H"
#include "seismic/IntensityMeasures.H"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sgf {

namespace {

const char* fitName(BaselineFit f) {
    return f == BaselineFit::acceleration ? "acceleration" : f == BaselineFit::velocity ? "velocity" : "displacement";
}

std::string corner(double hz, bool causal, int order) {
    std::ostringstream s;
    s << hz << " Hz (order " << order << ", " << (causal ? "causal" : "zero phase, forward and backward") << ")";
    return s.str();
}

} // namespace

bool RecordProcessing::any() const {
    return baselineOrder >= 0 || taperStart > 0 || taperEnd > 0 || highpassHz > 0 || lowpassHz > 0;
}

std::string RecordProcessing::describe() const {
    std::ostringstream s;
    const char* sep = "";
    if (baselineOrder >= 0)
        s << sep << "baseline order " << baselineOrder << " (fit to " << fitName(baselineFit) << ")", sep = ", ";
    if (taperStart > 0 || taperEnd > 0)
        s << sep << "cosine tapers " << taperStart << " s and " << taperEnd << " s", sep = ", ";
    if (highpassHz > 0) s << sep << "high-pass " << corner(highpassHz, causalHighpass, filterOrder), sep = ", ";
    if (lowpassHz > 0) s << sep << "low-pass " << corner(lowpassHz, causalLowpass, filterOrder), sep = ", ";
    return any() ? s.str() : "none (the record as given)";
}

BaselineFit baselineFitNamed(const std::string& name, const std::string& where) {
    if (name == "acceleration") return BaselineFit::acceleration;
    if (name == "velocity") return BaselineFit::velocity;
    if (name == "displacement") return BaselineFit::displacement;
    throw InputError(where + ": baseline fit '" + name + "': expected acceleration, velocity or displacement");
}

std::vector<double> baselineCorrect(const std::vector<double>& a, double dt, int order, BaselineFit fit) {
    const int k = static_cast<int>(fit);
    if (order < k || order > 10)
        throw InputError(std::string("baseline correction: order ") + std::to_string(order) + " fitted to the " +
                         fitName(fit) + ": expected " + std::to_string(k) + " to 10 (the fit is differentiated " +
                         std::to_string(k) + " times: a lower order leaves nothing)");
    const std::size_t n = a.size();
    if (n < static_cast<std::size_t>(order) + 2)
        throw InputError("baseline correction: " + std::to_string(n) + " samples are too few for order " +
                         std::to_string(order));
    std::vector<double> q = a;
    for (int i = 0; i < k; ++i) q = integrateTrapezoidal(q, dt);
    // least squares in s = 2 t / T - 1 in [-1, 1] (T the duration), for conditioning:
    // q ~ sum_j c_j s^j, the normal equations solved by elimination with partial pivoting
    const int m = order + 1;
    const double T = static_cast<double>(n - 1) * dt;
    std::vector<double> G(static_cast<std::size_t>(m * (m + 1)), 0.0); // [G | rhs], m rows of m + 1
    std::vector<double> pw(static_cast<std::size_t>(2 * m));
    for (std::size_t i = 0; i < n; ++i) {
        const double s = 2.0 * static_cast<double>(i) / static_cast<double>(n - 1) - 1.0;
        pw[0] = 1;
        for (std::size_t j = 1; j < pw.size(); ++j) pw[j] = pw[j - 1] * s;
        for (int r = 0; r < m; ++r) {
            for (int c = 0; c < m; ++c)
                G[static_cast<std::size_t>(r * (m + 1) + c)] += pw[static_cast<std::size_t>(r + c)];
            G[static_cast<std::size_t>(r * (m + 1) + m)] += pw[static_cast<std::size_t>(r)] * q[i];
        }
    }
    const auto at = [&](int r, int c) -> double& { return G[static_cast<std::size_t>(r * (m + 1) + c)]; };
    for (int col = 0; col < m; ++col) {
        int piv = col;
        for (int r = col + 1; r < m; ++r)
            if (std::abs(at(r, col)) > std::abs(at(piv, col))) piv = r;
        for (int c = 0; c <= m; ++c) std::swap(at(col, c), at(piv, c));
        for (int r = col + 1; r < m; ++r) {
            const double f = at(r, col) / at(col, col);
            for (int c = col; c <= m; ++c) at(r, c) -= f * at(col, c);
        }
    }
    std::vector<double> coef(static_cast<std::size_t>(m));
    for (int r = m - 1; r >= 0; --r) {
        double v = at(r, m);
        for (int c = r + 1; c < m; ++c) v -= at(r, c) * coef[static_cast<std::size_t>(c)];
        coef[static_cast<std::size_t>(r)] = v / at(r, r);
    }
    // subtract d^k/dt^k of the fit: sum_j c_j j!/(j-k)! s^(j-k) (2/T)^k
    std::vector<double> out = a;
    const double chain = std::pow(2.0 / T, k);
    for (std::size_t i = 0; i < n; ++i) {
        const double s = 2.0 * static_cast<double>(i) / static_cast<double>(n - 1) - 1.0;
        double d = 0;
        for (int j = k; j <= order; ++j) {
            double f = 1;
            for (int r = 0; r < k; ++r) f *= j - r;
            d += coef[static_cast<std::size_t>(j)] * f * std::pow(s, j - k);
        }
        out[i] -= d * chain;
    }
    return out;
}

std::vector<double> cosineTaper(const std::vector<double>& a, double dt, double start, double end) {
    const double T = static_cast<double>(a.size() > 0 ? a.size() - 1 : 0) * dt;
    if (start < 0 || end < 0 || start + end > T)
        throw InputError("cosine taper: ramps of " + formatNumber(start) + " s and " + formatNumber(end) +
                         " s: expected lengths >= 0 that together fit in the record's " + formatNumber(T) + " s");
    std::vector<double> out = a;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const double t = static_cast<double>(i) * dt, fromEnd = T - t;
        if (start > 0 && t < start) out[i] *= 0.5 * (1 - std::cos(M_PI * t / start));
        if (end > 0 && fromEnd < end) out[i] *= 0.5 * (1 - std::cos(M_PI * fromEnd / end));
    }
    return out;
}

AccelerationRecord processRecord(const AccelerationRecord& record, const RecordProcessing& p) {
    AccelerationRecord r = record;
    if (p.baselineOrder >= 0) r.a = baselineCorrect(r.a, r.dt, p.baselineOrder, p.baselineFit);
    if (p.taperStart > 0 || p.taperEnd > 0) r.a = cosineTaper(r.a, r.dt, p.taperStart, p.taperEnd);
    const auto apply = [&](FilterBand band, double hz, bool causal) {
        if (!(hz > 0)) return;
        const auto sections = butterworth(band, p.filterOrder, hz, r.dt);
        r.a = causal ? filterCausal(sections, r.a) : filterZeroPhase(sections, r.a);
    };
    apply(FilterBand::highpass, p.highpassHz, p.causalHighpass);
    apply(FilterBand::lowpass, p.lowpassHz, p.causalLowpass);
    return r;
}

} // namespace sgf
