#pragma once
/*---------------------------------------------------------------------------*\
Description
    Butterworth high-pass and low-pass filters as second-order sections
    (docs/theory.md §12.4), designed as scipy.signal.butter(order, corner,
    btype, fs = 1/dt, output = 'sos') designs them: the analogue prototype's
    poles  -exp(i pi m / 2N), m = -N+1, -N+3, ..., N-1,  moved to the
    pre-warped corner  wa = (2/dt) tan(pi fc dt)  (low-pass: wa p; high-pass:
    wa / p) and mapped by the bilinear transform  z = (1 + p dt/2)/(1 - p dt/2).
    Each conjugate pair is one section, an odd order adds a first-order one
    (b2 = a2 = 0); the zeros are at z = -1 (low-pass) or z = +1 (high-pass),
    and each section has unit gain at 0 Hz (low-pass) or at Nyquist
    (high-pass). A corner at or above the Nyquist frequency 1/(2 dt), or not
    above zero, is an InputError.

    Two ways to apply them:
      - causal      one pass forward, from rest (scipy.signal.sosfilt);
      - zero phase  forward, then backward (scipy.signal.sosfiltfilt with its
                    defaults): the record is extended at each end by
                    3 (2 S + 1 - s1) samples of its odd reflection
                    (2 x0 - x[k]), S sections of which s1 are first order,
                    each pass starts from the sections' steady state for a
                    constant input equal to its first sample, and the
                    extension is cut off again. The gain is |H|^2 and there
                    is no phase shift.
Usage
    const auto hp = butterworth(FilterBand::highpass, 4, 0.5, record.dt);
    std::vector<double> a = filterZeroPhase(hp, record.a);        // or filterCausal(hp, record.a)
\*---------------------------------------------------------------------------*/
#include <array>
#include <string>
#include <vector>

namespace sgf {

/// One second-order section, as a row of scipy's sos: b0 b1 b2 over 1 a1 a2.
struct Biquad {
    double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
};

enum class FilterBand { lowpass, highpass };

/// The sections of an order-`order` Butterworth filter with corner `cornerHz` for samples `dt` apart.
std::vector<Biquad> butterworth(FilterBand band, int order, double cornerHz, double dt);

/// One forward pass from rest (y = sosfilt(sos, x)).
std::vector<double> filterCausal(const std::vector<Biquad>& sections, const std::vector<double>& x);

/// Forward and backward with odd-reflection padding (y = sosfiltfilt(sos, x)); an InputError if
/// the record is not longer than the padding.
std::vector<double> filterZeroPhase(const std::vector<Biquad>& sections, const std::vector<double>& x);

/// Samples added at each end by filterZeroPhase.
std::size_t zeroPhasePadding(const std::vector<Biquad>& sections);

} // namespace sgf
