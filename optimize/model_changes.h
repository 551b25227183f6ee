// A `model_changes:` list: edits of a model tree that an experiment (or a
// sweep variant) makes before the model is built. docs/model_changes.md
// describes the operations:
//
//   {muscles: all | [NAME, ...], set: {KEY: v, ...}, scale: {KEY: f, ...}}  (set: v may be true/false for a switch)
//   {muscles: all | [NAME, ...], restore: [KEY, ...], from: MODEL_FILE}
//   {path: a.b.c, value: v}          (a number, a switch true/false, or a list/map for a list/map)
//   {path: a.b, append: v}           (v added to the list at the path)
//   {passive_range: {joint: hip | knee, flexion_deg: d, extension_deg: d}}
//   {passive_range: {joint: ankle, plantarflexion_deg: d, dorsiflexion_deg: d}}
//   {transform: NAME, file: TRANSFORMS_FILE}
//
// File names are relative to the file the change is written in. Changes apply
// in list order; every mistake is an InputError at the change's file, line and key.
#pragma once
#include <yaml-cpp/yaml.h>

#include "common/config.h"

namespace stride {

// The model tree of `modelFile` with `changes` applied (a deep copy is changed).
YAML::Node applyModelChanges(const Config& modelFile, const Config& changes);

}  // namespace stride
