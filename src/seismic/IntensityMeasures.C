#include "seismic/IntensityMeasures.H"
#include "seismic/FourierSpectrum.H"

#include <algorithm>
#include <cmath>

namespace sgf {

namespace {
double peak(const std::vector<double>& x) {
    double m = 0;
    for (double v : x) m = std::max(m, std::abs(v));
    return m;
}
/// The time at which the cumulative h (rising, sampled at dt) reaches `level`, linear between samples.
double timeAt(const std::vector<double>& h, double dt, double level) {
    for (std::size_t k = 1; k < h.size(); ++k)
        if (h[k] >= level) {
            const double span = h[k] - h[k - 1];
            return dt * (static_cast<double>(k - 1) + (span > 0 ? (level - h[k - 1]) / span : 0.0));
        }
    return dt * static_cast<double>(h.size() - 1);
}
} // namespace

std::vector<double> integrateTrapezoidal(const std::vector<double>& x, double dt) {
    std::vector<double> y(x.size(), 0.0);
    for (std::size_t k = 1; k < x.size(); ++k) y[k] = y[k - 1] + 0.5 * dt * (x[k - 1] + x[k]);
    return y;
}

IntensityMeasures intensityMeasures(const AccelerationRecord& r) {
    IntensityMeasures m;
    const std::size_t n = r.a.size();
    std::vector<double> a(n), a2(n);
    for (std::size_t k = 0; k < n; ++k) {
        a[k] = r.a[k] * standardGravity;
        a2[k] = a[k] * a[k];
    }
    const std::vector<double> v = integrateTrapezoidal(a, r.dt), d = integrateTrapezoidal(v, r.dt);
    m.pga = r.pga();
    m.pgv = peak(v);
    m.pgd = peak(d);
    m.vEnd = v.empty() ? 0.0 : v.back();
    m.dEnd = d.empty() ? 0.0 : d.back();
    // Arias intensity and its build-up (Husid)
    std::vector<double> husid = integrateTrapezoidal(a2, r.dt);
    const double scale = M_PI / (2.0 * standardGravity);
    for (double& h : husid) h *= scale;
    m.arias = husid.empty() ? 0.0 : husid.back();
    if (m.arias > 0) {
        m.t5 = timeAt(husid, r.dt, 0.05 * m.arias);
        m.t95 = timeAt(husid, r.dt, 0.95 * m.arias);
        m.d595 = m.t95 - m.t5;
    }
    // mean period from the Fourier amplitudes at f_i = i / (N dt) in [0.25, 20] Hz
    const FourierSpectrum fas = fourierSpectrum(a, r.dt);
    double num = 0, den = 0;
    for (std::size_t i = 1; i < fas.frequency.size(); ++i) {
        const double f = fas.frequency[i], C2 = fas.amplitude[i] * fas.amplitude[i];
        if (f < 0.25 || f > 20.0) continue;
        num += C2 / f;
        den += C2;
    }
    m.tm = den > 0 ? num / den : 0.0;
    return m;
}

} // namespace sgf
