// The fingerprint of an optimization problem, kept in its checkpoint so that
// --resume continues only the problem the checkpoint was written for.
//
// One hash per part of the problem: the model after every model change, the
// start solution (after start_excitations/_scale), the decision variables
// with their bounds as this run has them (a sweep variant's, a bound-rule
// attempt's), the sweep variant, the reference data's content, and every top-level section of the
// experiment file except those that only say how long or how often (name,
// description, budget, checkpoint) and `sweep:` (its effect is in the model
// and the variables). Sections are hashed generically, as written, so a
// section added later (constraints:, an optimizer chain, verification:) is
// covered without a change here.
//
// In the checkpoint file the fingerprint is the top-level map
//   problem:
//     model: 0123456789abcdef
//     section.cost: ...
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "common/config.h"
#include "optimize/experiment.h"

namespace stride {

using ProblemFingerprint = std::vector<std::pair<std::string, std::string>>;  // part -> 16 hex digits

ProblemFingerprint problemFingerprint(const Experiment& e);

// The `problem:` block appended to a checkpoint's text.
std::string fingerprintYaml(const ProblemFingerprint& f);

// Compares a loaded checkpoint's `problem:` block with `now`. A difference is
// an InputError naming the parts that changed (resume would mix two problems).
// Returns false if the checkpoint has no fingerprint (written before there
// was one): the caller warns and resumes.
bool checkFingerprint(const Config& checkpoint, const ProblemFingerprint& now, const std::string& experimentFile);

}  // namespace stride
