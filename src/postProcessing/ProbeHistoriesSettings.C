// probeHistories: reading and checking system/probeHistoriesDict.
#include "postProcessing/ProbeHistories.H"
#include "submodels/kernels/Kernel.H"

#include <algorithm>

namespace sgf {

namespace {

double positiveNumber(const Dictionary& d, const std::string& key, double deflt) {
    const double r = d.getOrDefault<double>(key, deflt);
    if (!(r > 0)) d.error(key, "expected a positive number, found " + std::to_string(r));
    return r;
}

ProbeSpec::Type probeType(const Dictionary& d, const std::string& key) {
    return d.getWord(key, {"particle", "point"}) == "particle" ? ProbeSpec::Type::particle : ProbeSpec::Type::point;
}

} // namespace

ProbeHistoriesSettings readProbeHistoriesSettings(const Dictionary& d) {
    d.checkKeywords({"fields", "cloud", "probes", "probeLocations", "mode", "smoothingLengthRatio", "maxDistance",
                     "kernel", "particleSpacing", "writePrecision", "relativeTo"});
    ProbeHistoriesSettings s;
    s.cloud = d.getOrDefault<std::string>("cloud", "soil");

    if (!d.found("fields")) d.error("", "missing keyword 'fields', e.g. fields (U displacement sigma);");
    s.fields = d.get<std::vector<std::string>>("fields");
    if (s.fields.empty()) d.error("fields", "expected at least one field, e.g. (U sigma)");
    for (std::size_t i = 0; i < s.fields.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (s.fields[i] == s.fields[j]) d.error("fields", "field '" + s.fields[i] + "' is listed twice");

    if (d.isDict("kernel")) {
        s.kernel = d.subDict("kernel").getWord("type", Kernel::Registry::names());
        d.subDict("kernel").checkKeywords({"type"});
    } else if (d.found("kernel")) {
        s.kernel = d.getWord("kernel", Kernel::Registry::names());
    }
    const double ratio = positiveNumber(d, "smoothingLengthRatio", 1.2);
    const double maxDistance = d.found("maxDistance") ? positiveNumber(d, "maxDistance", 1) : 0;
    if (d.found("particleSpacing")) {
        s.particleSpacing = d.get<double>("particleSpacing");
        if (!(s.particleSpacing > 0)) d.error("particleSpacing", "expected a positive spacing");
    }
    if (d.found("relativeTo")) {
        s.relativeTo = d.get<std::string>("relativeTo");
        for (const auto& f : s.fields)
            if (f == "U_mag" || f == "displacement_mag" || f == "acceleration_mag")
                d.error("relativeTo",
                        "field " + f +
                            " with relativeTo: the magnitude of a relative vector is "
                            "not taken here; ask for the vector and take its magnitude");
    }
    if (d.found("writePrecision")) {
        s.writePrecision = d.get<int>("writePrecision");
        if (s.writePrecision < 1 || s.writePrecision > 17) d.error("writePrecision", "expected 1 to 17");
    }

    const bool haveProbes = d.found("probes"), haveList = d.found("probeLocations");
    if (haveProbes && haveList)
        d.error("probeLocations",
                "give either 'probes { name { type ..; location ..; } }' or "
                "'probeLocations ((x y z) ..); mode ..;', not both");
    if (!haveProbes && !haveList)
        d.error("",
                "no probes: add 'probes { crest { type particle; location (0.1 0.2 0); } }' or "
                "'probeLocations ((0.1 0.2 0)); mode point;'");
    if (d.found("mode") && !haveList) d.error("mode", "'mode' goes with 'probeLocations'");

    if (haveList) {
        const ProbeSpec::Type type = d.found("mode") ? probeType(d, "mode") : ProbeSpec::Type::point;
        const auto locs = d.get<std::vector<Vec3>>("probeLocations");
        if (locs.empty()) d.error("probeLocations", "expected at least one location");
        for (std::size_t i = 0; i < locs.size(); ++i) {
            ProbeSpec p;
            p.name = "probe" + std::to_string(i);
            p.key = "probeLocations";
            p.type = type;
            p.location = locs[i];
            p.smoothingLengthRatio = ratio;
            p.maxDistance = maxDistance;
            s.probes.push_back(p);
        }
        return s;
    }

    if (!d.isDict("probes"))
        d.error("probes", "expected a dictionary of probes: probes { crest { type particle; location (x y z); } }");
    const Dictionary& pd = d.subDict("probes");
    for (const std::string& name : pd.keys()) {
        if (!pd.isDict(name))
            pd.error(name, "expected a probe sub-dictionary: " + name + " { type particle|point; location (x y z); }");
        const Dictionary& q = pd.subDict(name);
        ProbeSpec p;
        p.name = name;
        p.key = name;
        p.maxDistance = q.found("maxDistance") ? positiveNumber(q, "maxDistance", 1) : maxDistance;
        if (!q.found("type")) q.error("", "probe '" + name + "' needs 'type particle;' or 'type point;'");
        p.type = probeType(q, "type");
        if (p.type == ProbeSpec::Type::particle) {
            q.checkKeywords({"type", "location", "origId", "maxDistance"});
            if (q.found("origId") == q.found("location"))
                q.error(q.found("origId") ? "origId" : "",
                        "a particle probe needs exactly one of 'location (x y z);' (nearest particle) or "
                        "'origId N;'");
            if (q.found("origId")) {
                p.byId = true;
                p.origId = q.get<long>("origId");
            } else {
                p.location = q.get<Vec3>("location");
            }
        } else {
            q.checkKeywords({"type", "location", "smoothingLengthRatio", "maxDistance"});
            if (!q.found("location")) q.error("", "point probe '" + name + "' needs 'location (x y z);'");
            p.location = q.get<Vec3>("location");
            p.smoothingLengthRatio = positiveNumber(q, "smoothingLengthRatio", ratio);
        }
        s.probes.push_back(p);
    }
    if (s.probes.empty()) d.error("probes", "expected at least one probe");
    return s;
}

} // namespace sgf
