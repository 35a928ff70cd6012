#pragma once
/*---------------------------------------------------------------------------*\
Description
    A PNG of a table a utility wrote (the first column against the others, one
    panel each, or all in one), drawn by the project's plotting script
    etc/python/plotTable.py with matplotlib: Python is
    $SGF_PYTHON, else /usr/bin/python3; the script is found from
    $SGF_PROJECT_DIR, else from the executable's place in
    platforms/<platform>/bin. Plotting is a convenience: when it cannot be
    done the reason is returned and the utility's results stand.
    The table's columns are named by its last '#' line before the data,
    names separated by two or more spaces ("# time [s]  velocity [m/s]").
Usage
    TablePlot plot;  plot.title = "Kobe H1";  plot.logX = true;  plot.onePanel = true;
    const std::string why = plotTable("postProcessing/x.dat", "postProcessing/x.png", plot);
    if (!why.empty()) std::cout << "No PNG: " << why << '\n';
\*---------------------------------------------------------------------------*/
#include <filesystem>
#include <string>

namespace sgf {

struct TablePlot {
    std::string title;
    std::string columns; ///< which to plot, "2,3" (1-based, after the first); "" all
    bool logX = false, onePanel = false;
};

/// Draw `table` into `png`; "" on success, else why not.
std::string plotTable(const std::filesystem::path& table, const std::filesystem::path& png, const TablePlot& plot);

/// The line a utility prints after plotTable: "Wrote <png>" or "No PNG: <why>".
std::string plotTableReport(const std::filesystem::path& table, const std::filesystem::path& png,
                            const TablePlot& plot);

} // namespace sgf
