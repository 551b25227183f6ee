// The cost term `{type: Python, function: NAME, module: MODULE | file: PATH}`:
// a Python function of the simulated step. It is registered when the Python
// module is imported, so optimize/ does not depend on Python. Each call takes
// the GIL once (the workers simulate without it), hands the function a
// StepView whose arrays are made when first read, and releases it.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>

#include "bindings.h"
#include "convert.h"
#include "optimize/cost_term.h"
#include "simulate/output_files.h"
#include "simulate/solution.h"

namespace stride::python {

namespace {

// What a Python term sees of one candidate; valid during the call only.
class StepView {
public:
    explicit StepView(const CostContext* c) : c_(c) {}
    void close() { c_ = nullptr; }

    const CostContext& ctx() const {
        if (!c_) throw std::runtime_error("a StepView is valid only during the cost function's call");
        return *c_;
    }
    // Per-sample values: rows = samples, columns from `per` values of each sample.
    template <class F>
    py::array_t<double> samples(std::size_t width, F per) const {
        const auto& ss = ctx().step.samples;
        py::array_t<double> a({static_cast<py::ssize_t>(ss.size()), static_cast<py::ssize_t>(width)});
        double* p = a.mutable_data();
        for (const Sample& s : ss) {
            per(s, p);
            p += width;
        }
        return a;
    }
    py::array_t<double> muscleQuantity(std::vector<double> Sample::*field) const {
        const std::size_t n = ctx().model.muscles().size();
        return samples(n, [&](const Sample& s, double* p) { std::copy((s.*field).begin(), (s.*field).end(), p); });
    }

private:
    const CostContext* c_;
};

py::object loadFunction(const Config& c) {
    py::object module;
    if (c.has("file")) {
        const std::string path = resolvePath(c.string("file"), c.file());
        static py::dict* cache = new py::dict();  // one module per file, shared by the workers (never freed)
        if (cache->contains(path)) {
            module = (*cache)[py::str(path)];
        } else {
            try {
                py::module_ util = py::module_::import("importlib.util");
                const std::string name = "stride_cost_" + std::to_string(cache->size());
                py::object spec = util.attr("spec_from_file_location")(name, path);
                if (spec.is_none()) c["file"].fail("cannot load the Python file '" + path + "'");
                module = util.attr("module_from_spec")(spec);
                py::module_::import("sys").attr("modules")[py::str(name)] = module;
                spec.attr("loader").attr("exec_module")(module);
            } catch (py::error_already_set& e) {
                c["file"].fail("cannot load the Python file '" + path + "': " + e.what());
            }
            (*cache)[py::str(path)] = module;
        }
    } else if (c.has("module")) {
        try {
            module = py::module_::import(c.string("module").c_str());
        } catch (py::error_already_set& e) {
            c["module"].fail("cannot import the Python module '" + c.string("module") + "': " + e.what());
        }
    } else {
        c.fail("a Python term needs `module:` (an importable module) or `file:` (a .py file) with `function:`");
    }
    const std::string name = c.string("function");
    if (!py::hasattr(module, name.c_str())) c["function"].fail("the Python module has no function '" + name + "'");
    py::object f = module.attr(name.c_str());
    if (!PyCallable_Check(f.ptr())) c["function"].fail("'" + name + "' is not callable");
    return f;
}

class PythonTerm : public CostTerm {
public:
    explicit PythonTerm(const Config& c) : CostTerm(c, false) {
        c.allowOnly(withCommonKeys({"module", "file", "function", "name"}));
        name_ = c.string("name", c.string("function"));
        py::gil_scoped_acquire gil;
        function_ = new py::object(loadFunction(c));
    }
    ~PythonTerm() override {
        if (!Py_IsInitialized()) return;  // (interpreter gone: the object is left to it)
        py::gil_scoped_acquire gil;
        delete function_;
    }
    std::string name() const override { return name_; }

