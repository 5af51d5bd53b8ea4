#pragma once
/// @file
/// printf-style formatting of one number into a std::string (messages and summary lines).

#include <cstdio>
#include <string>

namespace bogie {

/// formatNumber("%.2f", 1.234) == "1.23". The format must take one double.
inline std::string formatNumber(const char* format, double value) {
    char b[64];
    std::snprintf(b, sizeof b, format, value);
    return b;
}

}  // namespace bogie
