#include "core/error/Error.H"
#include "core/primitives/FormatNumber.H"
#include "seismic/AccelerationRecord.H"
#include "seismic/LineNumbers.H"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace sgf {

AccelerationRecord AccelerationRecord::readProbe(const std::filesystem::path& file, int column, double dt,
                                                 const std::string& units) {
    if (units != "g" && units != "SI")
        throw InputError(file.string() + ": units '" + units + "': expected SI (m/s^2, the solver's) or g");
    if (column < 1) throw InputError(file.string() + ": -column " + std::to_string(column) + ": expected 1 or more");
    std::ifstream in(file);
    if (!in) throw InputError(file.string() + ": cannot open the probe file");
    std::vector<double> t, v, nums;
    std::string bad;
    std::size_t lineNo = 0;
    for (std::string line; std::getline(in, line);) {
        ++lineNo;
        if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#')
            continue;
        const std::string where = file.string() + ":" + std::to_string(lineNo) + ": ";
        if (!lineNumbers(line, "()", nums, bad))
            throw InputError(where + "'" + bad + "' is not a number (expected a time and the probes' values)");
        if (nums.size() < static_cast<std::size_t>(column) + 1)
            throw InputError(where + "column " + std::to_string(column) + " asked for, the line has " +
                             std::to_string(nums.size() - 1) + " after the time");
        if (!t.empty() && !(nums[0] > t.back()))
            throw InputError(where + "time " + formatNumber(nums[0]) + " does not follow " + formatNumber(t.back()));
        t.push_back(nums[0]);
        v.push_back(nums[static_cast<std::size_t>(column)]);
    }
    if (t.size() < 2) throw InputError(file.string() + ": fewer than two samples in the probe file");
    const double span = t.back() - t.front(), mean = span / static_cast<double>(t.size() - 1);
    bool uniform = true;
    for (std::size_t k = 1; k < t.size(); ++k) uniform &= std::abs(t[k] - t[k - 1] - mean) <= 1e-6 * mean;
    AccelerationRecord r;
    r.name = file.stem().string() + "_" + std::to_string(column);
    const double toG = units == "SI" ? 1.0 / standardGravity : 1.0;
    if (uniform && (dt <= 0 || std::abs(dt - mean) <= 1e-6 * mean)) {
        r.dt = mean;
        for (double x : v) r.a.push_back(x * toG);
        return r;
    }
    r.dt = dt > 0 ? dt : mean; // resample linearly, from the first time
    std::size_t j = 0;
    for (double s = t.front(); s <= t.back() + 1e-9 * r.dt; s = t.front() + static_cast<double>(r.a.size()) * r.dt) {
        while (j + 2 < t.size() && t[j + 1] < s) ++j;
        const double w = std::min(1.0, std::max(0.0, (s - t[j]) / (t[j + 1] - t[j])));
        r.a.push_back(((1 - w) * v[j] + w * v[j + 1]) * toG);
    }
    return r;
}

} // namespace sgf
