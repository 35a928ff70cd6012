/*---------------------------------------------------------------------------*\
Application
    responseSpectrum

Description
    The elastic response spectrum of an acceleration record, or of an
    acceleration history a probe wrote (-probe FILE -column N, SI units by
    default), for one damping ratio: relative displacement SD, pseudo-velocity
    PSV, pseudo-acceleration PSA and absolute acceleration SA of the
    single-degree-of-freedom oscillator, integrated exactly for an input
    linear between samples (Nigam & Jennings 1969; docs/theory.md §12.3). The
    record may be processed first as motionInfo processes it.
    Writes postProcessing/responseSpectrum/<record>.dat (period [s], SD [m],
    PSV [m/s], PSA [g], SA [g]) and a PNG of PSA and SA (unless -noPlot).

Usage
    responseSpectrum -record FILE [-dt DT] [-units g|SI] [-damping 0.05] [-periods 0.01:0.01:4]
    responseSpectrum -probe postProcessing/gauges/0/acceleration -column 1 [-dt DT] ...
        [processing options as motionInfo's] [-noPlot]
\*---------------------------------------------------------------------------*/
#include "core/error/Error.H"
#include "core/primitives/FormatNumber.H"
#include "io/AtomicFiles.H"
#include "io/TablePlot.H"
#include "seismic/RecordArguments.H"
#include "seismic/ResponseSpectrum.H"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

using namespace sgf;

namespace {

/// "first:step:last" -> first, first + step, ... <= last (1e-9 of a step of slack).
std::vector<double> periodRange(const std::string& spec) {
    std::vector<double> parts;
    std::istringstream in(spec);
    for (std::string p; std::getline(in, p, ':');) {
        char* end = nullptr;
        const double v = std::strtod(p.c_str(), &end);
        if (p.empty() || *end != '\0') parts.clear(), parts.push_back(NAN);
        parts.push_back(v);
    }
    const bool ok = parts.size() == 3 && parts[0] > 0 && parts[1] > 0 && parts[2] >= parts[0] &&
        (parts[2] - parts[0]) / parts[1] < 1e6;
    if (!ok)
        throw InputError("responseSpectrum: -periods '" + spec +
                         "': expected first:step:last with 0 < first <= last and step > 0 [s], e.g. 0.01:0.01:4");
    std::vector<double> T;
    for (std::size_t k = 0; parts[0] + static_cast<double>(k) * parts[1] <= parts[2] + 1e-9 * parts[1]; ++k)
        T.push_back(parts[0] + static_cast<double>(k) * parts[1]);
    return T;
}

int run(int argc, char** argv) {
    ArgList args("responseSpectrum", "Elastic response spectrum (SD, PSV, PSA, SA) of a record or a probe history.",
                 withRecordOptions({{"damping", "ratio", "the oscillators' damping ratio (default 0.05)"},
                                    {"periods", "first:step:last", "the periods [s] (default 0.01:0.01:4)"},
                                    {"noPlot", "", "do not draw the PNG"}},
                                   true, true));
    if (!args.parse(argc, argv)) return 0;
    const RecordProcessing processing = processingFromArguments(args);
    const AccelerationRecord rec = processRecord(recordFromArguments(args), processing);
    const double zeta = args.found("damping") ? args.getNumber("damping") : 0.05;
    const std::vector<double> periods = periodRange(args.get("periods", "0.01:0.01:4"));
    const std::vector<SpectralOrdinate> s = responseSpectrum(rec, periods, zeta);
    const auto peak = std::max_element(s.begin(), s.end(), [](auto& x, auto& y) { return x.psa < y.psa; });
    std::cout << "Record " << rec.name << ": " << rec.a.size() << " samples, dt " << rec.dt << " s, PGA "
              << formatNumber(rec.pga()) << " g\nProcessing: " << processing.describe() << "\nDamping " << zeta << ", "
              << periods.size() << " periods from " << periods.front() << " to " << periods.back() << " s\n"
              << "Peak PSA " << formatNumber(peak->psa) << " g at T = " << formatNumber(peak->period) << " s\n";
    if (rec.dt > periods.front() / 10)
        std::cout << "Note: dt " << rec.dt << " s is more than a tenth of the shortest period " << periods.front()
                  << " s; the exact integration assumes the input linear between samples\n";
    std::ostringstream table;
    table << "# responseSpectrum: record " << rec.name << ", damping " << zeta
          << ", processing: " << processing.describe() << "\n# period [s]  SD [m]  PSV [m/s]  PSA [g]  SA [g]\n";
    for (const SpectralOrdinate& o : s)
        table << formatNumber(o.period) << ' ' << formatNumber(o.sd) << ' ' << formatNumber(o.psv) << ' '
              << formatNumber(o.psa) << ' ' << formatNumber(o.sa) << '\n';
    const std::filesystem::path dir = std::filesystem::path("postProcessing") / "responseSpectrum";
    std::filesystem::create_directories(dir);
    const auto dat = dir / (rec.name + ".dat"), png = dir / (rec.name + ".png");
    writeFileAtomic(dat, table.str());
    std::cout << "Wrote " << dat.string() << "\n";
    if (!args.found("noPlot")) {
        TablePlot plot;
        plot.title = rec.name + ", " + formatNumber(100 * zeta) + " % damping";
        plot.columns = "3,4";
        plot.onePanel = true;
        std::cout << plotTableReport(dat, png, plot) << "\n";
    }
    std::cout << "End" << std::endl;
    return 0;
}

} // namespace

int main(int argc, char** argv) { return sgf::guardedMain(run, argc, argv); }
