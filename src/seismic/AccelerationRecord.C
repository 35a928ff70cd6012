#include "seismic/AccelerationRecord.H"
#include "core/error/Error.H"
#include "core/primitives/FormatNumber.H"
#include "seismic/LineNumbers.H"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace sgf {

namespace {

bool isAt2Header(const std::string& line) { return line.find("NPTS") != std::string::npos; }

} // namespace

AccelerationRecord AccelerationRecord::read(const std::filesystem::path& file, double dt, const std::string& units) {
    if (units != "g" && units != "SI")
        throw InputError(file.string() + ": units '" + units + "': expected g or SI (m/s^2)");
    std::ifstream in(file);
    if (!in) throw InputError(file.string() + ": cannot open the record");
    const std::string where = file.string() + ":";
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    AccelerationRecord r;
    r.name = file.stem().string();
    std::vector<double> nums;
    std::string bad;
    // PEER NGA .AT2: the NPTS/DT line within the first lines, the values after it
    std::size_t first = 0;
    bool at2 = false;
    for (std::size_t k = 0; k < std::min<std::size_t>(lines.size(), 6); ++k)
        if (isAt2Header(lines[k])) {
            at2 = true;
            first = k + 1;
            std::string h = lines[k];
            for (char& c : h)
                if (c == ',' || c == '=') c = ' ';
            std::istringstream hs(h);
            std::string w;
            double headerDt = 0;
            while (hs >> w)
                if ((w == "DT" || w == "DT:") && !(hs >> headerDt)) break;
            if (!(headerDt > 0))
                throw InputError(where + std::to_string(k + 1) + ": an AT2 header without a positive DT ('" + lines[k] +
                                 "'); expected e.g. 'NPTS=  4200, DT=   .0100 SEC'");
            if (dt > 0 && std::abs(dt - headerDt) > 1e-9 * headerDt)
                throw InputError(where + std::to_string(k + 1) + ": the header's DT " + formatNumber(headerDt) +
                                 " differs from -dt " + formatNumber(dt));
            r.dt = headerDt;
        }
    std::vector<double> times;
    std::vector<std::size_t> timeLines; // the file line of each time
    int columns = -1;
    for (std::size_t k = first; k < lines.size(); ++k) {
        const std::string& l = lines[k];
        const auto p = l.find_first_not_of(" \t\r");
        if (p == std::string::npos || l[p] == '#') continue;
        if (!lineNumbers(l, ",", nums, bad))
            throw InputError(where + std::to_string(k + 1) + ": '" + bad +
                             "' is not a number (expected the acceleration" +
                             (at2 ? "s" : ", or time and acceleration") + ")");
        if (at2) {
            r.a.insert(r.a.end(), nums.begin(), nums.end());
            continue;
        }
        if (columns < 0) columns = static_cast<int>(nums.size());
        if (static_cast<int>(nums.size()) != columns || columns < 1 || columns > 2)
            throw InputError(where + std::to_string(k + 1) + ": " + std::to_string(nums.size()) + " values; expected " +
                             (columns == 2 ? "2 (time and acceleration)" : "1 or 2") + " on every line");
        if (columns == 2) times.push_back(nums[0]), timeLines.push_back(k + 1);
        r.a.push_back(nums.back());
    }
    if (r.a.empty()) throw InputError(where + " no acceleration samples");
    if (columns == 2) {
        if (times.size() < 2) throw InputError(where + " one sample: the time column gives no step");
        const double step = times[1] - times[0];
        if (!(step > 0)) throw InputError(where + std::to_string(timeLines[1]) + ": the times must rise");
        for (std::size_t k = 1; k < times.size(); ++k)
            if (std::abs(times[k] - times[k - 1] - step) > 1e-6 * step)
                throw InputError(where + std::to_string(timeLines[k]) + ": the time column is not uniform at sample " +
                                 std::to_string(k + 1) + " (step " + formatNumber(times[k] - times[k - 1]) +
                                 " s, the first " + formatNumber(step) + " s)");
        if (dt > 0 && std::abs(dt - step) > 1e-6 * step)
            throw InputError(where + " the time column's step " + formatNumber(step) + " s differs from -dt " +
                             formatNumber(dt));
        r.dt = step;
    } else if (!at2) {
        if (!(dt > 0)) throw InputError(where + " one value per line: give the step (-dt, s)");
        r.dt = dt;
    }
    if (units == "SI")
        for (double& v : r.a) v /= standardGravity;
    return r;
}

double AccelerationRecord::pga() const {
    double m = 0;
    for (double v : a) m = std::max(m, std::abs(v));
    return m;
}

} // namespace sgf
