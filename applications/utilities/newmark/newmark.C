/*---------------------------------------------------------------------------*\
Application
    newmark

Description
    Newmark's rigid sliding block for an acceleration record, as SLAMMER 1.1
    computes it (src/seismic/NewmarkRigidBlock.H): the permanent displacement
    of a block of yield acceleration ky, sliding one way, for the record
    ("normal") and the record times -1 ("inverse"). The record may be
    processed first as motionInfo processes it (none by default), and scaled
    by a factor or to a target PGA; SLAMMER scales by the record's database
    PGA (give it as -recordPga), not by the sampled peak.
    Writes the displacement histories to
    postProcessing/newmark/<record>_ky<KY>.dat
    (time, then the displacement of each direction, cm) and ends its output
    with one line
        rigid block: normal D1 cm, inverse D2 cm

Usage
    newmark -record FILE -ky KY [-dt DT] [-units g|SI] [-scale S | -pga P [-recordPga Q]]
            [-direction normal|inverse|both] [processing options as motionInfo's]
\*---------------------------------------------------------------------------*/
#include "core/args/ArgList.H"
#include "core/error/Error.H"
#include "core/primitives/FormatNumber.H"
#include "io/AtomicFiles.H"
#include "seismic/RecordArguments.H"
#include "seismic/NewmarkRigidBlock.H"

#include <filesystem>
#include <iostream>
#include <sstream>

using namespace sgf;

namespace {

int run(int argc, char** argv) {
    ArgList args("newmark", "Rigid-block (Newmark) sliding displacement of an acceleration record, as SLAMMER 1.1.",
                 withRecordOptions({{"ky", "g", "the yield acceleration"},
                                    {"scale", "factor", "multiply the record by this"},
                                    {"pga", "g", "scale the record to this peak acceleration"},
                                    {"recordPga", "g", "the record's own PGA for -pga (default: its sampled peak)"},
                                    {"direction", "normal|inverse|both", "which way the block slides (default both)"}},
                                   false, true));
    if (!args.parse(argc, argv)) return 0;
    if (!args.found("record") || !args.found("ky"))
        throw InputError("newmark: give -record FILE and -ky KY" + args.usage());
    const RecordProcessing processing = processingFromArguments(args);
    const AccelerationRecord rec = processRecord(recordFromArguments(args), processing);
    const double ky = args.getNumber("ky");
    if (!(ky > 0)) throw InputError("newmark: -ky " + args.get("ky") + ": expected a yield acceleration > 0 [g]");
    if (args.found("scale") && args.found("pga")) throw InputError("newmark: give -scale or -pga, not both");
    double scale = 1.0;
    if (args.found("scale")) scale = args.getNumber("scale");
    if (args.found("pga")) {
        const double peak = args.found("recordPga") ? args.getNumber("recordPga") : rec.pga();
        if (!(peak > 0)) throw InputError("newmark: the record's PGA is zero: nothing to scale");
        scale = args.getNumber("pga") / peak;
    }
    if (!(scale > 0)) throw InputError("newmark: the scale must be positive (-direction inverse reverses the record)");
    const std::string dir = args.get("direction", "both");
    if (dir != "normal" && dir != "inverse" && dir != "both")
        throw InputError("newmark: -direction '" + dir + "': expected normal, inverse or both");
    std::vector<std::pair<std::string, NewmarkResult>> results;
    if (dir != "inverse") results.push_back({"normal", newmarkRigidBlock(rec.a, rec.dt, ky, scale)});
    if (dir != "normal") results.push_back({"inverse", newmarkRigidBlock(rec.a, rec.dt, ky, -scale)});
    std::cout << "Record " << rec.name << ": " << rec.a.size() << " samples, dt " << rec.dt << " s, PGA " << rec.pga()
              << " g, scaled by " << scale << "; ky " << ky << " g\nProcessing: " << processing.describe() << "\n";

    std::ostringstream out;
    out << "# newmark rigid block: record " << rec.name << ", ky " << ky << " g, scale " << scale << "\n# time [s]";
    for (const auto& [name, r] : results) out << "  " << name << " [cm]";
    out << '\n';
    for (std::size_t k = 0; k < rec.a.size(); ++k) {
        out << (k * rec.dt);
        for (const auto& [name, r] : results) out << ' ' << formatNumber(r.history[k], 9);
        out << '\n';
    }
    const std::filesystem::path file =
        std::filesystem::path("postProcessing") / "newmark" / (rec.name + "_ky" + formatNumber(ky, 6) + ".dat");
    std::filesystem::create_directories(file.parent_path());
    writeFileAtomic(file, out.str());
    std::cout << "Wrote " << file.string() << "\n";
    std::string line = "rigid block:";
    for (std::size_t k = 0; k < results.size(); ++k)
        line += std::string(k ? "," : "") + " " + results[k].first + " " +
            formatNumber(results[k].second.displacement, 9) + " cm";
    std::cout << line << std::endl;
    return 0;
}

} // namespace

int main(int argc, char** argv) { return sgf::guardedMain(run, argc, argv); }
