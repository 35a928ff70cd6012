#pragma once
/*---------------------------------------------------------------------------*\
Description
    Elastic response spectra of an acceleration record (docs/theory.md §12.3):
    for each period T the single-degree-of-freedom oscillator
        x'' + 2 zeta w x' + w^2 x = -a_g(t),   w = 2 pi / T
    is integrated exactly for a ground acceleration linear between samples
    (Nigam & Jennings 1969: a two-step recurrence in x and x' whose
    coefficients depend on w, zeta and dt only), and
        SD  = max |x|,   PSV = w SD,   PSA = w^2 SD,
        SA  = max |x'' + a_g| = max |2 zeta w x' + w^2 x|   (absolute acceleration).

Usage
    const auto s = responseSpectrum(record, {0.1, 0.2, 0.5}, 0.05);   // s[k].psa [g] at period 0.1 s ...
\*---------------------------------------------------------------------------*/
#include "seismic/AccelerationRecord.H"

#include <vector>

namespace sgf {

struct SpectralOrdinate {
    double period = 0; ///< [s]
    double sd = 0; ///< relative displacement [m]
    double psv = 0; ///< pseudo-velocity [m/s]
    double psa = 0; ///< pseudo-acceleration [g]
    double sa = 0; ///< absolute acceleration [g]
};

/// The spectrum of r at the given periods (> 0) for the damping ratio zeta in [0, 1).
std::vector<SpectralOrdinate> responseSpectrum(const AccelerationRecord& r, const std::vector<double>& periods,
                                               double zeta);

} // namespace sgf
