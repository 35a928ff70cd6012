#pragma once
/*---------------------------------------------------------------------------*\
Description
    The processing of an acceleration record before it is used (docs/theory.md
    §12.4), in this order:
      1. baseline correction: a polynomial of the given order is fitted by least
         squares to the acceleration, to its velocity or to its displacement
         (trapezoidal integrals from rest), and its own zeroth, first or second
         time derivative is subtracted from the acceleration; the order must be
         at least 0, 1 or 2 for the fit to change anything;
      2. cosine tapers: the first and last given seconds multiplied by the
         half-cosine ramps (1 - cos(pi t / Ts)) / 2 and its mirror;
      3. a Butterworth high-pass, then a low-pass (seismic/Butterworth.H), of
         one order, each causal or zero phase (forward and backward).
    A step left at its default is skipped. The result is a record of the same
    length and step.
Usage
    RecordProcessing p;
    p.baselineOrder = 2;  p.highpassHz = 0.5;  p.lowpassHz = 25;   // zero phase, order 4
    const AccelerationRecord processed = processRecord(record, p);
    std::cout << p.describe() << '\n';
\*---------------------------------------------------------------------------*/
#include "seismic/AccelerationRecord.H"

#include <string>
#include <vector>

namespace sgf {

enum class BaselineFit { acceleration = 0, velocity = 1, displacement = 2 }; ///< value: derivatives taken

struct RecordProcessing {
    int baselineOrder = -1; ///< -1: no baseline correction
    BaselineFit baselineFit = BaselineFit::velocity;
    double taperStart = 0, taperEnd = 0; ///< lengths of the cosine ramps [s]
    double highpassHz = 0, lowpassHz = 0; ///< corners; 0: no filter
    int filterOrder = 4;
    bool causalHighpass = false, causalLowpass = false; ///< false: forward and backward
    bool any() const;
    /// One line: "baseline order 2 (fit to velocity), high-pass 0.5 Hz (order 4, zero phase), ..."
    std::string describe() const;
};

/// The correction of step 1 applied to a (any units) sampled every dt.
std::vector<double> baselineCorrect(const std::vector<double>& a, double dt, int order, BaselineFit fit);

/// Step 2: the cosine ramps over the first `start` and the last `end` seconds.
std::vector<double> cosineTaper(const std::vector<double>& a, double dt, double start, double end);

/// Steps 1-3.
AccelerationRecord processRecord(const AccelerationRecord& record, const RecordProcessing& p);

/// "velocity", "displacement" or "acceleration" -> the fit; anything else is an InputError naming `where`.
BaselineFit baselineFitNamed(const std::string& name, const std::string& where);

} // namespace sgf
