#pragma once
/*---------------------------------------------------------------------------*\
Description
    The Fourier amplitude spectrum of a sampled signal x_k (step dt, N samples):
        C_i = dt |sum_k x_k exp(-2 pi i k i / N)|,   f_i = i / (N dt),   i = 0 .. N/2
    computed with Eigen's FFT module (unsupported/Eigen/FFT, its default
    kissfft back end: MPL-2.0 and BSD-3-Clause, header only, any N). FFTW would
    be faster for long records but is GPL; at N of a few thousand the
    transform takes well under a millisecond either way.
Usage
    const FourierSpectrum s = fourierSpectrum(record.a, record.dt);   // s.frequency[i] [Hz], s.amplitude[i]
\*---------------------------------------------------------------------------*/
#include <vector>

namespace sgf {

struct FourierSpectrum {
    std::vector<double> frequency; ///< f_i [Hz]
    std::vector<double> amplitude; ///< C_i [units of x times s]
};

FourierSpectrum fourierSpectrum(const std::vector<double>& x, double dt);

} // namespace sgf
