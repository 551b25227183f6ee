// Checked reading of optimizer options: each returns `fallback` when the key
// is absent and throws InputError (file, line, key) when the value is bad.
#pragma once
#include <string>
#include <vector>

#include "common/config.h"

namespace stride::option {

long integerAtLeast(const Config& c, const std::string& key, long fallback, long minimum);
double positiveNumber(const Config& c, const std::string& key, double fallback);
double nonNegativeNumber(const Config& c, const std::string& key, double fallback);
// lo < value < hi (both open).
double numberBetween(const Config& c, const std::string& key, double fallback, double lo, double hi);
// One number or a list of numbers, each > 0 (or >= 0 with allowZero).
std::vector<double> positiveNumbers(const Config& c, const std::string& key,
                                    std::vector<double> fallback, bool allowZero = false);
// One of `choices`.
std::string choice(const Config& c, const std::string& key, const std::string& fallback,
                   const std::vector<std::string>& choices);
// `name` is one of the model's muscles; else fails at `at` (the node that
// names it), listing them.
void requireMuscle(const Config& at, const std::string& name, const std::vector<std::string>& muscles);
// "a, b, c": the list an error message names.
std::string joined(const std::vector<std::string>& items);

}  // namespace stride::option
