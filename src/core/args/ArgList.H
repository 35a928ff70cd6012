#pragma once
/*---------------------------------------------------------------------------*\
Description
    Command-line options as OpenFOAM applications take them: -case DIR, -help,
    -noFunctionObjects, -time RANGE, -latestTime, plus options an application
    declares. Unknown options are an error listing the valid ones.
\*---------------------------------------------------------------------------*/
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sgf {

class ArgList {
public:
    struct Option {
        std::string name; ///< without the dash
        std::string arg; ///< argument name ("" for a flag)
        std::string help;
    };
    ArgList(std::string application, std::string description, std::vector<Option> extra = {});
    /// Parse; prints usage and returns false for -help; throws InputError on bad options.
    bool parse(int argc, char** argv);
    bool found(const std::string& opt) const { return values_.count(opt) != 0; }
    std::string get(const std::string& opt, const std::string& deflt = "") const;
    /// The number given to -opt; an InputError naming the option when it is none.
    double getNumber(const std::string& opt) const;
    const std::filesystem::path& caseDir() const { return case_; }
    /// The dictionary an application reads: -dict FILE (as given, else relative to the case) or
    /// <case>/system/<name>; an InputError naming it, with `example`, when it is not there.
    std::filesystem::path dictFile(const std::string& name, const std::string& example) const;
    const std::string& application() const { return app_; }
    std::string usage() const;
    /// OpenFOAM-style banner with the case, host, date and thread count.
    void printBanner() const;

private:
    std::string app_, description_;
    std::vector<Option> options_;
    std::map<std::string, std::string> values_;
    std::filesystem::path case_ = ".";
};

/// Run an application's body, turning errors into OpenFOAM-style fatal messages on stderr and
/// exit code 1 (InputError: "FOAM FATAL IO ERROR" plus `inputErrorNote`, e.g. "Nothing was written.").
int guardedMain(int (*body)(int, char**), int argc, char** argv, const std::string& inputErrorNote = "");

/// Parse "-time" ranges: "0.1", "0:0.5", ":0.5", "0.2:", "0.1,0.3". True when t is selected.
bool timeSelected(const std::string& range, double t);

} // namespace sgf
