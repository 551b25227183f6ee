// Subcommands of `stride` that live in their own files. Each takes the
// arguments after its name and returns the exit status; it parses them with
// common/option_parser.h (so `--help` and number checks work alike) and
// throws InputError for bad input (exit 2, app/main.cpp).
#pragma once
#include <string>
#include <vector>

// stride bench [SOLUTION.yaml] ...: speed and accuracy against a baseline (app/bench.cpp).
int benchCommand(const std::vector<std::string>& args);
// stride --version (app/version.cpp).
int versionCommand(const std::vector<std::string>& args);
