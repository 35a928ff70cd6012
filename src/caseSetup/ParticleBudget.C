// The particle budget of a setup: every part counts the particles it will make before it
// allocates them (lattice points, filled wall regions, plane walls), against maxParticles or
// what the machine's memory holds, so a mistyped spacing stops with a message instead of
// filling the memory.
#include "caseSetup/CaseSetupDetail.H"

#include <climits>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <unistd.h>

namespace sgf::caseSetupDetail {

namespace {

/// "1.2 GB", "3.4 TB"; plain bytes beyond petabytes.
std::string bytesText(double b) {
    const char* units[] = {"bytes", "kB", "MB", "GB", "TB", "PB"};
    int u = 0;
    while (u < 5 && b >= 1000) {
        b /= 1000;
        ++u;
    }
    char s[48];
    if (b >= 1000)
        std::snprintf(s, sizeof s, "%.2g bytes", b * 1e15);
    else
        std::snprintf(s, sizeof s, u ? "%.3g %s" : "%.0f %s", b, units[u]);
    return s;
}

/// A number in a cgroup file ("max" or a missing file: none).
double cgroupLimit(const char* file) {
    std::ifstream in(file);
    double v = 0;
    if (!(in >> v) || !(v > 0)) return 0;
    return v;
}

} // namespace

double machineMemoryBytes() {
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
    double mem = pages > 0 && page > 0 ? double(pages) * double(page) : 0;
    for (const char* f : {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
        const double c = cgroupLimit(f);
        if (c > 0 && (mem == 0 || c < mem)) mem = c;
    }
    return mem;
}

ParticleBudget particleBudget(const Dictionary& d) {
    ParticleBudget b;
    if (d.found("maxParticles")) {
        const double m = d.get<double>("maxParticles");
        if (!(m >= 1 && m <= INT_MAX))
            d.error("maxParticles",
                    "expected a number of particles from 1 to " + std::to_string(INT_MAX) +
                        " (the solver numbers particles with 32-bit integers), found " + num(m));
        b.limit = std::floor(m);
        b.limitText = "maxParticles at " + d.keyPos("maxParticles").str();
        b.userLimit = true;
        return b;
    }
    const double mem = machineMemoryBytes();
    b.limit = std::min(std::floor(mem / kSetupBytesPerParticle), double(INT_MAX));
    b.limitText = b.limit == INT_MAX ? "the solver numbers particles with 32-bit integers"
                                     : "the " + bytesText(mem) + " of memory of this machine at " +
            std::to_string(kSetupBytesPerParticle) + " bytes each";
    if (!(b.limit >= 1)) { // no memory size known: only the 32-bit limit
        b.limit = INT_MAX;
        b.limitText = "the solver numbers particles with 32-bit integers";
    }
    return b;
}

std::string ParticleBudget::add(double n, const std::string& what) {
    const std::string hint = userLimit ? " Check the spacing and the sizes, or raise maxParticles."
                                       : " Check the spacing and the sizes (lengths are in the units of the vertices, "
                                         "scaled by convertToMeters), or set the limit with 'maxParticles N;'.";
    if (!(n >= 0)) return what + ": that is not a number of particles (nan or negative)." + hint;
    const double total = used + n;
    if (total <= limit) {
        used = total;
        return "";
    }
    const std::string each = std::to_string(kSetupBytesPerParticle) + " bytes each";
    return what + (used > 0 ? "; with the " + num(used) + " particles counted before, " : ". ") + num(total) +
        " particles need about " + bytesText(total * kSetupBytesPerParticle) + " in setParticles (" + each +
        "; the solver needs up to " + std::to_string(kSolverBytesPerParticle) +
        " bytes each): more than the limit of " + std::to_string(static_cast<long long>(limit)) + " particles (" +
        limitText + ")." + hint;
}

} // namespace sgf::caseSetupDetail
