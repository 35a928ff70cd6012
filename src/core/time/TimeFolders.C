#include "core/time/TimeFolders.H"

#include "core/error/Error.H"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace sgf {

namespace fs = std::filesystem;

std::vector<std::pair<double, std::string>> listTimeFolders(const fs::path& caseDir) {
    std::vector<std::pair<double, std::string>> out;
    std::error_code ec;
    for (fs::directory_iterator it(caseDir, ec), end; !ec && it != end; it.increment(ec)) {
        if (!it->is_directory(ec)) continue;
        const std::string n = it->path().filename().string();
        if (n.empty() || n[0] == '.' || n == "constant" || n == "system") continue;
        const char c0 = n[0];
        const char c1 = n.size() > 1 ? n[1] : '\0';
        const bool looksNumeric = std::isdigit(static_cast<unsigned char>(c0)) ||
            ((c0 == '-' || c0 == '+' || c0 == '.') && (std::isdigit(static_cast<unsigned char>(c1)) || c1 == '.'));
        if (!looksNumeric) continue;
        char* stop = nullptr;
        const double v = std::strtod(n.c_str(), &stop);
        if (stop != n.c_str() + n.size() || !std::isfinite(v)) continue;
        out.emplace_back(v, n);
    }
    if (ec) throw RunError("cannot list '" + caseDir.string() + "': " + ec.message());
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace sgf
