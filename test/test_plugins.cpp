// Plugins (common/plugins.h): a shared library named by a model file's
// `plugins:` list, an experiment file's, or STRIDE_PLUGIN_PATH registers its
// element types when loaded; a library that cannot be loaded is bad input that
// names the file, the line and the key, and `stride` exits with status 2.
// The fixture plugin (plugin_fixture.cpp) registers TestPluginMoment.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "common/plugins.h"
#include "model_fixture.h"
#include "optimize/experiment.h"

namespace fs = std::filesystem;
using namespace stride;
using stride::testing::lineOf;
using stride::testing::modelTextWith;

namespace {

const std::string kPlugin = STRIDE_TEST_PLUGIN;
const std::string kElement = "  - {type: TestPluginMoment, coordinate: knee_r, moment: 3.5}\n";

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

bool hasOutput(const RunnerModel& m, const std::string& name) {
    std::vector<std::string> names;
    for (const auto* o : m.outputs()) o->outputNames(names);
    return std::find(names.begin(), names.end(), name) != names.end();
}

// The generalized force on `u` of every element at the default pose, feet off the ground.
double mobilityForce(const RunnerModel& m, SimTK::UIndex u) {
    SimTK::State s = m.defaultState();
    s.updQ()[m.coordinate("trunk_y").q] = 1.5;
    m.system().realize(s, SimTK::Stage::Dynamics);
    return m.system().getMobilityForces(s, SimTK::Stage::Dynamics)[u];
}

}  // namespace

TEST(Plugins, ModelFilePluginRegistersAnElementThatActsAndReports) {
    const std::string withElement = modelTextWith("forces:\n", "forces:\n" + kElement);
    if (!ForceElementRegistry::instance().find("TestPluginMoment")) {
        // Before the plugin is loaded (ctest runs each test in a process of
        // its own) the type is unknown, reported at its entry.
        try {
            stride::testing::buildText(withElement);
            FAIL() << "built a model with an unloaded element type";
        } catch (const InputError& e) {
            EXPECT_EQ(e.line(), lineOf(withElement, "TestPluginMoment"));
            EXPECT_NE(e.reason().find("unknown force element type 'TestPluginMoment'"), std::string::npos) << e.what();
        }
    }
    auto with = stride::testing::buildText("plugins: [" + kPlugin + "]\n" + withElement);
    auto without = RunnerModel::buildFromFile(stride::testing::defaultModelPath());
    EXPECT_TRUE(hasOutput(*with, "test_plugin.knee_r.moment"));
    const SimTK::UIndex u = with->coordinate("knee_r").u;
    EXPECT_NEAR(mobilityForce(*with, u) - mobilityForce(*without, u), 3.5, 1e-9);
    const auto loaded = loadedPlugins();
    EXPECT_NE(std::find(loaded.begin(), loaded.end(), fs::weakly_canonical(kPlugin).string()), loaded.end());
}

TEST(Plugins, RelativePathsAreRelativeToTheModelFile) {
    const std::string dir = stride::testing::makeTempDir("plugins_rel");
    fs::create_directories(dir + "/lib");
    fs::create_directories(dir + "/models");
    fs::copy_file(kPlugin, dir + "/lib/copy.so");
    const std::string model = dir + "/models/model.yaml";
    writeText(model, "plugins: [../lib/copy.so]\n" + modelTextWith("forces:\n", "forces:\n" + kElement));
    auto m = RunnerModel::buildFromFile(model);  // the working directory is elsewhere
    EXPECT_TRUE(hasOutput(*m, "test_plugin.knee_r.moment"));
    const auto loaded = loadedPlugins();
    EXPECT_NE(std::find(loaded.begin(), loaded.end(), fs::weakly_canonical(dir + "/lib/copy.so").string()),
              loaded.end());
    fs::remove_all(dir);
}

TEST(Plugins, MissingLibraryIsAnInputErrorAtItsEntryWithTheLoadersMessage) {
    const std::string text = "plugins:\n  - no_such_plugin.so\n" + stride::testing::readText(stride::testing::defaultModelPath());
    try {
        stride::testing::buildText(text);
        FAIL() << "built";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "model.yaml");
        EXPECT_EQ(e.line(), 2);
        EXPECT_EQ(e.key(), "plugins[0]");
        EXPECT_NE(e.reason().find("no_such_plugin.so"), std::string::npos) << e.what();
        EXPECT_NE(e.reason().find("cannot open shared object file"), std::string::npos) << e.what();  // dlerror()
    }
}

