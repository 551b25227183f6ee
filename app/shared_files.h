// Where the installed `stride` finds what it ships besides itself (models,
// scripts, reference data): $STRIDE_DATA_DIR, then <prefix>/share/stride next
// to the binary's bin/, then the source tree it was built from.
#pragma once
#include <string>

// The path of `relative` (e.g. "scripts/animate_run.py") in the first of those
// places that has it; empty if none does.
std::string findSharedFile(const std::string& relative);
