#pragma once
// Numbers in messages: %g style with six significant digits, locale-independent, so that a small
// value keeps its digits (9.908e-06, where std::to_string's fixed six decimals print 0.000010) and
// a range reads 1e-15 rather than 0.000000. Files use full precision instead (io/Json.hpp).
#include <cstdio>
#include <string>

namespace jamscope {

inline std::string numberText(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
}

} // namespace jamscope
