#include "io/TablePlot.H"

#include <cstdlib>
#include <system_error>

namespace sgf {

namespace {

std::filesystem::path plotScript() {
    const std::filesystem::path rel = std::filesystem::path("etc") / "python" / "plotTable.py";
    if (const char* dir = std::getenv("SGF_PROJECT_DIR"); dir && *dir) return std::filesystem::path(dir) / rel;
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec); // <project>/platforms/<p>/bin/app
    return ec ? rel : exe.parent_path().parent_path().parent_path().parent_path() / rel;
}

std::string quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

} // namespace

std::string plotTable(const std::filesystem::path& table, const std::filesystem::path& png, const TablePlot& plot) {
    const std::filesystem::path script = plotScript();
    if (!std::filesystem::exists(script)) return "the plotting script " + script.string() + " is not there";
    const char* py = std::getenv("SGF_PYTHON");
    std::string cmd = quoted(py && *py ? py : "/usr/bin/python3") + " " + quoted(script.string()) + " " +
        quoted(table.string()) + " " + quoted(png.string());
    if (!plot.title.empty()) cmd += " --title " + quoted(plot.title);
    if (!plot.columns.empty()) cmd += " --columns " + quoted(plot.columns);
    if (plot.logX) cmd += " --logx";
    if (plot.onePanel) cmd += " --one-panel";
    const int rc = std::system((cmd + " 2>&1").c_str());
    return rc == 0 ? "" : "the plotting script failed (needs Python 3 with matplotlib; set SGF_PYTHON): " + cmd;
}

std::string plotTableReport(const std::filesystem::path& table, const std::filesystem::path& png,
                            const TablePlot& plot) {
    const std::string why = plotTable(table, png, plot);
    return why.empty() ? "Wrote " + png.string() : "No PNG: " + why;
}

} // namespace sgf
