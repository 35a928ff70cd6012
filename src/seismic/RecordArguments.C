#include "seismic/RecordArguments.H"
#include "core/error/Error.H"

#include <cmath>

namespace sgf {

std::vector<ArgList::Option> withRecordOptions(std::vector<ArgList::Option> own, bool probes, bool processing) {
    std::vector<ArgList::Option> o = {
        {"record", "file", "the acceleration record (one value a line, time and value, pySLAMMER CSV, .AT2)"},
        {"dt", "s", "the step of a record of one value per line (of a probe: resample at it)"},
        {"units", "g|SI", "the record's units (default g; of a probe SI)"},
        {"name", "word", "the result files' name (default: the record's file name without extension)"}};
    if (probes) {
        o.push_back({"probe", "file", "a probe history (particleProbes, probeHistories) instead of -record"});
        o.push_back({"column", "N", "the probe file's number to read after the time (1: the first)"});
    }
    if (processing) {
        o.push_back({"baseline", "order", "baseline correction: subtract a fitted polynomial of this order"});
        o.push_back({"baselineFit", "acceleration|velocity|displacement", "what it is fitted to (default velocity)"});
        o.push_back({"taper", "s", "cosine ramps of this length at both ends"});
        o.push_back({"highpass", "Hz", "Butterworth high-pass corner"});
        o.push_back({"lowpass", "Hz", "Butterworth low-pass corner (below Nyquist, 1/(2 dt))"});
        o.push_back({"filterOrder", "N", "order of both filters (default 4)"});
        o.push_back({"causal", "highpass|lowpass|both", "filter forward only (default: forward and backward)"});
    }
    own.insert(own.end(), o.begin(), o.end());
    return own;
}

AccelerationRecord recordFromArguments(const ArgList& args) {
    const std::string app = args.application();
    const double dt = args.found("dt") ? args.getNumber("dt") : 0.0;
    if (args.found("dt") && !(dt > 0)) throw InputError(app + ": -dt " + args.get("dt") + ": expected a step > 0 [s]");
    AccelerationRecord r;
    if (args.found("probe")) {
        if (args.found("record")) throw InputError(app + ": give -record or -probe, not both");
        if (!args.found("column"))
            throw InputError(app + ": -probe needs -column N (1: the first number after the time)");
        const double c = args.getNumber("column");
        if (!(c >= 1) || c != std::floor(c))
            throw InputError(app + ": -column " + args.get("column") + ": expected a whole number >= 1");
        r = AccelerationRecord::readProbe(args.get("probe"), static_cast<int>(c), dt, args.get("units", "SI"));
    } else {
        if (!args.found("record")) throw InputError(app + ": give -record FILE" + args.usage());
        r = AccelerationRecord::read(args.get("record"), dt, args.get("units", "g"));
    }
    r.name = args.get("name", r.name);
    if (r.name.empty() || r.name.find('/') != std::string::npos)
        throw InputError(app + ": -name '" + r.name + "': expected a file name without '/'");
    return r;
}

RecordProcessing processingFromArguments(const ArgList& args) {
    const std::string app = args.application();
    RecordProcessing p;
    const auto whole = [&](const std::string& opt) {
        const double v = args.getNumber(opt);
        if (v != std::floor(v)) throw InputError(app + ": -" + opt + " " + args.get(opt) + ": expected a whole number");
        return static_cast<int>(v);
    };
    if (args.found("baseline")) p.baselineOrder = whole("baseline");
    if (args.found("baselineFit")) {
        if (!args.found("baseline")) throw InputError(app + ": -baselineFit needs -baseline ORDER");
        p.baselineFit = baselineFitNamed(args.get("baselineFit"), app + ": -baselineFit");
    }
    if (args.found("taper")) p.taperStart = p.taperEnd = args.getNumber("taper");
    if (args.found("highpass")) p.highpassHz = args.getNumber("highpass");
    if (args.found("lowpass")) p.lowpassHz = args.getNumber("lowpass");
    for (const char* opt : {"highpass", "lowpass"})
        if (args.found(opt) && !(args.getNumber(opt) > 0))
            throw InputError(app + ": -" + opt + " " + args.get(opt) + ": expected a corner > 0 [Hz]");
    if (args.found("filterOrder")) p.filterOrder = whole("filterOrder");
    if (args.found("causal")) {
        const std::string c = args.get("causal");
        if (c != "highpass" && c != "lowpass" && c != "both")
            throw InputError(app + ": -causal '" + c + "': expected highpass, lowpass or both");
        p.causalHighpass = c != "lowpass";
        p.causalLowpass = c != "highpass";
    }
    return p;
}

} // namespace sgf
