#include "model/runner_model.h"

#include <cmath>
#include <set>
#include <stdexcept>

#include "common/plugins.h"

namespace stride {

namespace {

struct SegmentSpec {
    double mass = 0;
    SimTK::Vec3 com{0};
    double izz = 0;
};

SegmentSpec readSegment(const Config& c, bool isRoot) {
    std::vector<std::string> allowed = {"mass", "com", "izz"};
    if (isRoot) allowed.push_back("shoulder");
    c.allowOnly(allowed);
    SegmentSpec s;
    s.mass = c.positive("mass");
    const auto com = c.numbers("com", 2);
    s.com = SimTK::Vec3(com[0], com[1], 0);
    s.izz = c.positive("izz");
    return s;
}

// Rigid body with its central inertia shifted to the body origin (Simbody's convention).
SimTK::Body::Rigid rigidBody(const SegmentSpec& s, const std::vector<double>& factors) {
    const SimTK::Inertia central(SimTK::Vec3(factors[0] * s.izz, factors[1] * s.izz, s.izz));
    return SimTK::Body::Rigid(
        SimTK::MassProperties(s.mass, s.com, central.shiftFromMassCenter(-s.com, s.mass)));
}

void runFactory(const Config& element, const std::string& kind, BuildContext& ctx) {
    if (!element.isMap()) element.fail("a " + kind + " entry must be a map");
    const std::string type = element.string("type");
    const auto* factory = ForceElementRegistry::instance().find(type);
    if (!factory) {
        std::string known;
        for (const auto& t : ForceElementRegistry::instance().types())
            known += (known.empty() ? "" : ", ") + t;
        element["type"].fail("unknown " + kind + " type '" + type + "' (known: " + known + ")");
    }
    (*factory)(element, ctx);
}

// Exception text on one line (Simbody's messages span several).
std::string oneLine(const std::string& text) {
    std::string out;
    for (char ch : text) {
        const bool space = ch == '\n' || ch == '\r' || ch == '\t' || ch == ' ';
        if (space && (out.empty() || out.back() == ' ')) continue;
        out += space ? ' ' : ch;
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
}

}  // namespace

// The checks of the builders catch what they can name by key; whatever values
// still make Simbody or yaml-cpp refuse the model are bad input all the same.
std::unique_ptr<RunnerModel> RunnerModel::build(const Config& root) {
    try {
        return buildUnchecked(root);
    } catch (const SimTK::Exception::Base& e) {
        throw InputError(root.file(), 0, "", "Simbody cannot build this model: " + oneLine(e.what()));
    } catch (const YAML::Exception& e) {
        throw InputError(root.file(), e.mark.line >= 0 ? e.mark.line + 1 : 0, "",
                         "unexpected structure: " + e.msg);
    }
}

std::unique_ptr<RunnerModel> RunnerModel::buildUnchecked(const Config& root) {
    // The built-in element types registered themselves when stride_model was
    // loaded (musclemodel/, contact/, passive/); plugins register theirs now,
    // so a plugin's type of the same name replaces the built-in one (the last
    // registration wins).
    loadEnvironmentPlugins();
    loadPlugins(root);
    std::unique_ptr<RunnerModel> m(new RunnerModel());
    m->config_ = root;
    m->file_ = root.file();
    root.allowOnly({"name", "format_version", "body", "out_of_plane_inertia_factors", "segments",
                    "joints", "forces", "muscle_defaults", "muscles", "energetics", "simulation",
                    "plugins"});
    m->name_ = root.string("name");
    if (root.has("format_version") && root.integer("format_version") != 1)
        root["format_version"].fail("this version of stride reads format_version 1");

    const Config body = root["body"];
    body.allowOnly({"mass", "height", "gravity"});
    m->bodyMass_ = body.positive("mass");
    m->gravity_ = body.positive("gravity");
    if (body.has("height")) body.positive("height");
    const std::vector<double> factors = root.numbers("out_of_plane_inertia_factors", 2);
    for (std::size_t i = 0; i < 2; ++i)
        if (!(factors[i] > 0)) root["out_of_plane_inertia_factors"].at(i).fail("must be positive");
    // The central inertia (f0 Izz, f1 Izz, Izz) of every segment must be one a
    // rigid body can have: each moment at most the sum of the other two.
    if (factors[0] + factors[1] < 1 || factors[0] + 1 < factors[1] || factors[1] + 1 < factors[0])
        root["out_of_plane_inertia_factors"].fail(
            "the moments (f0 Izz, f1 Izz, Izz) break the triangle inequality: need f0 + f1 >= 1 and "
            "|f0 - f1| <= 1");

    m->system_ = std::make_unique<SimTK::MultibodySystem>();
    m->matter_ = std::make_unique<SimTK::SimbodyMatterSubsystem>(*m->system_);
    m->forces_ = std::make_unique<SimTK::GeneralForceSubsystem>(*m->system_);
    SimTK::Force::Gravity(*m->forces_, *m->matter_, -SimTK::YAxis, m->gravity_);

    // Segments and the tree: the root segment is the one no joint has as child.
    const Config segments = root["segments"];
    const Config joints = root["joints"];
    if (!joints.isSequence() || joints.size() == 0) joints.fail("expected a list of joints");
    std::set<std::string> children;
    for (std::size_t j = 0; j < joints.size(); ++j) {
        const Config jc = joints.at(j);
        jc.allowOnly({"name", "parent", "child", "location", "user_name", "user_sign"});
        const std::string child = jc.string("child");
        if (!segments.has(child)) jc["child"].fail("no segment named '" + child + "'");
        const std::string parent = jc.string("parent");
        if (!segments.has(parent)) jc["parent"].fail("no segment named '" + parent + "'");
        if (!children.insert(child).second) jc["child"].fail("segment '" + child + "' has two parents");
    }
    std::string rootName;
    for (const auto& k : segments.keys())
        if (!children.count(k)) {
            if (!rootName.empty())
                segments[k].fail("two root segments ('" + rootName + "' and '" + k +
                                 "'): every segment but the trunk must be a joint's child");
            rootName = k;
        }
    if (rootName.empty()) segments.fail("no root segment (every segment is some joint's child)");

    const SegmentSpec rootSpec = readSegment(segments[rootName], true);
    if (segments[rootName].has("shoulder")) m->shoulder_ = [&] {
            const auto p = segments[rootName].numbers("shoulder", 2);
            return SimTK::Vec3(p[0], p[1], 0);
        }();
    SimTK::MobilizedBody::Planar trunk(m->matter_->updGround(), SimTK::Transform(),
                                       rigidBody(rootSpec, factors), SimTK::Transform());
    m->bodies_[rootName] = trunk;
    m->segments_.push_back({rootName, rootSpec.mass, trunk.getMobilizedBodyIndex()});
    int nq = 0;
    auto addCoordinate = [&](const std::string& name, const std::string& userName,
                             const SimTK::MobilizedBody& mb, int mq, double sign, bool angle) {
        Coordinate c;
        c.name = name;
        c.userName = userName;
        c.body = mb.getMobilizedBodyIndex();
        c.mobilizerQ = mq;
        c.q = SimTK::QIndex(nq);
        c.u = SimTK::UIndex(nq);
        c.userSign = sign;
        c.isAngle = angle;
        m->coordinates_.push_back(c);
        ++nq;
    };
    addCoordinate(rootName + "_rotation", rootName + "_angle", trunk, 0, 1.0, true);
    addCoordinate(rootName + "_x", rootName + "_x", trunk, 1, 1.0, false);
    addCoordinate(rootName + "_y", rootName + "_y", trunk, 2, 1.0, false);

    const std::vector<std::string> sides = {"r", "l"};
    for (const auto& side : sides) {
        for (std::size_t j = 0; j < joints.size(); ++j) {
            const Config jc = joints.at(j);
            const std::string parent = jc.string("parent"), child = jc.string("child");
            const std::string parentName = parent == rootName ? parent : parent + "_" + side;
            auto pit = m->bodies_.find(parentName);
            if (pit == m->bodies_.end())
                jc["parent"].fail("parent '" + parent + "' must be defined by an earlier joint");
            const SegmentSpec spec = readSegment(segments[child], false);
            const auto loc = jc.numbers("location", 2);
            SimTK::MobilizedBody::Pin pin(pit->second, SimTK::Transform(SimTK::Vec3(loc[0], loc[1], 0)),
                                          rigidBody(spec, factors), SimTK::Transform());
            const std::string childName = child + "_" + side;
            m->bodies_[childName] = pin;
            m->segments_.push_back({childName, spec.mass, pin.getMobilizedBodyIndex()});
            const double sign = jc.number("user_sign");
            if (sign != 1.0 && sign != -1.0) jc["user_sign"].fail("must be 1 or -1");
            const std::string jname = jc.string("name");
            addCoordinate(jname + "_" + side, jc.string("user_name", jname) + "_" + side, pin, 0,
                          sign, true);
        }
    }

    // Controls first (every element may read them), then forces, then muscles.
    auto* controls = new ControlsElement(m->forces_->getMySubsystemIndex(), ControlValues{});
    SimTK::Force::Custom(*m->forces_, controls);
    m->controls_ = controls;

    BuildContext ctx(*m->system_, *m->matter_, *m->forces_, *m, *controls);
    ctx.bodyMass = m->bodyMass_;
    ctx.gravity = m->gravity_;
    ctx.bodies = m->bodies_;
    for (const auto& c : m->coordinates_) ctx.coordinates[c.name] = c;

    if (root.has("forces")) {
        const Config forces = root["forces"];
        if (!forces.isSequence()) forces.fail("expected a list of force elements");
        for (std::size_t i = 0; i < forces.size(); ++i) runFactory(forces.at(i), "force element", ctx);
    }
    // Muscles are optional (a torque-driven or purely passive model has none).
    if (root.has("muscle_defaults") && !root["muscle_defaults"].isMap())
        root["muscle_defaults"].fail("expected a map of muscle parameters");
    // Each entry reads its missing keys from the defaults where they are
    // (nothing merged: errors keep the default's own line and key path).
    const Config defaults =
        root.has("muscle_defaults") ? root["muscle_defaults"] : root.derived(YAML::Node(YAML::NodeType::Map), "muscle_defaults");
    if (root.has("muscles")) {
        const Config muscles = root["muscles"];
        if (!muscles.isSequence()) muscles.fail("expected a list of muscles");
        std::set<std::string> muscleNames;
        for (std::size_t i = 0; i < muscles.size(); ++i) {
            const Config entry = muscles.at(i);
            if (!entry.isMap()) entry.fail("a muscle entry must be a map");
            const std::string name = entry.string("name");
            if (!muscleNames.insert(name).second)
                entry["name"].fail("muscle '" + name + "' is defined twice");
            runFactory(Config::withDefaults(entry, defaults), "muscle", ctx);
        }
    }

    ControlValues cv;
    cv.channels = static_cast<int>(m->channels_.size());
    cv.nodes.assign(static_cast<std::size_t>(cv.channels) * ControlValues::kNodes, 0.0);
    controls->setDefaults(cv);

    m->defaultState_ = m->system_->realizeTopology();
    m->system_->realizeModel(m->defaultState_);
    // The q numbering assumed above is Simbody's (mobilized bodies in the order added).
    for (const auto& c : m->coordinates_) {
        const auto& mb = m->matter_->getMobilizedBody(c.body);
        if (mb.getFirstQIndex(m->defaultState_) + c.mobilizerQ != c.q)
            throw std::logic_error("stride: coordinate numbering differs from Simbody's");
    }
    return m;
}

const Coordinate& RunnerModel::coordinate(const std::string& name) const {
    for (const auto& c : coordinates_)
        if (c.name == name) return c;
    throw std::out_of_range("no coordinate named '" + name + "'");
}

const SimTK::MobilizedBody& RunnerModel::body(const std::string& segment) const {
    auto it = bodies_.find(segment);
    if (it == bodies_.end()) throw std::out_of_range("no segment named '" + segment + "'");
    return it->second;
}

const FootGroundContact* RunnerModel::foot(const std::string& side) const {
    for (const auto* f : feet_)
        if (f->side() == side) return f;
    return nullptr;
}

int RunnerModel::channelFor(const std::string& group) {
    for (std::size_t i = 0; i < channels_.size(); ++i)
        if (channels_[i] == group) return static_cast<int>(i);
    channels_.push_back(group);
    return static_cast<int>(channels_.size()) - 1;
}

}  // namespace stride
