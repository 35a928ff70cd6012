#pragma once
/*---------------------------------------------------------------------------*\
Description
    The numbers of one line of a record or probe file: the tokens between
    spaces, tabs and the given separator characters (',' of a CSV, '(' ')'
    of an OpenFOAM probe file). False at the first token that is not a finite
    number, which is then in `bad` (for the error message's file:line).
Usage
    std::vector<double> nums;  std::string bad;
    if (!lineNumbers(line, ",", nums, bad)) throw InputError(file + ":" + lineNo + ": '" + bad + "' ...");
\*---------------------------------------------------------------------------*/
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace sgf {

inline bool lineNumbers(std::string line, const std::string& separators, std::vector<double>& out, std::string& bad) {
    out.clear();
    for (char& c : line)
        if (separators.find(c) != std::string::npos) c = ' ';
    std::istringstream in(line);
    for (std::string tok; in >> tok;) {
        char* end = nullptr;
        const double v = std::strtod(tok.c_str(), &end);
        if (end == tok.c_str() || *end != '\0' || !std::isfinite(v)) {
            bad = tok;
            return false;
        }
        out.push_back(v);
    }
    return true;
}

} // namespace sgf
