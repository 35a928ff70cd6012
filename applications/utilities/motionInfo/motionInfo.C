/*---------------------------------------------------------------------------*\
Application
    motionInfo

Description
    What engineers read off an acceleration record, after the processing
    asked for (src/seismic/RecordProcessing.H: baseline correction, tapers,
    Butterworth high- and low-pass, causal or zero phase): PGA, PGV, PGD,
    Arias intensity, the significant duration D5-95, the mean period Tm
    (docs/theory.md §12.2, §12.4), and the velocity and displacement left at
    the end of the record (the drift the processing did not remove).
    Writes, in postProcessing/motionInfo/:
        <record>.dat       time [s], acceleration [g], velocity [m/s], displacement [m]
        <record>.measures  the measures, one "name value; // unit" a line
        <record>.png       the three histories (unless -noPlot)

Usage
    motionInfo -record FILE [-dt DT] [-units g|SI] [-baseline ORDER [-baselineFit velocity]]
               [-taper S] [-highpass HZ] [-lowpass HZ] [-filterOrder 4] [-causal highpass|lowpass|both]
               [-noPlot]
\*---------------------------------------------------------------------------*/
#include "core/error/Error.H"
#include "core/primitives/FormatNumber.H"
#include "io/AtomicFiles.H"
#include "io/TablePlot.H"
#include "seismic/IntensityMeasures.H"
#include "seismic/RecordArguments.H"

#include <filesystem>
#include <iostream>
#include <sstream>

using namespace sgf;

namespace {

std::string percent(double part, double whole) { return whole > 0 ? formatNumber(100 * part / whole) + " %" : "-"; }

int run(int argc, char** argv) {
    ArgList args("motionInfo", "Intensity measures and processed velocity/displacement histories of a record.",
                 withRecordOptions({{"noPlot", "", "do not draw the PNG"}}, false, true));
    if (!args.parse(argc, argv)) return 0;
    const AccelerationRecord raw = recordFromArguments(args);
    const RecordProcessing processing = processingFromArguments(args);
    const AccelerationRecord rec = processRecord(raw, processing);
    const IntensityMeasures m = intensityMeasures(rec);
    const std::vector<double> v = integrateTrapezoidal(rec.a, rec.dt), d = integrateTrapezoidal(v, rec.dt);
    std::cout << "Record " << rec.name << ": " << rec.a.size() << " samples, dt " << rec.dt << " s ("
              << formatNumber(0.5 / rec.dt) << " Hz Nyquist), "
              << formatNumber(static_cast<double>(rec.a.size() - 1) * rec.dt)
              << " s\nProcessing: " << processing.describe() << "\n\n"
              << "    PGA     " << formatNumber(m.pga) << " g\n"
              << "    PGV     " << formatNumber(m.pgv) << " m/s\n"
              << "    PGD     " << formatNumber(m.pgd) << " m\n"
              << "    Arias   " << formatNumber(m.arias) << " m/s\n"
              << "    D5-95   " << formatNumber(m.d595) << " s (" << formatNumber(m.t5) << " to " << formatNumber(m.t95)
              << " s)\n"
              << "    Tm      " << formatNumber(m.tm) << " s (Fourier amplitudes at 0.25-20 Hz)\n"
              << "    drift   velocity " << formatNumber(m.vEnd) << " m/s (" << percent(std::abs(m.vEnd), m.pgv)
              << " of PGV), displacement " << formatNumber(m.dEnd) << " m (" << percent(std::abs(m.dEnd), m.pgd)
              << " of PGD) at the end\n\n";

    const std::filesystem::path dir = std::filesystem::path("postProcessing") / "motionInfo";
    std::filesystem::create_directories(dir);
    std::ostringstream table;
    table << "# motionInfo: record " << rec.name << ", processing: " << processing.describe() << "\n"
          << "# time [s]  acceleration [g]  velocity [m/s]  displacement [m]\n";
    const double g = standardGravity;
    for (std::size_t k = 0; k < rec.a.size(); ++k)
        table << formatNumber(static_cast<double>(k) * rec.dt) << ' ' << formatNumber(rec.a[k]) << ' '
              << formatNumber(v[k] * g) << ' ' << formatNumber(d[k] * g) << '\n';
    const auto dat = dir / (rec.name + ".dat"), measures = dir / (rec.name + ".measures"),
               png = dir / (rec.name + ".png");
    writeFileAtomic(dat, table.str());
    std::ostringstream out;
    out << "// motionInfo: record " << rec.name << ", processing: " << processing.describe() << "\n"
        << "samples " << rec.a.size() << ";\ndeltaT " << formatNumber(rec.dt) << "; // s\n"
        << "PGA " << formatNumber(m.pga) << "; // g\nPGV " << formatNumber(m.pgv) << "; // m/s\nPGD "
        << formatNumber(m.pgd) << "; // m\n"
        << "AriasIntensity " << formatNumber(m.arias) << "; // m/s\nD5_95 " << formatNumber(m.d595) << "; // s\nt5 "
        << formatNumber(m.t5) << "; // s\nt95 " << formatNumber(m.t95) << "; // s\nTm " << formatNumber(m.tm)
        << "; // s\nvelocityAtEnd " << formatNumber(m.vEnd) << "; // m/s\ndisplacementAtEnd " << formatNumber(m.dEnd)
        << "; // m\n";
    writeFileAtomic(measures, out.str());
    std::cout << "Wrote " << dat.string() << " and " << measures.string() << "\n";
    if (!args.found("noPlot")) {
        TablePlot plot;
        plot.title = rec.name;
        std::cout << plotTableReport(dat, png, plot) << "\n";
    }
    std::cout << "End" << std::endl;
    return 0;
}

} // namespace

int main(int argc, char** argv) { return sgf::guardedMain(run, argc, argv); }
