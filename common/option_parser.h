// The one command-line parser of `stride`: every command declares its options
// here, and the parser checks every value the same way.
//
//   - a number is the whole text, finite, and inside the option's bounds
//     (an integer option takes whole numbers only); otherwise an InputError
//     naming the option, which app/main.cpp turns into exit status 2;
//   - an unknown option, a missing value, a missing or extra argument: the same;
//   - `--help` (or `-h`) prints the command's synopsis and options to stdout;
//     parse() then returns false and the command returns 0.
//
// Using it in a new command (app/<command>.cpp):
//
//   int myCommand(const std::vector<std::string>& args) {
//       std::string input, out;
//       int steps = 10;
//       double scale = 1;
//       bool quiet = false;
//       stride::OptionParser p("my-command", "do one thing with a run directory");
//       p.positional("RUN_DIR", "the run to read", &input);
//       p.text("-o", "DIR", "where to write", &out, /*required=*/true);
//       p.integer("--steps", "N", "steps to take", 1, 1000, &steps);
//       p.number("--scale", "F", "a factor", stride::Bound{0, 10, true, false, "..."}, &scale);
//       p.flag("--quiet", "print nothing", &quiet);
//       if (!p.parse(args)) return 0;  // --help was printed
//       ...
//   }
//
// Bounds of simulation settings come from simulate/setting_bounds.h, so a
// command-line option and the same key in a YAML file accept the same values.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/bound.h"

namespace stride {

// The most worker threads a command takes (--threads). Each thread builds
// its own model (a Simbody System is not shareable); beyond a few hundred
// the start-up and memory outgrow any machine this runs on.
constexpr int kMaxThreads = 256;

class OptionParser {
public:
    // `command` as typed after `stride` (e.g. "simulate", "model check").
    OptionParser(std::string command, std::string summary);

    // Arguments without a leading '-', in order.
    OptionParser& positional(const std::string& name, const std::string& help, std::string* target,
                             bool required = true);
    // Every argument after the positionals (e.g. "DIR..."), at least one when required.
    OptionParser& rest(const std::string& name, const std::string& help, std::vector<std::string>* target,
                       bool required = true);
    OptionParser& flag(const std::string& name, const std::string& help, bool* target);
    OptionParser& text(const std::string& name, const std::string& value, const std::string& help,
                       std::string* target, bool required = false);
    // A comma-separated list of texts (empty items dropped).
    OptionParser& list(const std::string& name, const std::string& value, const std::string& help,
                       std::vector<std::string>* target);
    // A comma-separated list of numbers, each inside `bound`.
    OptionParser& numbers(const std::string& name, const std::string& value, const std::string& help,
                          const Bound& bound, std::vector<double>* target);
    OptionParser& number(const std::string& name, const std::string& value, const std::string& help,
                         const Bound& bound, double* target);
    OptionParser& integer(const std::string& name, const std::string& value, const std::string& help,
                          std::int64_t lo, std::int64_t hi, std::int64_t* target);
    OptionParser& integer(const std::string& name, const std::string& value, const std::string& help,
                          std::int64_t lo, std::int64_t hi, int* target);
    // A second spelling of an option declared before (e.g. "--output" for "-o").
    OptionParser& alias(const std::string& alias, const std::string& name);
    // Text printed after the options in --help.
    OptionParser& note(const std::string& text);

    // Parse; throws InputError (file "command line", key = the option) on any
    // mistake. Returns false when --help was given (the help is printed).
    bool parse(const std::vector<std::string>& args);
    // Whether an option was given (after parse).
    bool given(const std::string& name) const;

    std::string synopsis() const;  // "stride simulate SOLUTION.yaml -o DIR [--reference REF.csv] ..."
    std::string help() const;      // synopsis, summary, one line per option, notes
    // Every option name (first spellings), for tests.
    std::vector<std::string> optionNames() const;

private:
    struct Option {
        std::string name;
        std::vector<std::string> aliases;
        std::string value;  // empty: a flag
        std::string help;
        bool required = false;
        bool given = false;
        std::function<void(const std::string& option, const std::string& value)> set;
    };
    struct Positional {
        std::string name, help;
        std::string* target;
        bool required;
    };
    Option* find(const std::string& name);
    Option& add(const std::string& name, const std::string& value, const std::string& help);

    std::string command_, summary_;
    std::vector<Option> options_;
    std::vector<Positional> positionals_;
    struct Rest {
        std::string name, help;
        std::vector<std::string>* target = nullptr;
        bool required = false;
    } rest_;
    std::vector<std::string> notes_;
};

}  // namespace stride