    double value(const CostContext& c) const override {
        py::gil_scoped_acquire gil;  // once per evaluation: the call and its conversions
        auto view = py::cast(StepView(&c));
        try {
            py::object r = (*function_)(view);
            view.cast<StepView&>().close();
            return r.cast<double>();
        } catch (py::error_already_set& e) {
            view.cast<StepView&>().close();
            throw std::runtime_error("the Python cost term '" + name_ + "' raised " + e.what());
        } catch (py::cast_error&) {
            view.cast<StepView&>().close();
            throw std::runtime_error("the Python cost term '" + name_ + "' must return a number");
        }
    }

private:
    std::string name_;
    py::object* function_ = nullptr;  // deleted under the GIL
};

}  // namespace

void registerPythonCostTerm() {
    registerBuiltinCostTerms();  // (so that a later call does not replace nothing)
    registerCostTerm("Python", [](const Config& c) { return std::make_unique<PythonTerm>(c); });
}

void bindStepView(py::module_& m);

void bindStepView(py::module_& m) {
    py::class_<StepView>(m, "StepView",
                         "What a Python cost term sees of one simulated step (valid during its call).\n"
                         "Per-sample arrays have one row per sample of the step's output grid.")
        .def_property_readonly("status", [](const StepView& v) { return std::string(statusName(v.ctx().step.status)); })
        .def_property_readonly("stride_duration", [](const StepView& v) { return v.ctx().solution.strideDuration; })
        .def_property_readonly("body_mass", [](const StepView& v) { return v.ctx().model.bodyMass(); })
        .def_property_readonly("speed", [](const StepView& v) { return v.ctx().measures.speed; })
        .def_property_readonly("cost_of_transport", [](const StepView& v) { return v.ctx().measures.costOfTransport; })
        .def_property_readonly("time", [](const StepView& v) {
            return v.samples(1, [](const Sample& s, double* p) { p[0] = s.t; }).attr("reshape")(-1);
        })
        .def_property_readonly("coordinate_names", [](const StepView& v) {
            std::vector<std::string> n;
            for (const auto& c : v.ctx().model.coordinates()) n.push_back(c.name);
            return n;
        })
        .def_property_readonly("muscle_names", [](const StepView& v) {
            std::vector<std::string> n;
            for (const Muscle* m : v.ctx().model.muscles()) n.push_back(m->name());
            return n;
        })
        .def_property_readonly("q", [](const StepView& v) {
            const std::size_t n = v.ctx().model.coordinates().size();
            return v.samples(n, [](const Sample& s, double* p) { std::copy(s.q.begin(), s.q.end(), p); });
        }, "coordinates (Simbody's, rad or m), samples x coordinates")
        .def_property_readonly("u", [](const StepView& v) {
            const std::size_t n = v.ctx().model.coordinates().size();
            return v.samples(n, [](const Sample& s, double* p) { std::copy(s.u.begin(), s.u.end(), p); });
        })
        .def_property_readonly("com", [](const StepView& v) {
            return v.samples(4, [](const Sample& s, double* p) {
                p[0] = s.comX; p[1] = s.comY; p[2] = s.comVx; p[3] = s.comVy;
            });
        }, "centre of mass x, y, vx, vy [m, m/s], samples x 4")
        .def_property_readonly("grf", [](const StepView& v) {
            const std::size_t n = v.ctx().model.feet().size();
            return v.samples(2 * n, [](const Sample& s, double* p) {
                for (const auto& f : s.footForce) { *p++ = f[0]; *p++ = f[1]; }
            });
        }, "ground reaction force [N]: Fx, Fy of each foot (model feet order: r, l), samples x 4")
        .def_property_readonly("excitation", [](const StepView& v) { return v.muscleQuantity(&Sample::excitation); })
        .def_property_readonly("activation", [](const StepView& v) { return v.muscleQuantity(&Sample::activation); })
        .def_property_readonly("fiber_length", [](const StepView& v) { return v.muscleQuantity(&Sample::fiberLength); })
        .def_property_readonly("fiber_velocity", [](const StepView& v) { return v.muscleQuantity(&Sample::fiberVelocity); })
        .def_property_readonly("tendon_force", [](const StepView& v) { return v.muscleQuantity(&Sample::tendonForce); })
        .def_property_readonly("metabolic_rate", [](const StepView& v) { return v.muscleQuantity(&Sample::metabolicRate); })
        .def_property_readonly("_stride", [](const StepView& v) { return toPython(strideTableCsv(v.ctx().stride, "")); },
                               "the 101-point stride table as (names, array, name, comments)")
        .def_property_readonly("summary", [](const StepView& v) { return summaryDict(summaryYaml(v.ctx().measures)); },
                               "the measures of summary.yaml as a dict");
}

}  // namespace stride::python
