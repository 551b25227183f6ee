// Running the `stride` command from a test: a temporary folder per test, the
// command's exit status, stdout and stderr. (STRIDE_EXE and STRIDE_SOURCE_DIR
// come from test/CMakeLists.txt.)
#pragma once
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace stride::testing {

inline std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

inline void writeText(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

// `text` with the first `from` replaced (a logic error if absent).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto pos = text.find(from);
    if (pos == std::string::npos) throw std::logic_error("text has no '" + from + "'");
    return text.replace(pos, from.size(), to);
}

// 1-based line of the first `needle` in `text`.
inline int lineOf(const std::string& text, const std::string& needle) {
    const auto pos = text.find(needle);
    if (pos == std::string::npos) throw std::logic_error("text has no '" + needle + "'");
    int line = 1;
    for (std::size_t i = 0; i < pos; ++i) line += text[i] == '\n';
    return line;
}

struct CliResult {
    int status = -1;  // exit status; -1 killed by a signal
    std::string out, err;
};

class CliTest : public ::testing::Test {
protected:
    void SetUp() override {
        std::string tmpl = (std::filesystem::temp_directory_path() / "stride_cli_XXXXXX").string();
        ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
        dir_ = tmpl;
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }

    // `stride ARGS` run in the source folder.
    CliResult stride(const std::string& args) const {
        const std::string out = dir_ + "/.stdout", err = dir_ + "/.stderr";
        const std::string cmd = "cd '" + source() + "' && '" + std::string(STRIDE_EXE) + "' " + args + " >'" + out +
                                "' 2>'" + err + "'";
        const int raw = std::system(cmd.c_str());
        CliResult r;
        r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
        r.out = readText(out);
        r.err = readText(err);
        return r;
    }
    static std::string source() { return STRIDE_SOURCE_DIR; }
    std::string write(const std::string& name, const std::string& text) const {
        const std::string path = dir_ + "/" + name;
        writeText(path, text);
        return path;
    }
    // The shipped model with its `simulation:` key `key` set to `value`.
    std::string modelWith(const std::string& key, const std::string& value) const {
        std::string text = readText(source() + "/models/runner2d.yaml");
        const auto sim = text.find("\nsimulation:");
        if (sim == std::string::npos) throw std::logic_error("the model has no simulation block");
        const auto at = text.find("\n  " + key + ":", sim);
        if (at == std::string::npos) throw std::logic_error("the simulation block has no " + key);
        const auto end = text.find('\n', at + 1);
        text.replace(at, end - at, "\n  " + key + ": " + value);
        return write("model_" + key + ".yaml", text);
    }
    // test/data/run_solution.yaml with its model replaced by `modelPath`.
    std::string solutionFor(const std::string& modelPath, const std::string& name = "solution.yaml") const {
        return write(name, replaced(readText(source() + "/test/data/run_solution.yaml"),
                                    "model: ../../models/runner2d.yaml", "model: " + modelPath));
    }

    std::string dir_;
};

}  // namespace stride::testing
