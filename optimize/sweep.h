// Sweeps: one experiment file, several optimizations. The `sweep:` block of an
// experiment lists variants; each is the experiment with more model changes
// (applied after the experiment's own `model_changes`) and is written to
// DIR/<variant name>/. Study 2 changes one muscle property for all muscles at
// a time, so a list entry may also stand for one variant per value:
//
//   sweep:
//     - {parameter: vmax, set: [4, 6, 8, 10, 12, 14]}       # vmax_4, vmax_6, ...
//     - {parameter: specific_tension, scale: [0.7, 0.85]}   # specific_tension_x0.7, ...
//     - name: aR_0.3                                         # any changes, by name
//       model_changes:
//         - {muscles: all, set: {a_rel_base: 0.3, a_rel_ft: 0}}
//     - name: torque_driven                                  # its own start solution
//       start: torque_start.yaml
//       model_changes: [...]
//     - name: vmax_4_low                                     # its own bounds
//       model_changes: [{muscles: all, set: {vmax: 4}}]
//       variables: {trunk_velocity: {x: [2.0, 7.0], y: [-0.8, 0.0]}}
//
// A named variant's `variables:` entries replace the experiment's entries of
// the same key (a whole entry: `trunk_velocity` above gives both x and y);
// the other entries stay the experiment's. A slower model may need a lower
// speed bound than the nominal one, and that is the experiment's only change.
//
// A `parameter` entry takes `muscles:` (a list of names, default all) and
// `name:` (the prefix of its variants' names, default the parameter).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "common/config.h"

namespace stride {

struct SweepVariant {
    std::string name;     // its directory under DIR: letters, digits, '.', '_', '-', '+'
    // What it changes, for the printed plan: "set pcsa = 0.5 on all muscles
    // (absolute: ...)" or "scale pcsa x 0.5 on SOL (relative: ...)".
    std::string description;
    Config modelChanges;  // a list in the format of `model_changes:`
    // A named variant's own `start:` (a solution file, relative to the
    // experiment file), e.g. for a model with other excitation channels.
    bool hasStart = false;
    Config start;
    // Its own `variables:` entries (a map), each replacing the experiment's.
    bool hasVariables = false;
    Config variables;
};

// The variants of an experiment's `sweep:` block, in file order; empty when
// the experiment has no sweep. Errors (bad or repeated names, bad entries)
// name the file, line and key.
std::vector<SweepVariant> readSweep(const Config& experiment);

// How the ranks of an MPI job are shared out between the optimizations of a
// sweep. One optimization keeps at most `batchSize` candidates busy, so ranks
// beyond ceil(batchSize / threadsPerRank) would idle: when there are that many
// more, the ranks form groups, each running its share of the optimizations.
struct RankGroups {
    int groups = 1;
    std::vector<int> groupOfRank;  // one entry per rank; ranks of a group are consecutive
    // The group that runs optimization i is i % groups.
};
RankGroups planRankGroups(int ranks, int threadsPerRank, std::size_t batchSize, std::size_t optimizations);

}  // namespace stride