TEST(Plugins, PluginsMustBeAList) {
    const std::string text = "plugins: lib.so\n" + stride::testing::readText(stride::testing::defaultModelPath());
    try {
        stride::testing::buildText(text);
        FAIL() << "built";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), 1);
        EXPECT_EQ(e.key(), "plugins");
    }
}

TEST(Plugins, PathListLoadsFilesAndDirectoriesAndNamesTheFailingEntry) {
    const std::string dir = stride::testing::makeTempDir("plugins_list");
    fs::copy_file(kPlugin, dir + "/a.so");
    loadPluginList(":" + dir + "::", "STRIDE_PLUGIN_PATH");  // empty entries are skipped
    auto loaded = loadedPlugins();
    EXPECT_NE(std::find(loaded.begin(), loaded.end(), fs::weakly_canonical(dir + "/a.so").string()), loaded.end());
    EXPECT_NE(ForceElementRegistry::instance().find("TestPluginMoment"), nullptr);
    try {
        loadPluginList(dir + "::" + dir + "/none.so", "STRIDE_PLUGIN_PATH");
        FAIL() << "loaded a missing library";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "STRIDE_PLUGIN_PATH");
        EXPECT_EQ(e.key(), "STRIDE_PLUGIN_PATH[2]");
        EXPECT_NE(e.reason().find("none.so"), std::string::npos) << e.what();
    }
    fs::remove_all(dir);
}

TEST(Plugins, ExperimentFilePluginsAreLoadedFirst) {
    const std::string dir = stride::testing::makeTempDir("plugins_exp");
    const std::string path = dir + "/experiment.yaml";
    // Nothing else is read before the plugins (no start, no cost).
    writeText(path, "name: x\nplugins:\n  - " + dir + "/none.so\n");
    try {
        Experiment::loadFile(path);
        FAIL() << "loaded";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), path);
        EXPECT_EQ(e.line(), 3);
        EXPECT_EQ(e.key(), "plugins[0]");
    }
    fs::remove_all(dir);
}

TEST(Plugins, AChangedModelKeepsItsPluginsAsAbsolutePaths) {
    // DIR/model.yaml of `stride optimize` lives elsewhere than the model file.
    const Config model = Config::loadString("plugins: [lib/x.so]\nname: m\n", "/some/where/model.yaml");
    const YAML::Node changed = applyModelChanges(model, Config::loadString("model_changes: []\n", "experiment.yaml")["model_changes"]);
    EXPECT_EQ(changed["plugins"][0].Scalar(), "/some/where/lib/x.so");
}

TEST(Plugins, StrideExitsWithStatus2NamingTheEntry) {
    const std::string dir = stride::testing::makeTempDir("plugins_cli");
    const std::string model = dir + "/model.yaml";
    writeText(model, "plugins: [missing.so]\n" + stride::testing::readText(stride::testing::defaultModelPath()));
    const std::string err = dir + "/err.txt";
    auto run = [&](const std::string& env, const std::string& file) {
        const std::string cmd = env + " '" + std::string(STRIDE_EXE) + "' model check '" + file + "' >/dev/null 2>'" + err + "'";
        const int raw = std::system(cmd.c_str());
        return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    };
    EXPECT_EQ(run("env -u STRIDE_PLUGIN_PATH", model), 2);
    const std::string message = stride::testing::readText(err);
    EXPECT_NE(message.find(model + ":1: key 'plugins[0]': cannot load the plugin"), std::string::npos) << message;
    // STRIDE_PLUGIN_PATH is read by every command that builds a model.
    EXPECT_EQ(run("STRIDE_PLUGIN_PATH='" + dir + "/none.so'", stride::testing::defaultModelPath()), 2);
    EXPECT_NE(stride::testing::readText(err).find("STRIDE_PLUGIN_PATH: key 'STRIDE_PLUGIN_PATH[0]'"),
              std::string::npos) << stride::testing::readText(err);
    fs::remove_all(dir);
}
