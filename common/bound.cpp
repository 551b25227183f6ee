#include "common/bound.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace stride {

namespace {
std::string shortNumber(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}
}  // namespace

std::string Bound::text() const {
    return std::string(loOpen ? "(" : "[") + shortNumber(lo) + ", " + shortNumber(hi) + (hiOpen ? ")" : "]");
}

std::string Bound::violation(const std::string& found) const {
    std::string s = "must lie in " + text();
    if (reason && *reason) s += " (" + std::string(reason) + ")";
    return s + ", found " + found;
}

bool parseFiniteNumber(const std::string& text, double& v) {
    if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return false;
    char* end = nullptr;
    errno = 0;
    v = std::strtod(text.c_str(), &end);
    return end == text.c_str() + text.size() && errno != ERANGE && std::isfinite(v);
}

}  // namespace stride
