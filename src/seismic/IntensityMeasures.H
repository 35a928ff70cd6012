#pragma once
/*---------------------------------------------------------------------------*\
Description
    What engineers read off an acceleration record (docs/theory.md §12.2):
        velocity, displacement   trapezoidal integration from rest; their values at the end
                                 (vEnd, dEnd) are the drift the processing left
        PGA, PGV, PGD            the largest absolute values
        Arias intensity          Ia = pi/(2g) integral a^2 dt   [m/s], a in m/s^2
        D5-95                    the time between 5 % and 95 % of Ia (significant duration)
        mean period Tm           sum C_i^2 / f_i / sum C_i^2 over the Fourier amplitudes C_i of
                                 the record at 0.25 <= f_i <= 20 Hz (Rathje et al. 1998; Rathje &
                                 Bray 2000), f_i = i / (N dt), by FFT (seismic/FourierSpectrum.H)
    The record is used as given (no baseline correction or filtering: that is
    the processing's, applied before).

Usage
    const IntensityMeasures m = intensityMeasures(record);   // m.pga [g], m.pgv [m/s], m.tm [s] ...
\*---------------------------------------------------------------------------*/
#include "seismic/AccelerationRecord.H"

#include <vector>

namespace sgf {

struct IntensityMeasures {
    double pga = 0; ///< [g]
    double pgv = 0; ///< [m/s]
    double pgd = 0; ///< [m]
    double vEnd = 0, dEnd = 0; ///< velocity [m/s] and displacement [m] at the end: the drift left
    double arias = 0; ///< Arias intensity [m/s]
    double t5 = 0, t95 = 0, d595 = 0; ///< times of 5 % and 95 % of Ia, and the duration between [s]
    double tm = 0; ///< mean period [s] (0 when no Fourier amplitude falls in 0.25-20 Hz)
};

/// Trapezoidal integral of x (step dt) from 0: y[0] = 0, y[k] = y[k-1] + dt (x[k-1] + x[k]) / 2.
std::vector<double> integrateTrapezoidal(const std::vector<double>& x, double dt);

IntensityMeasures intensityMeasures(const AccelerationRecord& r);

} // namespace sgf
