// stride.Stepper: a model stepped forward in time from Python, so that a
// feedback controller can set the excitations between steps (as sconepy's
// model.advance_simulation_to). Each step integrates with the model's
// integrator, caps and fall checks (StepSimulator::simulateFrom).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>

#include "bindings.h"
#include "convert.h"
#include "simulate/run.h"
#include "simulate/step.h"

namespace stride::python {

namespace {

class Stepper {
public:
    Stepper(const Solution& solution, std::unique_ptr<RunnerModel> model, const SimulateOptions& opt)
        : model_(std::move(model)), sim_(*model_, settingsFor(*model_, opt)) {
        status_ = sim_.initialState(solution, state_, reason_);
        for (const auto& c : model_->channelNames()) {
            names_.push_back(c + "_r");
            names_.push_back(c + "_l");
        }
    }

    const RunnerModel& model() const { return *model_; }
    double time() const { return state_.getTime(); }
    std::string status() const { return statusName(status_); }
    const std::string& reason() const { return reason_; }
    const std::vector<std::string>& excitationNames() const { return names_; }

    // Integrates dt seconds; a fall (or any failure) is the returned status,
    // after which the stepper stays where it stopped.
    std::string step(double dt) {
        if (!(dt > 0)) throw py::value_error("step(dt) needs dt > 0");
        if (status_ != StepStatus::Ok) return status();
        StepResult r;
        {
            py::gil_scoped_release release;
            r = sim_.simulateFrom(state_, dt, Detail::Cost);
        }
        state_ = r.finalState;
        status_ = r.status;
        reason_ = r.reason;
        return status();
    }

    // Held excitations by name (MUSCLEGROUP_r / _l), or an array in the order
    // of excitationNames(); None returns to the solution's pattern.
    void setExcitations(py::object values) {
        ControlValues& cv = model_->controls().upd(state_);
        if (values.is_none()) {
            cv.held.clear();
            return;
        }
        std::vector<double> held = cv.held.empty() ? currentExcitations() : cv.held;
        if (py::isinstance<py::dict>(values)) {
            for (const auto& kv : values.cast<py::dict>()) {
                const std::string name = py::str(kv.first);
                const auto it = std::find(names_.begin(), names_.end(), name);
                if (it == names_.end()) throw py::key_error("no excitation '" + name + "' (names: excitation_names)");
                held[it - names_.begin()] = kv.second.cast<double>();
            }
        } else {
            auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
            if (!a || a.ndim() != 1 || a.size() != static_cast<py::ssize_t>(names_.size()))
                throw py::value_error("set_excitations needs " + std::to_string(names_.size()) +
                                      " values (excitation_names) or a dict");
            held.assign(a.data(), a.data() + a.size());
        }
        for (double u : held)
            if (!std::isfinite(u)) throw py::value_error("an excitation is not finite");
        cv.held = held;
    }

    // The excitations now in force, in the order of excitationNames().
    std::vector<double> currentExcitations() const {
        const ControlValues& cv = model_->controls().get(state_);
        if (!cv.held.empty()) return cv.held;
        std::vector<double> out;
        for (int c = 0; c < cv.channels; ++c)
            for (double shift : {0.0, 0.5}) out.push_back(cv.excitation(c, state_.getTime(), shift));
        return out;
    }

    py::dict state() const {
        py::dict d;
        d["time"] = time();
        const auto& q = state_.getQ();
        const auto& u = state_.getU();
        for (const auto& c : model_->coordinates()) {
            d[py::str(c.name)] = q[c.q];
            d[py::str(c.name + ".speed")] = u[c.u];
        }
        const SimTK::State s = realized();
        for (const Muscle* m : model_->muscles()) {
            d[py::str(m->activationStateName())] = m->activation(s);
            d[py::str(m->fiberLengthStateName())] = m->fiberLength(s);
        }
        return d;
    }

    void setState(const py::dict& values) {
        for (const auto& kv : values) {
            std::string name = py::str(kv.first);
            const double v = kv.second.cast<double>();
            bool speed = false;
            if (name.size() > 6 && name.compare(name.size() - 6, 6, ".speed") == 0) {
                speed = true;
                name.resize(name.size() - 6);
            }
            const Coordinate* c = nullptr;
            for (const auto& x : model_->coordinates())
                if (x.name == name) c = &x;
            if (!c) throw py::key_error("no coordinate '" + name + "' (set_state takes coordinates and NAME.speed)");
            if (speed) state_.updU()[c->u] = v;
            else state_.updQ()[c->q] = v;
        }
    }

    py::array_t<double> q() const { return py::array_t<double>(state_.getNQ(), &state_.getQ()[0]); }
    py::array_t<double> u() const { return py::array_t<double>(state_.getNU(), &state_.getU()[0]); }

