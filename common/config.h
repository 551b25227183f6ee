// Typed, checked access to a YAML document. Every accessor that fails throws
// InputError naming the file, the 1-based line and the full key path
// (e.g. "muscles[3].pcsa_cm2"), so a user can find the mistake at once.
#pragma once
#include <yaml-cpp/yaml.h>

#include <functional>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include "common/bound.h"
#include "common/input_error.h"

namespace stride {

class Config {
public:
    Config() = default;
    Config(YAML::Node node, std::shared_ptr<const std::string> file, std::string path);

    // Input files larger than this are refused before they are parsed (a
    // parsed YAML tree takes about 100 times its text; the largest file the
    // project writes, a checkpoint of a long run, is well below 1 MiB).
    static constexpr std::size_t kMaxFileBytes = 16u << 20;  // 16 MiB

    // Parse a file; a syntax error becomes an InputError with the line. One
    // document only; a key given twice in a map is an error (naming both
    // lines), as is a file over kMaxFileBytes.
    static Config loadFile(const std::string& path);
    // Parse text (tests, fuzzing); `name` stands in for the file name.
    static Config loadString(const std::string& text, const std::string& name);

    // `entry` whose missing keys are looked up in `defaults` (e.g. a muscle
    // and the model's muscle_defaults): has(), operator[], keys() and
    // allowOnly() see both; a default's value keeps its own file, line and
    // key path ("muscle_defaults.vmax"), and nothing is copied or merged.
    static Config withDefaults(const Config& entry, const Config& defaults);

    const std::string& file() const { return *file_; }
    const std::string& path() const { return path_; }
    int line() const;  // 1-based line of this node (0 if unknown)
    const YAML::Node& node() const { return node_; }

    bool isMap() const { return node_.IsMap(); }
    bool isSequence() const { return node_.IsSequence(); }
    bool isScalar() const { return node_.IsScalar(); }
    bool has(const std::string& key) const;

    // Required child (error "missing key" if absent).
    Config operator[](const std::string& key) const;
    Config at(std::size_t i) const;  // element of a sequence
    std::size_t size() const;        // elements of a sequence or map
    std::vector<std::string> keys() const;  // keys of a map, in file order

    // Scalars: this node's value.
    double asNumber() const;   // finite number
    long asInt() const;
    bool asBool() const;
    std::string asString() const;
    std::vector<double> asNumbers(std::size_t n = 0) const;  // n = 0: any length

    // Convenience: child values.
    double number(const std::string& key) const { return (*this)[key].asNumber(); }
    double number(const std::string& key, double fallback) const;
    double positive(const std::string& key) const;     // > 0
    double nonNegative(const std::string& key) const;  // >= 0
    double inRange(const std::string& key, double lo, double hi) const;
    // A number inside `b`; the error says the interval and its reason.
    double within(const std::string& key, const Bound& b) const;
    long integer(const std::string& key) const { return (*this)[key].asInt(); }
    long integer(const std::string& key, long fallback) const;
    std::string string(const std::string& key) const { return (*this)[key].asString(); }
    std::string string(const std::string& key, const std::string& fallback) const;
    bool boolean(const std::string& key) const { return (*this)[key].asBool(); }
    bool boolean(const std::string& key, bool fallback) const;
    std::vector<double> numbers(const std::string& key, std::size_t n = 0) const {
        return (*this)[key].asNumbers(n);
    }

    // A node made by the program (e.g. a muscle entry merged with defaults),
    // reported under `path` at its own line or, lacking one, at this node's.
    Config derived(YAML::Node node, const std::string& path) const;

    // Reject keys not in `allowed` (catches typos such as "pcsa_cm" for "pcsa_cm2").
    void allowOnly(const std::vector<std::string>& allowed) const;

    // Throw an InputError at this node.
    [[noreturn]] void fail(const std::string& what) const;
    // Throw an InputError at child `key` of this node (or at this node if absent).
    [[noreturn]] void failAt(const std::string& key, const std::string& what) const;

private:
    YAML::Node node_;
    std::shared_ptr<const std::string> file_ = std::make_shared<const std::string>("<input>");
    std::string path_;
    int line_ = 0;  // remembered because a missing child has no mark
    std::shared_ptr<const Config> defaults_;  // withDefaults(): where missing keys are found
    std::string childPath(const std::string& key) const;
};

}  // namespace stride
