// The RUN_DIR|SOLUTION.yaml argument of export-opensim and animate: a run
// folder of `stride optimize` stands for its best.yaml.
#pragma once
#include <string>

// The solution file `input` names; InputError if a folder has no best.yaml.
std::string solutionFileOf(const std::string& input);
