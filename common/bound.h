// A numeric interval with the reason for its ends: the bounds of settings
// (simulate/setting_bounds.h) and of command-line options (common/option_parser.h).
#pragma once
#include <string>

namespace stride {

// An interval for a numeric value, with why its ends are where they are.
// `loOpen`/`hiOpen`: the end itself is excluded.
struct Bound {
    double lo = 0;
    double hi = 0;
    bool loOpen = false;
    bool hiOpen = false;
    const char* reason = "";

    bool contains(double v) const {
        return (loOpen ? v > lo : v >= lo) && (hiOpen ? v < hi : v <= hi);
    }
    // "(0, 1)" or "[1e-14, 0.5]".
    std::string text() const;
    // "must lie in (0, 1) (reason), found 2" (no reason if empty).
    std::string violation(const std::string& found) const;
};

// Parse `text` as a finite number (the whole text). false if it is not one.
bool parseFiniteNumber(const std::string& text, double& v);

}  // namespace stride
