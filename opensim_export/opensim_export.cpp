#include "opensim_export/opensim_export.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "common/atomic_file.h"
#include "common/table.h"
#include "model/opensim_names.h"
#include "opensim_export/xml_writer.h"
#include "simulate/stride_motion.h"

namespace stride::opensim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180 / kPi;
constexpr double kSphereRadius = 0.02;  // [m] contact spheres (a point contact has no radius)
constexpr double kWidening = 10 / kDeg; // [rad] path fits span the motion's range +- 10 deg

std::vector<double> vec3(double x, double y, double z) { return {x, y, z}; }

// The number (or numbers) at a muscle group's key, else at muscle_defaults'
// (empty if neither has it). Config objects are built, never assigned: a
// yaml-cpp node's assignment writes through to the document.
std::vector<double> muscleNumbers(const Config& modelFile, const std::string& group, const std::string& key) {
    auto read = [](const Config& c) { return c.isSequence() ? c.asNumbers() : std::vector<double>{c.asNumber()}; };
    if (modelFile.has("muscles"))
        for (std::size_t i = 0; i < modelFile["muscles"].size(); ++i) {
            const Config m = modelFile["muscles"].at(i);
            if (m.isMap() && m.string("name", "") == group && m.has(key)) return read(m[key]);
        }
    if (modelFile.has("muscle_defaults") && modelFile["muscle_defaults"].has(key))
        return read(modelFile["muscle_defaults"][key]);
    return {};
}

void writeBodies(XmlWriter& x, const RunnerModel& model) {
    x.open("BodySet", "bodyset");
    x.open("objects");
    for (const SegmentInfo& seg : model.segments()) {
        const SimTK::MassProperties mp = model.matter().getMobilizedBody(seg.body).getDefaultMassProperties();
        const SimTK::Vec3 com = mp.getMassCenter();
        const SimTK::Inertia central = mp.calcCentralInertia();
        const SimTK::Vec3 m = central.getMoments(), p = central.getProducts();
        x.open("Body", seg.name);
        x.leaf("mass", mp.getMass());
        x.leaf("mass_center", vec3(com[0], com[1], com[2]));
        x.leaf("inertia", std::vector<double>{m[0], m[1], m[2], p[0], p[1], p[2]});
        x.close();
    }
    x.close();
    x.leaf("groups", "");
    x.close();
}

void writeCoordinate(XmlWriter& x, const OpenSimCoordinate& oc, double lo, double hi) {
    x.open("Coordinate", oc.coordinate);
    x.leaf("default_value", std::clamp(0.0, lo, hi));
    x.leaf("default_speed_value", 0.0);
    x.leaf("range", std::vector<double>{lo, hi});
    x.leaf("clamped", "false");
    x.leaf("locked", "false");
    x.close();
}

void writeOffsetFrame(XmlWriter& x, const std::string& name, const std::string& parent, double px, double py) {
    x.open("PhysicalOffsetFrame", name);
    x.leaf("socket_parent", parent);
    x.leaf("translation", vec3(px, py, 0));
    x.leaf("orientation", vec3(0, 0, 0));
    x.close();
}

void writeTransformAxis(XmlWriter& x, const std::string& name, const std::string& coordinate,
                        const std::vector<double>& axis) {
    x.open("TransformAxis", name);
    x.leaf("coordinates", coordinate);
    x.leaf("axis", axis);
    if (coordinate.empty()) {
        x.open("Constant", "function");
        x.leaf("value", 0.0);
        x.close();
    } else {
        x.open("LinearFunction", "function");
        x.leaf("coefficients", std::vector<double>{1, 0});
        x.close();
    }
    x.close();
}

