#include "seismic/Butterworth.H"
#include "core/error/Error.H"
#include "core/primitives/FormatNumber.H"

#include <algorithm>
#include <cmath>
#include <complex>

namespace sgf {

namespace {

using Complex = std::complex<double>;

/// Direct form II transposed, state (z0, z1) carried in and out (as scipy's sosfilt).
struct SectionState {
    double z0 = 0, z1 = 0;
};

/// The state in which a section's output is steady for a constant input u (scipy's sosfilt_zi).
SectionState steadyState(const Biquad& s, double u) {
    const double y = u * (s.b0 + s.b1 + s.b2) / (1 + s.a1 + s.a2);
    return {y - s.b0 * u, s.b2 * u - s.a2 * y};
}

void runSections(const std::vector<Biquad>& sections, std::vector<SectionState> state, std::vector<double>& x) {
    for (double& v : x) {
        for (std::size_t k = 0; k < sections.size(); ++k) {
            const Biquad& s = sections[k];
            SectionState& z = state[k];
            const double y = s.b0 * v + z.z0;
            z.z0 = s.b1 * v - s.a1 * y + z.z1;
            z.z1 = s.b2 * v - s.a2 * y;
            v = y;
        }
    }
}

/// Steady state of the whole cascade for a constant input u: each section sees the previous one's output.
std::vector<SectionState> cascadeSteadyState(const std::vector<Biquad>& sections, double u) {
    std::vector<SectionState> z;
    for (const Biquad& s : sections) {
        z.push_back(steadyState(s, u));
        u *= (s.b0 + s.b1 + s.b2) / (1 + s.a1 + s.a2);
    }
    return z;
}

} // namespace

std::vector<Biquad> butterworth(FilterBand band, int order, double cornerHz, double dt) {
    const char* name = band == FilterBand::lowpass ? "low-pass" : "high-pass";
    if (order < 1 || order > 16)
        throw InputError(std::string("Butterworth ") + name + ": order " + std::to_string(order) +
                         ": expected 1 to 16");
    if (!(dt > 0)) throw InputError(std::string("Butterworth ") + name + ": the sample step must be > 0");
    const double nyquist = 0.5 / dt;
    if (!(cornerHz > 0) || !(cornerHz < nyquist))
        throw InputError(std::string("Butterworth ") + name + ": corner " + formatNumber(cornerHz) +
                         " Hz: expected 0 < corner < " + formatNumber(nyquist) +
                         " Hz, the Nyquist frequency of a record sampled every " + formatNumber(dt) + " s");
    const double wa = 2.0 / dt * std::tan(M_PI * cornerHz * dt);
    const double zeroAt = band == FilterBand::lowpass ? -1.0 : 1.0; // the digital zeros
    std::vector<Biquad> sections;
    for (int m = -order + 1; m <= 0; m += 2) { // one pole of each pair (Im <= 0), then the real one
        const Complex prototype = -std::exp(Complex(0, M_PI * m / (2.0 * order)));
        const Complex p = band == FilterBand::lowpass ? wa * prototype : wa / prototype;
        const Complex pz = (1.0 + p * dt / 2.0) / (1.0 - p * dt / 2.0);
        Biquad s;
        if (m == 0) { // the real pole of an odd order: a first-order section
            s.a1 = -pz.real();
            const double g = (1 - s.a1 * zeroAt) / 2; // unit gain at z = -zeroAt
            s.b0 = g, s.b1 = -zeroAt * g;
        } else {
            s.a1 = -2 * pz.real(), s.a2 = std::norm(pz);
            const double at = -zeroAt; // where the gain is one: z = 1 (low-pass) or -1 (high-pass)
            const double g = (1 + s.a1 * at + s.a2) / ((at - zeroAt) * (at - zeroAt));
            s.b0 = g, s.b1 = -2 * zeroAt * g, s.b2 = g;
        }
        sections.push_back(s);
    }
    return sections;
}

std::vector<double> filterCausal(const std::vector<Biquad>& sections, const std::vector<double>& x) {
    std::vector<double> y = x;
    runSections(sections, std::vector<SectionState>(sections.size()), y);
    return y;
}

std::size_t zeroPhasePadding(const std::vector<Biquad>& sections) {
    std::size_t firstOrder = 0;
    for (const Biquad& s : sections) firstOrder += (s.b2 == 0 && s.a2 == 0);
    return 3 * (2 * sections.size() + 1 - firstOrder);
}

std::vector<double> filterZeroPhase(const std::vector<Biquad>& sections, const std::vector<double>& x) {
    const std::size_t pad = zeroPhasePadding(sections), n = x.size();
    if (n <= pad)
        throw InputError("zero-phase filter: the record has " + std::to_string(n) +
                         " samples; forward-backward filtering pads each end with " + std::to_string(pad) +
                         " and needs more");
    std::vector<double> y;
    y.reserve(n + 2 * pad);
    for (std::size_t k = pad; k >= 1; --k) y.push_back(2 * x[0] - x[k]);
    y.insert(y.end(), x.begin(), x.end());
    for (std::size_t k = 1; k <= pad; ++k) y.push_back(2 * x[n - 1] - x[n - 1 - k]);
    runSections(sections, cascadeSteadyState(sections, y.front()), y);
    std::reverse(y.begin(), y.end());
    runSections(sections, cascadeSteadyState(sections, y.front()), y);
    std::reverse(y.begin(), y.end());
    return {y.begin() + static_cast<std::ptrdiff_t>(pad), y.end() - static_cast<std::ptrdiff_t>(pad)};
}

} // namespace sgf
