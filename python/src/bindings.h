// The pieces of the `stride._core` extension: one function per part binds
// its classes and functions into the module (module.cpp calls them).
#pragma once
#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "common/config.h"
#include "model/runner_model.h"
#include "simulate/run.h"

namespace stride::python {

namespace py = pybind11;

// A model as Python sees it: the model file's tree (after any model changes)
// and the System built from it. Changing the tree rebuilds the System.
struct PyModel {
    std::string path;                   // the model file it was loaded from
    Config tree;                        // the model file after changes
    std::shared_ptr<RunnerModel> built;

    PyModel(const std::string& file, py::object changes);
    // A new model with `changes` (a list of model changes, one change, or a
    // YAML file with a `model_changes:` list) applied; this one is unchanged.
    PyModel changed(py::object changes) const;
    PyModel(std::string p, Config t);
};

// A `model_changes:` list from Python data or from a file that holds one.
Config modelChanges(py::object changes);

// A Solution object, or the solution file a str or os.PathLike names.
Solution solutionOf(py::handle solution);
// The options of `stride simulate` from keyword arguments (None: the model's
// setting); out-of-range values are InputErrors naming the argument.
SimulateOptions simulateOptions(py::object reference, py::object emg, py::object fullStride,
                                py::object integrator, py::object accuracy, py::object maxStep);

void bindErrors(py::module_& m);
void bindModel(py::module_& m);
void bindSimulate(py::module_& m);
void bindStepper(py::module_& m);
void bindOptimize(py::module_& m);
void bindFiles(py::module_& m);
void registerPythonCostTerm();

}  // namespace stride::python