// Joints: ground_pelvis (CustomJoint: rotation about z, then x and y in
// ground, as Simbody's Planar mobilizer) and a PinJoint (about z) per pin.
void writeJoints(XmlWriter& x, const RunnerModel& model, const std::vector<std::pair<double, double>>& range) {
    x.open("JointSet", "jointset");
    x.open("objects");
    const auto& coords = model.coordinates();
    const std::string root = model.segments().front().name;
    x.open("CustomJoint", openSimCoordinate(model, coords[0]).joint);
    x.leaf("socket_parent_frame", "ground_offset");
    x.leaf("socket_child_frame", root + "_offset");
    x.open("coordinates");
    for (int i = 0; i < 3; ++i)
        writeCoordinate(x, openSimCoordinate(model, coords[i]), range[i].first, range[i].second);
    x.close();
    x.open("frames");
    writeOffsetFrame(x, "ground_offset", "/ground", 0, 0);
    writeOffsetFrame(x, root + "_offset", "/bodyset/" + root, 0, 0);
    x.close();
    x.open("SpatialTransform");
    writeTransformAxis(x, "rotation1", openSimCoordinate(model, coords[0]).coordinate, vec3(0, 0, 1));
    writeTransformAxis(x, "rotation2", "", vec3(1, 0, 0));
    writeTransformAxis(x, "rotation3", "", vec3(0, 1, 0));
    writeTransformAxis(x, "translation1", openSimCoordinate(model, coords[1]).coordinate, vec3(1, 0, 0));
    writeTransformAxis(x, "translation2", openSimCoordinate(model, coords[2]).coordinate, vec3(0, 1, 0));
    writeTransformAxis(x, "translation3", "", vec3(0, 0, 1));
    x.close();
    x.close();

    const PlanarChain chain(model);
    for (std::size_t b = 1; b < chain.bodies().size(); ++b) {
        const ChainBody& body = chain.bodies()[b];
        const std::string parent = chain.bodies()[body.parent].name;
        const Coordinate& c = coords[body.q];
        const OpenSimCoordinate oc = openSimCoordinate(model, c);
        x.open("PinJoint", oc.joint);
        x.leaf("socket_parent_frame", parent + "_offset");
        x.leaf("socket_child_frame", body.name + "_offset");
        x.open("coordinates");
        writeCoordinate(x, oc, range[body.q].first, range[body.q].second);
        x.close();
        x.open("frames");
        writeOffsetFrame(x, parent + "_offset", "/bodyset/" + parent, body.locX, body.locY);
        writeOffsetFrame(x, body.name + "_offset", "/bodyset/" + body.name, 0, 0);
        x.close();
        x.close();
    }
    x.close();
    x.leaf("groups", "");
    x.close();
}

void writeMuscle(XmlWriter& x, const RunnerModel& model, const Muscle& m, const PathFit& fit) {
    std::ostringstream note;
    note << "path fitted to the model's L_MT: length RMS " << 1000 * fit.lengthRms << " mm, moment-arm RMS "
         << 1000 * fit.momentArmRms << " mm (over a " << 1000 * fit.lengthRange << " mm length range)";
    x.comment(note.str());
    x.open("Millard2012EquilibriumMuscle", m.name());
    x.leaf("appliesForce", "true");
    x.open("GeometryPath", "path");
    x.open("PathPointSet");
    x.open("objects");
    for (std::size_t i = 0; i < fit.points.size(); ++i) {
        x.open("PathPoint", m.name() + "-P" + std::to_string(i + 1));
        x.leaf("socket_parent_frame", "/bodyset/" + fit.points[i].body);
        x.leaf("location", vec3(fit.points[i].x, fit.points[i].y, 0));
        x.close();
    }
    x.close();
    x.leaf("groups", "");
    x.close();
    x.close();
    x.leaf("max_isometric_force", m.maxIsometricForce());
    x.leaf("optimal_fiber_length", m.optimalFiberLength());
    x.leaf("tendon_slack_length", m.tendonSlackLength());
    x.leaf("pennation_angle_at_optimal", 0.0);
    const Config& file = model.config();
    const auto vmax = muscleNumbers(file, m.group(), "vmax");
    if (vmax.size() == 1) x.leaf("max_contraction_velocity", vmax[0]);
    const auto ft = muscleNumbers(file, m.group(), "ft");
    const double ftPercent = ft.size() == 1 ? 100 * ft[0] : 50;
    for (const char* key : {"tau_act", "tau_deact"}) {  // [ms] c0 + c1 FT%
        const auto c = muscleNumbers(file, m.group(), key);
        if (c.size() == 2)
            x.leaf(std::string(key) == "tau_act" ? "activation_time_constant" : "deactivation_time_constant",
                   (c[0] + c[1] * ftPercent) / 1000);
    }
    x.leaf("ignore_tendon_compliance", "false");
    x.close();
}