    py::dict outputs() const {
        const SimTK::State s = realized();
        const Sample x = sim_.sample(s, Detail::Full);
        py::dict d;
        d["time"] = x.t;
        d["com_x"] = x.comX;
        d["com_y"] = x.comY;
        d["com_vx"] = x.comVx;
        d["com_vy"] = x.comVy;
        for (std::size_t f = 0; f < model_->feet().size(); ++f) {
            const std::string side = model_->feet()[f]->side();
            d[py::str("grf_" + side + "_x")] = x.footForce[f][0];
            d[py::str("grf_" + side + "_y")] = x.footForce[f][1];
        }
        for (std::size_t i = 0; i < model_->muscles().size(); ++i) {
            const std::string n = model_->muscles()[i]->name();
            d[py::str(n + ".excitation")] = x.excitation[i];
            d[py::str(n + ".activation")] = x.activation[i];
            d[py::str(n + ".fiber_length")] = x.fiberLength[i];
            d[py::str(n + ".fiber_velocity")] = x.fiberVelocity[i];
            d[py::str(n + ".tendon_force")] = x.tendonForce[i];
            d[py::str(n + ".metabolic_rate")] = x.metabolicRate[i];
        }
        const auto& names = sim_.outputNames();
        for (std::size_t i = 0; i < names.size() && i < x.outputs.size(); ++i) d[py::str(names[i])] = x.outputs[i];
        return d;
    }

private:
    SimTK::State realized() const {
        SimTK::State s = state_;
        model_->system().realize(s, SimTK::Stage::Dynamics);
        return s;
    }

    std::unique_ptr<RunnerModel> model_;
    StepSimulator sim_;
    SimTK::State state_;
    StepStatus status_ = StepStatus::Ok;
    std::string reason_;
    std::vector<std::string> names_;
};

}  // namespace

void bindStepper(py::module_& m) {
    py::class_<Stepper>(m, "Stepper",
                        "Stepper(solution, model=None, integrator=None, accuracy=None, max_step=None):\n"
                        "the model at the solution's initial state, stepped with step(dt). The solution's\n"
                        "excitation pattern drives it until set_excitations() holds values of your own.")
        .def(py::init([](py::object solution, py::object model, py::object integrator, py::object accuracy,
                         py::object maxStep) {
                 const Solution sol = solutionOf(solution);
                 const SimulateOptions opt = simulateOptions(py::none(), py::none(), py::none(), integrator,
                                                             accuracy, maxStep);
                 const Config* tree = model.is_none() ? nullptr : &model.cast<PyModel&>().tree;
                 py::gil_scoped_release release;
                 auto built = tree ? RunnerModel::build(*tree) : RunnerModel::buildFromFile(sol.modelPath);
                 return std::make_unique<Stepper>(sol, std::move(built), opt);
             }),
             py::arg("solution"), py::arg("model") = py::none(), py::arg("integrator") = py::none(),
             py::arg("accuracy") = py::none(), py::arg("max_step") = py::none())
        .def_property_readonly("time", &Stepper::time)
        .def_property_readonly("status", &Stepper::status, "'ok' while it runs, else why it stopped ('fell', ...)")
        .def_property_readonly("reason", &Stepper::reason)
        .def_property_readonly("state", &Stepper::state,
                               "every state variable by name: coordinates (Simbody's, rad or m), NAME.speed, "
                               "muscle activations and fiber lengths")
        .def("set_state", &Stepper::setState, py::arg("values"), "set coordinates (NAME) and speeds (NAME.speed)")
        .def_property_readonly("q", &Stepper::q)
        .def_property_readonly("u", &Stepper::u)
        .def_property_readonly("coordinate_names", [](const Stepper& s) {
            std::vector<std::string> n;
            for (const auto& c : s.model().coordinates()) n.push_back(c.name);
            return n;
        })
        .def_property_readonly("excitation_names", &Stepper::excitationNames,
                               "GROUP_r, GROUP_l for each muscle group: the order of set_excitations' array")
        .def_property_readonly("excitations", &Stepper::currentExcitations, "the excitations now in force")
        .def("set_excitations", &Stepper::setExcitations, py::arg("values"),
             "hold excitations (a dict by name or an array in excitation_names order; the muscles clamp "
             "them to [0, 1]) until changed; None returns to the solution's pattern")
        .def("step", &Stepper::step, py::arg("dt"), "integrate dt seconds; returns the status")
        .def("outputs", &Stepper::outputs,
             "the current values: CoM, GRF per foot [N], muscle quantities (SI) and every element output");
}

}  // namespace stride::python
