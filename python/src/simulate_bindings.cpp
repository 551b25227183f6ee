// stride.simulate: one step of a solution (file or object), with the tables
// of `stride simulate` as numpy arrays and its summary as a dict.
#include <pybind11/stl.h>

#include <chrono>

#include "bindings.h"
#include "convert.h"
#include "simulate/output_files.h"
#include "simulate/run.h"
#include "simulate/setting_bounds.h"

namespace stride::python {

namespace {

// A finished simulation; the tables are converted when asked for.
struct PySimulation {
    SimulationRun run;
    std::string provenance;
};

}  // namespace

Solution solutionOf(py::handle solution) {
    if (py::isinstance<Solution>(solution)) return solution.cast<Solution>();
    return Solution::loadFile(pathOf(solution));
}

SimulateOptions simulateOptions(py::object reference, py::object emg, py::object fullStride, py::object integrator,
                                py::object accuracy, py::object maxStep) {
    SimulateOptions o;
    if (!reference.is_none()) o.referenceFile = py::str(reference);
    if (!emg.is_none()) o.emgFile = py::str(emg);
    if (!fullStride.is_none()) o.fullStride = fullStride.cast<bool>() ? 1 : 0;
    if (!integrator.is_none()) o.integrator = py::str(integrator);
    // The command line's bounds (simulate/setting_bounds.h): accuracy 1 would
    // abort the interpreter in Simbody's assertion.
    auto bounded = [](py::object value, const char* key) {
        const double v = value.cast<double>();
        const Bound& b = settingBound(key);
        if (!b.contains(v)) throw InputError("", 0, key, b.violation(formatNumber(v)));
        return v;
    };
    if (!accuracy.is_none()) o.accuracy = bounded(accuracy, "accuracy");
    if (!maxStep.is_none()) o.maxStep = bounded(maxStep, "max_step");
    return o;
}

void bindSimulate(py::module_& m) {
    py::class_<PySimulation>(m, "SimulationRun")
        .def_property_readonly("status", [](const PySimulation& s) { return s.run.measures.status; })
        .def_property_readonly("reason", [](const PySimulation& s) { return s.run.measures.reason; })
        .def_property_readonly("end_time", [](const PySimulation& s) { return s.run.step.endTime; })
        .def_property_readonly("target_time", [](const PySimulation& s) { return s.run.step.targetTime; })
        .def_property_readonly("solution", [](const PySimulation& s) { return s.run.solution; })
        .def("summary_yaml", [](const PySimulation& s) { return summaryYaml(s.run.measures); })
        .def("summary", [](const PySimulation& s) { return summaryDict(summaryYaml(s.run.measures)); })
        .def("states", [](const PySimulation& s) { return toPython(statesTable(*s.run.model, s.run.step)); })
        .def("outputs", [](const PySimulation& s) {
            return toPython(outputsTable(*s.run.model, *s.run.simulator, s.run.step));
        })
        .def("stride", [](const PySimulation& s) { return toPython(strideTableCsv(s.run.stride, s.provenance)); })
        .def("write", [](const PySimulation& s, py::object path) {
            const std::string dir = pathOf(path);
            py::gil_scoped_release release;
            prepareOutputDirectory(dir);
            writeSimulationFiles(dir, *s.run.model, *s.run.simulator, s.run.step, s.run.stride, s.run.measures,
                                 s.provenance);
        }, py::arg("dir"));

    m.def("simulate", [](py::object solution, py::object model, py::object reference, py::object emg,
                         py::object fullStride, py::object integrator, py::object accuracy, py::object maxStep) {
        const Solution sol = solutionOf(solution);
        const SimulateOptions opt = simulateOptions(reference, emg, fullStride, integrator, accuracy, maxStep);
        auto out = std::make_unique<PySimulation>();
        out->provenance = py::isinstance<Solution>(solution) ? "solution: (Python object)"
                                                            : "solution: " + pathOf(solution);
        const Config* tree = model.is_none() ? nullptr : &model.cast<PyModel&>().tree;
        py::gil_scoped_release release;
        out->run = tree ? simulateSolution(sol, RunnerModel::build(*tree), opt) : simulateSolution(sol, opt);
        return out;
    }, py::arg("solution"), py::arg("model") = py::none(), py::arg("reference") = py::none(),
       py::arg("emg") = py::none(), py::arg("full_stride") = py::none(), py::arg("integrator") = py::none(),
       py::arg("accuracy") = py::none(), py::arg("max_step") = py::none());

    // The C++ work of `stride simulate` (read the solution, simulate, make the
    // four tables' contents) without writing files, `repeat` times: seconds of
    // each. The benchmark compares the Python path against it in one process.
    m.def("_bench_cpp_simulate", [](const std::string& path, int repeat) {
        py::gil_scoped_release release;
        std::vector<double> seconds;
        for (int i = 0; i < repeat; ++i) {
            const auto t0 = std::chrono::steady_clock::now();
            const Solution sol = Solution::loadFile(path);
            SimulationRun run = simulateSolution(sol, SimulateOptions{});
            const Table states = statesTable(*run.model, run.step);
            const Table outputs = outputsTable(*run.model, *run.simulator, run.step);
            const Table stride = strideTableCsv(run.stride, "solution: " + path);
            const std::string summary = summaryYaml(run.measures);
            const auto t1 = std::chrono::steady_clock::now();
            if (states.rows.empty() || outputs.rows.empty() || stride.rows.empty() || summary.empty())
                throw std::runtime_error("empty tables");
            seconds.push_back(std::chrono::duration<double>(t1 - t0).count());
        }
        return seconds;
    }, py::arg("path"), py::arg("repeat") = 1);
}

}  // namespace stride::python