// Contact: the FootContact elements' points as spheres resting on their
// station, a floor half-space, one Hunt-Crossley force per foot. The model's
// law F = A d^n exp(-B v) is not Hunt-Crossley's; the stiffness matches it at
// 1 cm penetration.
struct ContactSphereSpec {
    std::string name, body;
    double x = 0, y = 0;
};
struct ContactSpec {
    std::vector<ContactSphereSpec> spheres;
    std::vector<std::string> sides, geometryPerFoot;  // "floor heel mtp toe" per side
    double stiffness = 0, dissipation = 0, friction = 0, transitionVelocity = 0.1;
};

ContactSpec readContact(const Config& modelFile) {
    ContactSpec spec;
    if (!modelFile.has("forces")) return spec;
    const Config forces = modelFile["forces"];
    for (std::size_t i = 0; i < forces.size(); ++i) {
        const Config f = forces.at(i);
        if (!f.isMap() || f.string("type", "") != "FootContact" || !f.has("points")) continue;
        std::vector<std::string> sides = {"r", "l"};
        if (f.has("sides")) {
            sides.clear();
            for (std::size_t k = 0; k < f["sides"].size(); ++k) sides.push_back(f["sides"].at(k).asString());
        }
        for (const std::string& side : sides) {
            std::string names = "floor";
            for (std::size_t k = 0; k < f["points"].size(); ++k) {
                const Config p = f["points"].at(k);
                const auto st = p.numbers("station", 2);
                const std::string body = p.string("body") + "_" + side;
                spec.spheres.push_back({body + "_" + p.string("name"), body, st[0], st[1] + kSphereRadius});
                names += " " + spec.spheres.back().name;
            }
            spec.sides.push_back(side);
            spec.geometryPerFoot.push_back(names);
        }
        const double a = f.number("stiffness", 5e7), n = f.number("exponent", 3), d = 0.01;
        const double k = a * std::pow(d, n) / std::pow(d, 1.5);  // F = k d^1.5 at d
        spec.stiffness = 0.75 * k / std::sqrt(kSphereRadius);    // OpenSim: F = 4/3 E sqrt(R) d^1.5
        spec.dissipation = f.number("damping", 0);
        spec.friction = f.number("friction", 0.8);
        spec.transitionVelocity = f.number("friction_velocity", 0.1);
        break;
    }
    return spec;
}

}  // namespace

