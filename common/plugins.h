// Plugins: shared libraries, built outside stride, that add force-element and
// objective types. A plugin registers its `type:` names from static
// initializers (registerForceElement, registerCostTerm), which run when the
// library is loaded; stride's libraries are shared, so the plugin and the
// `stride` command see the same registries.
//
// Where plugins are named (docs/extending.md):
//   - a `plugins:` list in a model or experiment file, each path relative to
//     that file (or absolute);
//   - STRIDE_PLUGIN_PATH, colon-separated, each entry a library or a directory
//     whose *.so files are all loaded (relative to the working directory).
// A library is loaded once per process and never unloaded: the elements of
// every System built afterwards run its code.
#pragma once
#include <string>
#include <vector>

#include "common/config.h"

namespace stride {

// The environment variable of plugin libraries and directories.
inline constexpr const char* kPluginPathVariable = "STRIDE_PLUGIN_PATH";

// Load the libraries of `file`'s `plugins:` list (a list of paths), if it has
// one. A library that cannot be loaded is an InputError at its entry
// (key "plugins[i]") carrying the loader's message.
void loadPlugins(const Config& file);

// The absolute path a `plugins:` entry names (relative to the entry's file).
std::string pluginPath(const Config& entry);

// Load the libraries and directories of a colon-separated list; `origin` names
// where the list came from in error messages (file "origin", key "origin[i]").
void loadPluginList(const std::string& list, const std::string& origin);

// Load STRIDE_PLUGIN_PATH's libraries (the first call does the work; a failed
// call throws and leaves the next call to try again).
void loadEnvironmentPlugins();

// Load one library (an absolute path, or relative to the working directory).
// Returns the loader's message on failure, an empty string on success.
std::string loadPluginLibrary(const std::string& path);

// Absolute paths of the libraries loaded so far, in load order.
std::vector<std::string> loadedPlugins();

}  // namespace stride
