#include "simulate/output_files.h"

#include "common/atomic_file.h"
#include "model/opensim_names.h"

namespace stride {

const char* const kCoordinateSigns =
    "signs: OpenSim's coordinate values (gait10dof18musc names): pelvis_tilt + leaning back, hip_flexion +, "
    "knee_angle NEGATIVE in flexion, ankle_angle dorsiflexion +, mtp_angle extension +";

Table statesTable(const RunnerModel& model, const StepResult& step) {
    Table t;
    t.name = "states";
    t.in_degrees = false;
    t.comments.push_back("stride simulate: coordinates [rad, m], speeds [rad/s, m/s], muscle states "
                         "(activation, fiber length [m]) of model " + model.name());
    t.comments.push_back(kCoordinateSigns);
    t.columns.push_back("time");
    for (const auto& c : model.coordinates()) t.columns.push_back(openSimCoordinate(model, c).valuePath());
    for (const auto& c : model.coordinates()) t.columns.push_back(openSimCoordinate(model, c).speedPath());
    for (const Muscle* m : model.muscles()) {
        t.columns.push_back("/forceset/" + m->name() + "/activation");
        t.columns.push_back("/forceset/" + m->name() + "/fiber_length");
    }
    for (const auto& s : step.fileRows()) {
        std::vector<double> row;
        row.reserve(t.columns.size());
        row.push_back(s.t);
        row.insert(row.end(), s.q.begin(), s.q.end());
        row.insert(row.end(), s.u.begin(), s.u.end());
        for (std::size_t i = 0; i < s.activation.size(); ++i) {
            row.push_back(s.activation[i]);
            row.push_back(s.fiberLength[i]);
        }
        t.rows.push_back(std::move(row));
    }
    return t;
}

Table outputsTable(const RunnerModel& model, const StepSimulator& sim, const StepResult& step) {
    Table t;
    t.name = "outputs";
    t.comments.push_back("stride simulate: force-element outputs (SI units), centre of mass, knee "
                         "contact force of model " + model.name());
    t.comments.push_back("signs: joint moments (<element>.<joint>_moment, .moment) are generalized forces "
                         "along the coordinates of states.sto (hip flexion +, knee extension +, ankle "
                         "dorsiflexion +, MTP extension +); forces x forward, y up; knee contact compressive +");
    t.columns = {"time", "com_x", "com_y", "com_vx", "com_vy"};
    for (const auto& n : sim.outputNames()) t.columns.push_back(n);
    const bool knee = !step.fileRows().empty() && step.fileRows().front().kneeContact.size() == 2;
    if (knee) {
        t.columns.push_back("knee_r.contact_force");
        t.columns.push_back("knee_l.contact_force");
    }
    for (const auto& s : step.fileRows()) {
        std::vector<double> row = {s.t, s.comX, s.comY, s.comVx, s.comVy};
        row.insert(row.end(), s.outputs.begin(), s.outputs.end());
        if (knee) row.insert(row.end(), s.kneeContact.begin(), s.kneeContact.end());
        if (row.size() != t.columns.size()) row.resize(t.columns.size(), 0.0);  // Cost-detail samples
        t.rows.push_back(std::move(row));
    }
    return t;
}

Table strideTableCsv(const StrideTable& stride, const std::string& provenance) {
    Table t;
    t.comments.push_back("one stride, 101 points, 0 % = right heel-strike; reconstructed from one step by symmetry");
    t.comments.push_back("angles [deg] in user convention: hip flexion +, knee flexion +, ankle dorsiflexion +, "
                         "MTP extension +; GRF in body weights (x forward, y up); muscle force in Fo, CC "
                         "velocity in Lo/s (lengthening +)");
    if (!provenance.empty()) t.comments.push_back(provenance);
    t.addColumn("pct_stride", stride.pct);
    for (std::size_t i = 0; i < stride.names.size(); ++i) t.addColumn(stride.names[i], stride.columns[i]);
    return t;
}

void writeSimulationFiles(const std::string& dir, const RunnerModel& model, const StepSimulator& sim,
                          const StepResult& step, const StrideTable& stride, const Measures& m,
                          const std::string& provenance) {
    writeSto(statesTable(model, step), dir + "/states.sto");
    writeSto(outputsTable(model, sim, step), dir + "/outputs.sto");
    writeCsv(strideTableCsv(stride, provenance), dir + "/stride.csv");
    writeFileAtomically(dir + "/summary.yaml", summaryYaml(m));
}

}  // namespace stride
