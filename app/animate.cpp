// stride animate RUN_DIR|SOLUTION.yaml -o FILE.gif|FILE.mp4 [--fps N]: a stick
// figure of the full stride (the simulated step and its mirror image). The positions of the joints and contact
// points and each foot's GRF at its centre of pressure are computed here (the
// model's own kinematics) and drawn by scripts/animate_run.py (matplotlib;
// Pillow for GIF, ffmpeg for MP4).
#include <spawn.h>
#include <unistd.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>

#include "app/commands.h"

#include "common/option_parser.h"
#include "app/run_input.h"
#include "app/shared_files.h"
#include "common/input_error.h"
#include "common/table.h"
#include "simulate/run.h"
#include "simulate/stride_motion.h"

extern char** environ;

namespace {


bool onPath(const std::string& program) {
    const char* path = std::getenv("PATH");
    if (!path) return false;
    std::string p = path;
    for (std::size_t start = 0; start <= p.size();) {
        const std::size_t end = std::min(p.find(':', start), p.size());
        const std::filesystem::path candidate = std::filesystem::path(p.substr(start, end - start)) / program;
        if (::access(candidate.c_str(), X_OK) == 0) return true;
        start = end + 1;
    }
    return false;
}

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// One row per sample: time, stride phase, the points of the stick figure and
// each foot's GRF [N] and centre of pressure [m].
stride::Table frames(const stride::SimulationRun& run) {
    const stride::RunnerModel& model = *run.model;
    stride::Table t;
    t.columns = {"time", "phase_pct", "shoulder_x", "shoulder_y", "hip_x", "hip_y"};
    const std::vector<std::string> joints = {"knee", "ankle", "mtp"};
    const std::vector<std::string> bodies = {"shank", "foot", "toes"};  // origins: knee, ankle, MTP
    for (const auto* foot : model.feet()) {
        const std::string s = foot->side();
        for (const auto& j : joints) t.columns.insert(t.columns.end(), {j + "_" + s + "_x", j + "_" + s + "_y"});
        for (int i = 0; i < foot->numPoints(); ++i)
            t.columns.insert(t.columns.end(), {"pt_" + foot->pointName(i) + "_" + s + "_x",
                                               "pt_" + foot->pointName(i) + "_" + s + "_y"});
        t.columns.insert(t.columns.end(), {"grf_" + s + "_x", "grf_" + s + "_y", "cop_" + s + "_x"});
    }
    SimTK::State state = model.defaultState();
    const double T = run.solution.strideDuration;
    std::vector<stride::ContactPointMotion> points;
    for (const stride::MotionFrame& sample :
         stride::fullStrideMotion(model, *run.simulator, run.step, run.solution.strideDuration)) {
        for (std::size_t i = 0; i < sample.q.size(); ++i) {
            state.updQ()[static_cast<int>(i)] = sample.q[i];
            state.updU()[static_cast<int>(i)] = sample.u[i];
        }
        model.system().realize(state, SimTK::Stage::Velocity);
        const SimTK::MobilizedBody& trunk = model.body(model.segments().front().name);
        const SimTK::Vec3 sh = trunk.findStationLocationInGround(state, model.shoulderStation());
        const SimTK::Vec3 hip = trunk.getBodyOriginLocation(state);
        std::vector<double> row = {sample.t, 100 * std::fmod(sample.t / T, 1.0), sh[0], sh[1], hip[0], hip[1]};
        for (std::size_t k = 0; k < model.feet().size(); ++k) {
            const auto* foot = model.feet()[k];
            for (const auto& b : bodies) {
                const SimTK::Vec3 p = model.body(b + "_" + foot->side()).getBodyOriginLocation(state);
                row.insert(row.end(), {p[0], p[1]});
            }
            foot->pointMotions(state, points);
            for (int i = 0; i < foot->numPoints(); ++i) {
                const double nan = std::numeric_limits<double>::quiet_NaN();
                const bool has = static_cast<std::size_t>(i) < points.size();
                row.insert(row.end(), {has ? points[i].position[0] : nan, has ? points[i].position[1] : nan});
            }
            const SimTK::Vec2 f = sample.footForce[k];
            const double cop = sample.copX[k];
            row.insert(row.end(), {f[0], f[1], cop});
        }
        t.rows.push_back(std::move(row));
    }
    return t;
}

}  // namespace

int animateCommand(const std::vector<std::string>& args) {
    std::string input, output;
    int fpsValue = 30;
    stride::OptionParser p("animate", "A stick-figure animation of a run's simulated full stride (both legs, the "
                                      "GRF at the centre of pressure, the ground, time and phase).");
    p.positional("RUN_DIR|SOLUTION.yaml", "a run directory (its best.yaml) or a solution file", &input);
    p.text("-o", "FILE.gif|FILE.mp4", "the animation (MP4 needs ffmpeg)", &output, true);
    p.alias("--output", "-o");
    p.integer("--fps", "N", "frames per second", 1, 120, &fpsValue);
    if (!p.parse(args)) return 0;
    const std::string fps = std::to_string(fpsValue);
    if (!endsWith(output, ".gif") && !endsWith(output, ".mp4"))
        throw stride::InputError("", 0, "-o", "the animation must be a .gif or an .mp4 file, found '" + output + "'");
    if (endsWith(output, ".mp4") && !onPath("ffmpeg"))
        throw stride::InputError("", 0, "-o", "an .mp4 needs ffmpeg, which is not installed (apt-get install "
                                               "ffmpeg), or write a .gif");
    const std::string script = findSharedFile("scripts/animate_run.py");
    if (script.empty()) throw std::runtime_error("scripts/animate_run.py is not installed");
    const std::string solutionFile = solutionFileOf(input);
    const stride::Solution solution = stride::Solution::loadFile(solutionFile);

    const stride::SimulationRun run = stride::simulateSolution(solution, stride::SimulateOptions{});
    namespace fs = std::filesystem;
    const fs::path parent = fs::absolute(output).parent_path();
    fs::create_directories(parent);
    const std::string csv = (parent / (fs::path(output).filename().string() + ".frames.csv")).string();
    stride::Table t = frames(run);
    t.comments.push_back("stride animate: " + solutionFile + ", status " + run.measures.status);
    stride::writeCsv(t, csv);

    const std::string title = fs::path(solutionFile).parent_path().filename().string() + ": " +
                              run.measures.status + ", " + std::to_string(run.measures.speed).substr(0, 4) + " m/s";
    // Debian's python3 (with python3-matplotlib) before any other on PATH.
    const std::string python = ::access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
    std::vector<std::string> argv = {python, script, csv, "-o", output, "--fps", fps, "--title", title,
                                     "--weight", std::to_string(run.model->bodyWeight())};
    std::vector<char*> cargv;
    for (auto& s : argv) cargv.push_back(s.data());
    cargv.push_back(nullptr);
    pid_t pid = 0;
    const int err = posix_spawnp(&pid, python.c_str(), nullptr, nullptr, cargv.data(), environ);
    int status = 0;
    if (err == 0) waitpid(pid, &status, 0);
    fs::remove(csv);
    if (err != 0) throw std::runtime_error("could not start python3 for scripts/animate_run.py");
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
    if (code == 2) return 2;
    if (code != 0) throw std::runtime_error("scripts/animate_run.py failed (exit " + std::to_string(code) + ")");
    std::printf("wrote %s (from %zu samples of the stride, status %s)\n", output.c_str(), t.rows.size(),
                run.measures.status.c_str());
    return 0;
}
