#pragma once
/*---------------------------------------------------------------------------*\
Description
    A wall's translation driven by an acceleration history along one
    direction (docs/theory.md §12.5): a recorded ground motion, processed as
    motionInfo processes it (seismic/RecordProcessing.H), or a sine sweep.
    The acceleration samples are integrated to the velocity by trapezoidal
    sums; the velocity is linear between samples (its slope the mean of the
    two accelerations) and the wall's displacement is its exact integral, so
    a wall moved by displacementAt differences and a ghost given velocityAt
    see one motion.

    Time and amplitude: the model's time is t = startTime + timeScale * t_rec,
    its acceleration scale * a_rec(t_rec), so its velocity is scaled by
    scale * timeScale and its displacement by scale * timeScale^2 (a table
    motion compressed in time: timeScale < 1). Before startTime the wall is
    at rest; after the record's end it stays where the record left it, at
    rest (the velocity left by the processing at the end is reported).

    Sine sweep: a(tau) = A sin(2 pi (f0 tau + (f1 - f0) tau^2 / (2 T))),
    0 <= tau <= T, with cosine ramps of one period of f0 at both ends,
    sampled 40 times per period of the higher frequency, less
    (alpha + beta tau / T) times the ramps' envelope, with alpha and beta
    such that the velocity and the displacement at the end are zero: the
    table starts and ends at rest where it began. It may be processed too.

Usage (in a wall's entry of `boundaries`, in place of `velocity`)
    motion
    {
        type        record;
        file        "constant/motions/RSN1114_KOBE_H1.txt";   // relative to the case
        deltaT      0.01;          // of a record of one value per line
        units       g;             // g or SI (m/s^2)
        direction   (1 0 0);
        scale       0.5;
        timeScale   1;
        startTime   0;
        processing  { baseline 2; highpass 0.5; lowpass 25; }   // motionInfo's options
    }
    motion
    {
        type sineSweep; direction (1 0 0); amplitude 0.05; units g;
        startFrequency 1; endFrequency 20; duration 10;
    }

    | keyword    | meaning                                             | default |
    | type       | record or sineSweep                                 | -       |
    | direction  | of the motion (made unit length)                    | -       |
    | scale      | acceleration factor                                 | 1       |
    | timeScale  | model time per record time                          | 1       |
    | startTime  | when the motion starts [s]                          | 0       |
    | file       | record: the file (formats of AccelerationRecord.H)  | -       |
    | deltaT     | record: its step, for one value per line [s]        | -       |
    | units      | g or SI                                             | g       |
    | processing | { baseline N; baselineFit velocity; taper s; highpass Hz; lowpass Hz; filterOrder 4; causal none|highpass|lowpass|both; } | none |
    | amplitude, startFrequency, endFrequency, duration | sineSweep: A, f0, f1 [Hz], T [s] | - |
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "core/primitives/Vec3.H"

#include <string>
#include <vector>

namespace sgf {

class RecordMotion {
public:
    /// From the `motion` sub-dictionary; errors name its file, line and keyword.
    explicit RecordMotion(const Dictionary& d);
    static std::vector<std::string> keywords();

    Vec3 accelerationAt(double t) const;
    Vec3 velocityAt(double t) const;
    Vec3 displacementAt(double t) const;
    double endTime() const { return tEnd_; }
    /// The largest |velocity| of the motion [m/s].
    double peakVelocity() const { return pgv_; }
    /// One line for the solver's banner: the record, its processing, its peaks and drift.
    std::string describe() const;

private:
    double scalarAt(const std::vector<double>& y, double t) const;
    Vec3 dir_;
    double t0_ = 0, step_ = 0, tEnd_ = 0; ///< model start, model step, model end [s]
    double pgv_ = 0;
    std::vector<double> a_, v_, d_; ///< model acceleration [m/s^2], velocity, displacement at the samples
    std::string description_;
};

} // namespace sgf
