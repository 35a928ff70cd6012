#pragma once
/*---------------------------------------------------------------------------*\
Description
    A number as printf's %.<digits>g writes it: the shortest text that keeps
    `digits` significant digits ("0.3479", "1.2e-05"), for tables and
    result lines people and scripts read.
Usage
    std::cout << "PGA " << formatNumber(pga) << " g\n";     // 10 digits
    table << formatNumber(d, 9);
\*---------------------------------------------------------------------------*/
#include <cstdio>
#include <string>

namespace sgf {

inline std::string formatNumber(double v, int digits = 10) {
    char b[64];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    return b;
}

} // namespace sgf
