#pragma once
/*---------------------------------------------------------------------------*\
Description
    An acceleration record (a ground motion): equally spaced samples of the
    acceleration, in g, and the step between them. Read from the formats
    engineers exchange records in:
      - one value per line (the step given by the caller: `dt`),
      - two columns, time and acceleration (spaces, tabs or commas; the step
        from the time column, which must be uniform to 1e-6 of the step),
      - the pySLAMMER CSV: the same with '#' header lines,
      - PEER NGA .AT2: four header lines, the fourth with NPTS and DT, then
        the values, several per line.
    Lines starting with '#' are comments in the first three. Units: g, or SI
    (m/s^2, divided by 9.80665). A non-number, an uneven time column, a
    missing DT or a record without samples is an InputError naming the file
    and line.

Usage
    AccelerationRecord r = AccelerationRecord::read("TAK-090.csv");          // step from the times
    AccelerationRecord k = AccelerationRecord::read("RSN1114_KOBE_H1.txt", 0.01);  // one value a line
    AccelerationRecord p = AccelerationRecord::readProbe("postProcessing/gauges/0/acceleration", 1);
\*---------------------------------------------------------------------------*/
#include <filesystem>
#include <string>
#include <vector>

namespace sgf {

constexpr double standardGravity = 9.80665; ///< m/s^2 per g

struct AccelerationRecord {
    std::vector<double> a; ///< acceleration [g]
    double dt = 0; ///< step [s]
    std::string name; ///< the file's stem

    /// Read `file`; `dt` (> 0) is required for one value per line, and checked against a time
    /// column or an AT2 header if given. `units`: "g" or "SI".
    static AccelerationRecord read(const std::filesystem::path& file, double dt = 0, const std::string& units = "g");
    /// Column `column` (1: the first number after the time; a vector probe's components are
    /// counted one by one: probe 0's x y z are 1 2 3, probe 1's 4 5 6) of an OpenFOAM probe file
    /// (particleProbes, probeHistories). A time column that is not uniform is resampled linearly
    /// at the step `dt`, or at the mean step if dt is 0. `units`: "SI" (the solver's) or "g".
    static AccelerationRecord readProbe(const std::filesystem::path& file, int column, double dt = 0,
                                        const std::string& units = "SI");
    /// Largest |a| [g].
    double pga() const;
};

} // namespace sgf
