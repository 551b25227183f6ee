// `stride export-opensim`: the runner as OpenSim 4.x files.
//   model.osim          bodies (mass properties), a CustomJoint ground_pelvis
//                       (pelvis_tilt, pelvis_tx, pelvis_ty), PinJoints with
//                       their coordinates' ranges, 18 Millard2012 muscles with
//                       path points fitted to the model's L_MT(q), contact
//                       spheres with Hunt-Crossley forces
//   motion.mot          the full stride (the step, then its mirror) in the model's coordinate names
//   grf.mot             ground reaction force, point and torque per foot
//   external_loads.xml  OpenSim's ExternalLoads for grf.mot
//   path_fit.csv        per muscle: the fit's length and moment-arm RMS
// Names follow model/opensim_names.h (gait10dof18musc); see docs/opensim.md.
#pragma once
#include <string>
#include <vector>

#include "opensim_export/path_fit.h"
#include "simulate/run.h"

namespace stride::opensim {

struct MuscleFit {
    std::string muscle;
    PathFit fit;
};

struct ExportResult {
    std::vector<MuscleFit> fits;
    std::vector<std::string> files;  // written, relative to the output folder
};

// Write the files of a simulated run (its model, and its full stride as the
// motion: the step and its mirror image, simulate/stride_motion.h) into `dir`, which
// must exist. `provenance` goes into every header.
ExportResult exportOpenSim(const SimulationRun& run, const std::string& dir, const std::string& provenance);

// The .osim document of a model, its path points fitted over `range` (per q)
// around `base`.
std::string osimDocument(const RunnerModel& model, const std::vector<std::pair<double, double>>& range,
                         const std::vector<double>& base, const std::string& provenance,
                         std::vector<MuscleFit>& fits);

}  // namespace stride::opensim
