#include "common/plugins.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <mutex>

namespace stride {

namespace fs = std::filesystem;

namespace {

// One lock for the list and the loader: a plugin's static initializers run
// inside dlopen, and RunnerModel::build runs in several threads at once.
std::recursive_mutex& loaderMutex() {
    static std::recursive_mutex m;
    return m;
}

std::vector<std::string>& loadedList() {
    static std::vector<std::string> v;
    return v;
}

bool gEnvironmentLoaded = false;

std::string absolutePath(const fs::path& p) {
    std::error_code ec;
    fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
    if (ec) r = fs::absolute(p, ec);
    return r.lexically_normal().string();
}

// A library, or every *.so of a directory (in name order). Returns the
// loader's message for the first library that fails.
std::string loadEntry(const std::string& path) {
    std::error_code ec;
    if (!fs::is_directory(path, ec)) return loadPluginLibrary(path);
    std::vector<std::string> libraries;
    for (const auto& f : fs::directory_iterator(path, ec))
        if (f.is_regular_file(ec) && f.path().extension() == ".so") libraries.push_back(f.path().string());
    if (ec) return "cannot read the directory '" + path + "': " + ec.message();
    std::sort(libraries.begin(), libraries.end());
    for (const auto& lib : libraries) {
        std::string error = loadPluginLibrary(lib);
        if (!error.empty()) return error;
    }
    return "";
}

}  // namespace

std::string loadPluginLibrary(const std::string& path) {
    std::lock_guard<std::recursive_mutex> lock(loaderMutex());
    const std::string abs = absolutePath(path);
    auto& loaded = loadedList();
    if (std::find(loaded.begin(), loaded.end(), abs) != loaded.end()) return "";
    ::dlerror();  // clear a stale message
    // RTLD_GLOBAL: a plugin may use the symbols of one loaded before it.
    // The handle is never closed (see plugins.h).
    if (!::dlopen(abs.c_str(), RTLD_NOW | RTLD_GLOBAL)) {
        const char* message = ::dlerror();
        return message ? message : "the loader gave no reason";
    }
    loaded.push_back(abs);
    return "";
}

std::string pluginPath(const Config& entry) {
    const std::string name = entry.asString();
    if (name.empty()) entry.fail("expected the path of a plugin library, found an empty string");
    const fs::path p(name);
    if (p.is_absolute()) return absolutePath(p);
    return absolutePath(fs::path(entry.file()).parent_path() / p);
}

void loadPlugins(const Config& file) {
    if (!file.isMap() || !file.has("plugins")) return;
    const Config list = file["plugins"];
    if (!list.isSequence()) list.fail("expected a list of plugin libraries (paths relative to this file)");
    for (std::size_t i = 0; i < list.size(); ++i) {
        const Config entry = list.at(i);
        const std::string error = loadEntry(pluginPath(entry));
        if (!error.empty()) entry.fail("cannot load the plugin: " + error);
    }
}

void loadPluginList(const std::string& list, const std::string& origin) {
    std::size_t index = 0, begin = 0;
    while (begin <= list.size()) {
        const std::size_t end = std::min(list.find(':', begin), list.size());
        const std::string entry = list.substr(begin, end - begin);
        if (!entry.empty()) {
            const std::string error = loadEntry(absolutePath(entry));
            if (!error.empty())
                throw InputError(origin, 0, origin + "[" + std::to_string(index) + "]",
                                 "cannot load the plugin: " + error);
        }
        ++index;
        begin = end + 1;
    }
}

void loadEnvironmentPlugins() {
    std::lock_guard<std::recursive_mutex> lock(loaderMutex());
    if (gEnvironmentLoaded) return;
    if (const char* list = std::getenv(kPluginPathVariable)) loadPluginList(list, kPluginPathVariable);
    gEnvironmentLoaded = true;
}

std::vector<std::string> loadedPlugins() {
    std::lock_guard<std::recursive_mutex> lock(loaderMutex());
    return loadedList();
}

}  // namespace stride
