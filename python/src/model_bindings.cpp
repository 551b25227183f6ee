// stride.Model (bodies, coordinates, muscles and their parameters; model
// changes and rebuilding) and stride.Solution (controls and initial state).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <sstream>

#include "bindings.h"
#include "convert.h"
#include "model/model_summary.h"
#include "optimize/model_changes.h"
#include "simulate/solution.h"
#include "simulate/step.h"

namespace stride::python {

namespace {

struct Body {
    std::string name;
    double mass = 0;
    std::vector<double> com;  // [x, y] in the segment's frame [m]
    py::dict parameters;      // the model file's entry of its segment
};

struct CoordinateInfo {
    std::string name, userName;
    double userSign = 1;
    bool isAngle = true;
    int index = 0;  // in q (and u)
};

struct MuscleInfo {
    std::string name, group, side;
    int channel = 0;
    double pcsa = 0, maxIsometricForce = 0, optimalFiberLength = 0, tendonSlackLength = 0, mass = 0;
    py::dict parameters;  // the model file's entry merged with muscle_defaults
};

// The model file's entry of segment `name` ("thigh_r" -> segments.thigh).
py::dict segmentEntry(const Config& tree, const std::string& name) {
    if (!tree.has("segments")) return {};
    const YAML::Node segs = tree["segments"].node();
    for (const std::string& key : {name, name.size() > 2 ? name.substr(0, name.size() - 2) : name})
        if (segs.IsMap() && segs[key]) return toPython(segs[key]).cast<py::dict>();
    return {};
}

py::dict muscleEntry(const Config& tree, const std::string& group) {
    py::dict merged;
    if (tree.has("muscle_defaults")) merged = toPython(tree["muscle_defaults"].node()).cast<py::dict>();
    if (tree.has("muscles") && tree["muscles"].isSequence())
        for (const auto& entry : tree["muscles"].node())
            if (entry.IsMap() && entry["name"] && entry["name"].Scalar() == group)
                for (const auto& kv : toPython(entry).cast<py::dict>()) merged[kv.first] = kv.second;
    return merged;
}

MuscleInfo muscleInfo(const PyModel& p, const Muscle* x) {
    return {x->name(), x->group(), x->side(), x->channel(), x->pcsa(), x->maxIsometricForce(),
            x->optimalFiberLength(), x->tendonSlackLength(), x->mass(), muscleEntry(p.tree, x->group())};
}

std::string yamlText(const Config& c) {
    YAML::Emitter out;
    out << c.node();
    return out.c_str();
}

py::dict excitationsDict(const Solution& s) {
    py::dict d;
    for (const auto& kv : s.excitations) d[py::str(kv.first)] = py::array_t<double>(kv.second.size(), kv.second.data());
    return d;
}

std::vector<double> nodesOf(const std::string& group, py::handle values) {
    auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
    if (!a || a.ndim() != 1 || a.size() != ControlValues::kNodes)
        throw py::value_error("the excitation of '" + group + "' needs " + std::to_string(ControlValues::kNodes) +
                              " nodes");
    std::vector<double> v(a.data(), a.data() + a.size());
    for (double x : v)
        if (!(x >= 0 && x <= 1)) throw py::value_error("an excitation node of '" + group + "' lies outside [0, 1]");
    return v;
}

}  // namespace

Config modelChanges(py::object changes) {
    if (py::isinstance<py::str>(changes) || py::hasattr(changes, "__fspath__")) {
        const Config file = Config::loadFile(pathOf(changes));
        if (!file.has("model_changes")) file.fail("expected a `model_changes:` list");
        return file["model_changes"];
    }
    py::list list;
    if (py::isinstance<py::dict>(changes)) list.append(changes);
    else list = py::list(changes);
    py::dict doc;
    doc["model_changes"] = list;
    return toConfig(doc, "<model changes>")["model_changes"];
}

PyModel::PyModel(std::string p, Config t) : path(std::move(p)), tree(std::move(t)) {
    py::gil_scoped_release release;
    built = RunnerModel::build(tree);
}

PyModel::PyModel(const std::string& file, py::object changes) : path(file) {
    tree = Config::loadFile(file);
    if (!changes.is_none()) tree = tree.derived(applyModelChanges(tree, modelChanges(changes)), "");
    py::gil_scoped_release release;
    built = RunnerModel::build(tree);
}

PyModel PyModel::changed(py::object changes) const {
    return PyModel(path, tree.derived(applyModelChanges(tree, modelChanges(changes)), ""));
}

void bindModel(py::module_& m) {
    py::class_<Body>(m, "Body", "A rigid segment: name, mass [kg], centre of mass [m] and its file entry.")
        .def_readonly("name", &Body::name)
        .def_readonly("mass", &Body::mass)
        .def_readonly("com", &Body::com)
        .def_readonly("parameters", &Body::parameters)
        .def("__repr__", [](const Body& b) { return "<stride.Body " + b.name + ", " + std::to_string(b.mass) + " kg>"; });

    py::class_<CoordinateInfo>(m, "Coordinate", "A generalized coordinate (Simbody name, reported name and sign).")
        .def_readonly("name", &CoordinateInfo::name)
        .def_readonly("user_name", &CoordinateInfo::userName)
        .def_readonly("user_sign", &CoordinateInfo::userSign)
        .def_readonly("is_angle", &CoordinateInfo::isAngle)
        .def_readonly("index", &CoordinateInfo::index)
        .def("__repr__", [](const CoordinateInfo& c) { return "<stride.Coordinate " + c.name + ">"; });

    py::class_<MuscleInfo>(m, "Muscle",
                           "A muscle as built (SI: pcsa m^2, forces N, lengths m, mass kg) and its merged file entry.")
        .def_readonly("name", &MuscleInfo::name)
        .def_readonly("group", &MuscleInfo::group)
        .def_readonly("side", &MuscleInfo::side)
        .def_readonly("channel", &MuscleInfo::channel)
        .def_readonly("pcsa", &MuscleInfo::pcsa)
        .def_readonly("max_isometric_force", &MuscleInfo::maxIsometricForce)
        .def_readonly("optimal_fiber_length", &MuscleInfo::optimalFiberLength)
        .def_readonly("tendon_slack_length", &MuscleInfo::tendonSlackLength)
        .def_readonly("mass", &MuscleInfo::mass)
        .def_readonly("parameters", &MuscleInfo::parameters)
        .def("__repr__", [](const MuscleInfo& x) {
            return "<stride.Muscle " + x.name + ", Fo " + std::to_string(x.maxIsometricForce) + " N>";
        });

    py::class_<PyModel>(m, "Model",
                        "A model file (with optional model changes) built into a Simbody System.\n\n"
                        "Model(path, changes=None): `changes` is a list of model changes (dicts as in an\n"
                        "experiment's `model_changes:`), one change, or a YAML file with a `model_changes:` list.")
        .def(py::init([](py::object path, py::object changes) { return PyModel(pathOf(path), changes); }),
             py::arg("path"), py::arg("changes") = py::none())
        .def_property_readonly("name", [](const PyModel& p) { return p.built->name(); })
        .def_property_readonly("file", [](const PyModel& p) { return p.path; })
        .def_property_readonly("mass", [](const PyModel& p) { return p.built->bodyMass(); }, "body mass [kg]")
        .def_property_readonly("gravity", [](const PyModel& p) { return p.built->gravity(); })
        .def_property_readonly("weight", [](const PyModel& p) { return p.built->bodyWeight(); }, "[N]")
        .def_property_readonly("groups", [](const PyModel& p) { return p.built->channelNames(); },
                               "muscle groups (excitation channels) in channel order")
        .def_property_readonly("bodies", [](const PyModel& p) {
            std::vector<Body> out;
            for (const auto& s : p.built->segments()) {
                const auto mp = p.built->matter().getMobilizedBody(s.body).getDefaultMassProperties();
                out.push_back({s.name, s.mass, {mp.getMassCenter()[0], mp.getMassCenter()[1]},
                               segmentEntry(p.tree, s.name)});
            }
            return out;
        })
        .def_property_readonly("coordinates", [](const PyModel& p) {
            std::vector<CoordinateInfo> out;
            for (const auto& c : p.built->coordinates())
                out.push_back({c.name, c.userName, c.userSign, c.isAngle, static_cast<int>(c.q)});
            return out;
        })
        .def_property_readonly("muscles", [](const PyModel& p) {
            std::vector<MuscleInfo> out;
            for (const Muscle* x : p.built->muscles()) out.push_back(muscleInfo(p, x));
            return out;
        })
        .def("muscle", [](const PyModel& p, const std::string& name) {
            for (const Muscle* x : p.built->muscles())
                if (x->name() == name) return muscleInfo(p, x);
            throw py::key_error("the model has no muscle '" + name + "'");
        }, py::arg("name"), "one muscle by name, e.g. 'VAS_r'")
        .def_property_readonly("output_names", [](const PyModel& p) {
            return StepSimulator(*p.built, SimulationSettings{}).outputNames();
        }, "names of the elements' outputs (outputs.sto)")
        .def_property_readonly("tree", [](const PyModel& p) { return toPython(p.tree.node()); },
                               "the model file (after changes) as Python data")
        .def_property_readonly("yaml", [](const PyModel& p) { return yamlText(p.tree); })
        .def("summary", [](const PyModel& p) {
            std::ostringstream o;
            printModelSummary(*p.built, o);
            return o.str();
        }, "the text of `stride model check`")
        .def("changed", &PyModel::changed, py::arg("changes"),
             "a new model with these model changes applied (this one is unchanged)")
        .def("apply", [](PyModel& p, py::object changes) { p = p.changed(changes); }, py::arg("changes"),
             "apply model changes and rebuild (unchanged on error)")
        .def("set", [](PyModel& p, const std::string& path, py::object value) {
            py::dict ch;
            ch["path"] = path;
            ch["value"] = value;
            p = p.changed(ch);
        }, py::arg("path"), py::arg("value"), "set one value of the model tree, e.g. set('body.mass', 65), and rebuild")
        .def("set_muscle_parameter", [](PyModel& p, const std::string& muscles, const std::string& key,
                                        py::object value) {
            py::dict set, ch;
            set[py::str(key)] = value;
            ch["muscles"] = muscles == "all" ? py::object(py::str("all")) : py::object(py::make_tuple(muscles));
            ch["set"] = set;
            p = p.changed(ch);
        }, py::arg("muscle"), py::arg("key"), py::arg("value"),
           "set a parameter of one muscle group (or 'all') and rebuild, e.g. ('VAS', 'vmax', 10)")
        .def("__repr__", [](const PyModel& p) {
            return "<stride.Model " + p.built->name() + " from " + p.path + ">";
        });

    py::class_<Solution>(m, "Solution",
                         "A solution: the controls and initial state of one step and the model file they belong to.")
        .def(py::init<>())
        .def_static("load", [](py::object p) { return Solution::loadFile(pathOf(p)); }, py::arg("path"), "read a solution file (best.yaml, ...)")
        .def_static("from_dict", [](py::object d, const std::string& name) { return Solution::load(toConfig(d, name)); },
                    py::arg("data"), py::arg("name") = "<solution>",
                    "a solution from Python data laid out as a solution file")
        .def("to_yaml", &Solution::toYaml)
        .def("save", [](const Solution& s, py::object p) { s.save(pathOf(p)); }, py::arg("path"))
        .def("copy", [](const Solution& s) { return s; })
        .def_readwrite("model_file", &Solution::modelFile)
        .def_readwrite("model_path", &Solution::modelPath, "the model file, resolved")
        .def_readwrite("stride_duration", &Solution::strideDuration, "[s]")
        .def_readwrite("arm_amplitude_bw", &Solution::armAmplitudeBW)
        .def_readwrite("arm_phase", &Solution::armPhase, "[rad]")
        .def_readwrite("mtp_stiffness", &Solution::mtpStiffness, "[N m/rad]")
        .def_readwrite("initial_angles_deg", &Solution::initialAnglesDeg)
        .def_readwrite("initial_speeds_deg_per_s", &Solution::initialSpeedsDegPerS)
        .def_property("trunk_velocity",
                      [](const Solution& s) { return std::vector<double>{s.initialVx, s.initialVy}; },
                      [](Solution& s, const std::vector<double>& v) {
                          if (v.size() != 2) throw py::value_error("trunk_velocity is [vx, vy]");
                          s.initialVx = v[0];
                          s.initialVy = v[1];
                      }, "[vx, vy] of the trunk (hip) at heel-strike [m/s]")
        .def_property_readonly("groups", [](const Solution& s) {
            std::vector<std::string> g;
            for (const auto& kv : s.excitations) g.push_back(kv.first);
            return g;
        }, "muscle groups, in the row order of `nodes`")
        .def_property("excitations", &excitationsDict,
                      [](Solution& s, const py::dict& d) {
                          std::map<std::string, std::vector<double>> ex;
                          for (const auto& kv : d) {
                              const std::string g = py::str(kv.first);
                              ex[g] = nodesOf(g, kv.second);
                          }
                          s.excitations = ex;
                      }, "excitation nodes by muscle group (20 values each, at t_k = k T/20)")
        .def_property("nodes",
                      [](const Solution& s) {
                          std::vector<std::vector<double>> cols;
                          for (int k = 0; k < ControlValues::kNodes; ++k) {
                              std::vector<double> col;
                              for (const auto& kv : s.excitations) col.push_back(kv.second[k]);
                              cols.push_back(col);
                          }
                          return columnsArray(cols);
                      },
                      [](Solution& s, py::array_t<double, py::array::c_style | py::array::forcecast> a) {
                          if (a.ndim() != 2 || a.shape(0) != static_cast<py::ssize_t>(s.excitations.size()) ||
                              a.shape(1) != ControlValues::kNodes)
                              throw py::value_error("nodes is a groups x " + std::to_string(ControlValues::kNodes) +
                                                    " array (rows in the order of `groups`)");
                          py::ssize_t r = 0;
                          for (auto& kv : s.excitations) {
                              py::array_t<double> row(ControlValues::kNodes, a.data() + r++ * ControlValues::kNodes);
                              kv.second = nodesOf(kv.first, row);
                          }
                      }, "excitation nodes as a groups x 20 array (rows in the order of `groups`)")
        .def("__repr__", [](const Solution& s) {
            return "<stride.Solution of " + s.modelFile + ", T " + std::to_string(s.strideDuration) + " s>";
        });
}

}  // namespace stride::python
