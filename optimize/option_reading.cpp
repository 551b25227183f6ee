#include "optimize/option_reading.h"

#include <algorithm>
#include <sstream>

#include "optimize/checkpoint_io.h"

namespace stride::option {

std::string joined(const std::vector<std::string>& items) {
    std::string out;
    for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
    return out;
}

long integerAtLeast(const Config& c, const std::string& key, long fallback, long minimum) {
    if (!c.has(key)) return fallback;
    const long v = c.integer(key);
    if (v < minimum) c[key].fail("must be an integer >= " + std::to_string(minimum) +
                                 ", found " + std::to_string(v));
    return v;
}

double positiveNumber(const Config& c, const std::string& key, double fallback) {
    return c.has(key) ? c.positive(key) : fallback;
}

double nonNegativeNumber(const Config& c, const std::string& key, double fallback) {
    return c.has(key) ? c.nonNegative(key) : fallback;
}

double numberBetween(const Config& c, const std::string& key, double fallback, double lo,
                     double hi) {
    if (!c.has(key)) return fallback;
    const double v = c.number(key);
    if (!(v > lo && v < hi))
        c[key].fail("must lie strictly between " + formatDouble(lo) + " and " + formatDouble(hi) +
                    ", found " + formatDouble(v));
    return v;
}

std::vector<double> positiveNumbers(const Config& c, const std::string& key,
                                    std::vector<double> fallback, bool allowZero) {
    if (!c.has(key)) return fallback;
    const Config node = c[key];
    std::vector<double> v = node.isSequence() ? node.asNumbers() : std::vector<double>{node.asNumber()};
    if (v.empty()) node.fail("expected a number or a non-empty list of numbers");
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (v[i] < 0 || (!allowZero && v[i] == 0)) {
            const Config bad = node.isSequence() ? node.at(i) : node;
            bad.fail(allowZero ? "must not be negative" : "must be positive");
        }
    }
    return v;
}

std::string choice(const Config& c, const std::string& key, const std::string& fallback,
                   const std::vector<std::string>& choices) {
    if (!c.has(key)) return fallback;
    const std::string v = c.string(key);
    if (std::find(choices.begin(), choices.end(), v) != choices.end()) return v;
    c[key].fail("must be one of " + joined(choices) + ", found '" + v + "'");
}

void requireMuscle(const Config& at, const std::string& name, const std::vector<std::string>& muscles) {
    if (std::find(muscles.begin(), muscles.end(), name) != muscles.end()) return;
    at.fail("the model has no muscle '" + name + "' (muscles: " + joined(muscles) + ")");
}

}  // namespace stride::option