std::string osimDocument(const RunnerModel& model, const std::vector<std::pair<double, double>>& range,
                         const std::vector<double>& base, const std::string& provenance,
                         std::vector<MuscleFit>& fits) {
    XmlWriter x;
    x.open("OpenSimDocument", "", "Version=\"40000\"");
    x.comment("stride export-opensim: " + provenance);
    x.open("Model", model.name());
    x.leaf("credits", "stride (planar runner; Miller 2011 reconstruction), exported by stride export-opensim");
    x.leaf("publications", "Miller RH (2011) Optimal Control of Human Running. PhD thesis, UMass Amherst");
    x.leaf("length_units", "meters");
    x.leaf("force_units", "N");
    x.leaf("gravity", vec3(0, -model.gravity(), 0));
    x.open("Ground", "ground");
    x.close();
    writeBodies(x, model);
    writeJoints(x, model, range);

    x.open("ForceSet", "forceset");
    x.open("objects");
    x.comment("not exported: passive joint moments, joint damping, the MTP spring and the arm-swing force "
              "(stride's own elements; OpenSim has no equivalent of their exact laws)");
    const PlanarChain chain(model);
    for (const Muscle* m : model.muscles()) {
        fits.push_back({m->name(), fitMusclePath(model, chain, *m, range, base)});
        writeMuscle(x, model, *m, fits.back().fit);
    }
    const ContactSpec contact = readContact(model.config());
    for (std::size_t i = 0; i < contact.sides.size(); ++i) {
        x.open("HuntCrossleyForce", "contact_foot_" + contact.sides[i]);
        x.open("HuntCrossleyForce_ContactParametersSet", "contact_parameters");
        x.open("objects");
        x.open("HuntCrossleyForce_ContactParameters");
        x.leaf("geometry", contact.geometryPerFoot[i]);
        x.leaf("stiffness", contact.stiffness);
        x.leaf("dissipation", contact.dissipation);
        x.leaf("static_friction", contact.friction);
        x.leaf("dynamic_friction", contact.friction);
        x.leaf("viscous_friction", 0.0);
        x.close();
        x.close();
        x.close();
        x.leaf("transition_velocity", contact.transitionVelocity);
        x.close();
    }
    x.close();
    x.leaf("groups", "");
    x.close();

    x.open("ContactGeometrySet", "contactgeometryset");
    x.open("objects");
    if (!contact.spheres.empty()) {
        x.open("ContactHalfSpace", "floor");
        x.leaf("socket_frame", "/ground");
        x.leaf("location", vec3(0, 0, 0));
        x.leaf("orientation", vec3(0, 0, -kPi / 2));
        x.close();
    }
    for (const ContactSphereSpec& sp : contact.spheres) {
        x.open("ContactSphere", sp.name);
        x.leaf("socket_frame", "/bodyset/" + sp.body);
        x.leaf("location", vec3(sp.x, sp.y, 0));
        x.leaf("orientation", vec3(0, 0, 0));
        x.leaf("radius", kSphereRadius);
        x.close();
    }
    x.close();
    x.leaf("groups", "");
    x.close();
    x.close();  // Model
    x.close();  // OpenSimDocument
    return x.str();
}

