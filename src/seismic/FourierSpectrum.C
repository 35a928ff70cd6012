#include "seismic/FourierSpectrum.H"

#include <complex>
#include <unsupported/Eigen/FFT>

namespace sgf {

FourierSpectrum fourierSpectrum(const std::vector<double>& x, double dt) {
    FourierSpectrum s;
    if (x.empty()) return s;
    Eigen::FFT<double> fft;
    std::vector<std::complex<double>> X;
    fft.fwd(X, x);
    const std::size_t n = x.size();
    for (std::size_t i = 0; i <= n / 2; ++i) {
        s.frequency.push_back(static_cast<double>(i) / (static_cast<double>(n) * dt));
        s.amplitude.push_back(dt * std::abs(X[i]));
    }
    return s;
}

} // namespace sgf
