// Subcommands of `stride` that live in their own files. Each takes the
// arguments after its name and returns the exit status; it parses them with
// common/option_parser.h (so `--help` and number checks work alike) and
// throws InputError for bad input (exit 2, app/main.cpp).
#pragma once
#include <string>
#include <vector>

// stride bench [SOLUTION.yaml] ...: speed and accuracy against a baseline (app/bench.cpp).
int benchCommand(const std::vector<std::string>& args);

// stride export-opensim RUN_DIR|SOLUTION.yaml -o DIR  (app/export_opensim.cpp)
int exportOpenSimCommand(const std::vector<std::string>& args);

// stride animate RUN_DIR|SOLUTION.yaml -o FILE.gif|FILE.mp4 [--fps N]  (app/animate.cpp)
int animateCommand(const std::vector<std::string>& args);

// stride compare DIR|SUMMARY.yaml... [--csv]  (app/compare_runs.cpp)
int compareCommand(const std::vector<std::string>& args);
// stride gradient-check EXPERIMENT.yaml [--solution S] [--threads N] [--step H]
// (app/gradient_check.cpp): finite-difference gradients at two steps and forward vs central.
int gradientCheckCommand(const std::vector<std::string>& args);
// stride --version (app/version.cpp).
int versionCommand(const std::vector<std::string>& args);