ExportResult exportOpenSim(const SimulationRun& run, const std::string& dir, const std::string& provenance) {
    const RunnerModel& model = *run.model;
    const auto& coords = model.coordinates();
    const std::vector<MotionFrame> samples =
        fullStrideMotion(model, *run.simulator, run.step, run.solution.strideDuration);
    if (samples.empty()) throw std::runtime_error("the simulation recorded no samples");
    ExportResult result;

    // Ranges: OpenSim's, widened to the motion's; path fits over the motion's +- 10 deg.
    const std::size_t nq = coords.size();
    std::vector<double> lo(nq, std::numeric_limits<double>::infinity()), hi(nq, -lo[0]), mean(nq, 0.0);
    for (const MotionFrame& s : samples)
        for (std::size_t i = 0; i < nq; ++i) {
            lo[i] = std::min(lo[i], s.q[i]);
            hi[i] = std::max(hi[i], s.q[i]);
            mean[i] += s.q[i] / static_cast<double>(samples.size());
        }
    std::vector<std::pair<double, double>> osimRange(nq), fitRange(nq);
    for (std::size_t i = 0; i < nq; ++i) {
        const OpenSimCoordinate oc = openSimCoordinate(model, coords[i]);
        osimRange[i] = {std::min(oc.rangeMin, lo[i]), std::max(oc.rangeMax, hi[i])};
        fitRange[i] = {lo[i] - kWidening, hi[i] + kWidening};
    }
    writeFileAtomically(dir + "/model.osim", osimDocument(model, fitRange, mean, provenance, result.fits));
    result.files.push_back("model.osim");

    // motion.mot: coordinates in OpenSim's names, angles in degrees.
    Table motion;
    motion.name = "motion";
    motion.in_degrees = true;
    motion.comments.push_back("stride export-opensim: coordinates of model.osim (rotations in deg, "
                              "translations in m; OpenSim's signs: knee_angle negative in flexion, "
                              "ankle_angle dorsiflexion +); simulation status " +
                              std::string(statusName(run.step.status)));
    motion.comments.push_back(provenance);
    motion.columns.push_back("time");
    for (const Coordinate& c : coords) motion.columns.push_back(openSimCoordinate(model, c).coordinate);
    for (const MotionFrame& s : samples) {
        std::vector<double> row = {s.t};
        for (std::size_t i = 0; i < nq; ++i) row.push_back(coords[i].isAngle ? s.q[i] * kDeg : s.q[i]);
        motion.rows.push_back(std::move(row));
    }
    writeSto(motion, dir + "/motion.mot");
    result.files.push_back("motion.mot");

    // grf.mot: per foot the force [N], its point (centre of pressure on the
    // ground, y = 0) [m] and a zero free torque, in ground.
    Table grf;
    grf.name = "grf";
    grf.comments.push_back("stride export-opensim: ground reaction force on each foot [N], its point of "
                           "application (centre of pressure) [m] and torque [N m], in ground; zero point "
                           "where a foot is unloaded");
    grf.comments.push_back(provenance);
    grf.columns.push_back("time");
    const auto& feet = model.feet();
    for (const FootGroundContact* f : feet) {
        const std::string p = "ground_force_" + f->side() + "_";
        for (const char* c : {"vx", "vy", "vz", "px", "py", "pz"}) grf.columns.push_back(p + c);
        for (const char* c : {"x", "y", "z"}) grf.columns.push_back("ground_torque_" + f->side() + "_" + c);
    }
    for (const MotionFrame& s : samples) {
        std::vector<double> row = {s.t};
        for (std::size_t k = 0; k < feet.size(); ++k) {
            const double cop = std::isfinite(s.copX[k]) ? s.copX[k] : 0.0;
            row.insert(row.end(), {s.footForce[k][0], s.footForce[k][1], 0, cop, 0, 0, 0, 0, 0});
        }
        grf.rows.push_back(std::move(row));
    }
    writeSto(grf, dir + "/grf.mot");
    result.files.push_back("grf.mot");

    XmlWriter x;
    x.open("OpenSimDocument", "", "Version=\"40000\"");
    x.open("ExternalLoads", "external_loads");
    x.open("objects");
    const PlanarChain chain(model);
    for (const FootGroundContact* f : feet) {
        // The body the foot's force acts on: the rear foot segment of its side.
        std::string body = "foot_" + f->side();
        if (chain.index(body) < 0) body = chain.bodies().back().name;
        x.open("ExternalForce", "grf_" + f->side());
        x.leaf("applied_to_body", body);
        x.leaf("force_expressed_in_body", "ground");
        x.leaf("point_expressed_in_body", "ground");
        x.leaf("force_identifier", "ground_force_" + f->side() + "_v");
        x.leaf("point_identifier", "ground_force_" + f->side() + "_p");
        x.leaf("torque_identifier", "ground_torque_" + f->side() + "_");
        x.leaf("data_source_name", "grf.mot");
        x.close();
    }
    x.close();
    x.leaf("groups", "");
    x.leaf("datafile", "grf.mot");
    x.close();
    x.close();
    writeFileAtomically(dir + "/external_loads.xml", x.str());
    result.files.push_back("external_loads.xml");

    std::string csv = "# stride export-opensim: RMS of the fitted OpenSim paths against the model's L_MT(q) "
                      "over the motion's range +- 10 deg [mm]\nmuscle,length_rms_mm,moment_arm_rms_mm,length_range_mm\n";
    for (const MuscleFit& f : result.fits) {
        std::ostringstream row;
        row << f.muscle << "," << 1000 * f.fit.lengthRms << "," << 1000 * f.fit.momentArmRms << ","
            << 1000 * f.fit.lengthRange << "\n";
        csv += row.str();
    }
    writeFileAtomically(dir + "/path_fit.csv", csv);
    result.files.push_back("path_fit.csv");
    return result;
}

}  // namespace stride::opensim
