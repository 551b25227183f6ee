// Every per-simulation measure of docs/analysis.md, computed from a simulated step
// and its stride; written as summary.yaml.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "analysis/measures.h"
#include "common/reference_data.h"
#include "simulate/step.h"
#include "simulate/stride.h"

namespace stride {

struct MuscleMeasures {
    double energyJ = 0;              // metabolic energy of one muscle over the stride [J]
    double peakStressNPerCm2 = 0;    // max F_SE / PCSA over the stride
    double peakSecStrain = 0;        // max (L_MT - L_CE - Ls)/Ls
    double zlcc = analysis::kNaN;    // against an EMG envelope, when given
};

struct SegmentPeriodicity {
    std::vector<std::string> segments;
    analysis::Periodicity result;
};

struct Measures {
    std::string status;              // statusName(step.status)
    std::string reason;
    double endTime = 0, targetTime = 0;
    double speed = analysis::kNaN, strideLength = analysis::kNaN, strideFrequency = analysis::kNaN;
    double stanceFraction = analysis::kNaN, flightFraction = analysis::kNaN;
    double toeOffFraction = analysis::kNaN;   // right toe-off, fraction of the stride
    double metabolicPowerWPerKg = analysis::kNaN, costOfTransport = analysis::kNaN;
    double muscleEnergyStepJ = analysis::kNaN;  // all muscles over the step
    double peakVgrfBW = analysis::kNaN, impactPeakBW = analysis::kNaN;
    bool impactPeakDistinct = false;
    double loadingRateBWPerS = analysis::kNaN;
    double kneeFlexionHeelStrikeDeg = analysis::kNaN, kneeFlexionSwingMaxDeg = analysis::kNaN;
    double kneeFlexionStanceMaxDeg = analysis::kNaN;
    double kneeRomStanceDeg = analysis::kNaN, kneeRomSwingDeg = analysis::kNaN;
    double externalWorkJPerMKg = analysis::kNaN, comExcursionM = analysis::kNaN;
    // CoM vertical velocity and height, end of the simulated interval minus its
    // start: zero for a steady gait. The segment periodicity (angles and angular
    // velocities) does not see them.
    double comVyChange = analysis::kNaN, comHeightChange = analysis::kNaN;  // [m/s], [m]
    double peakKneeContactBW = analysis::kNaN;
    SegmentPeriodicity periodicity;
    double passiveMomentIntegral = 0;   // sum over joints of integral M^2 dt over the step [N^2 m^2 s]
    // Optimality criteria over the step (docs/optimization.md).
    double minAct = analysis::kNaN;     // (1/t_f) sum integral a^2 dt
    double minStress = analysis::kNaN;  // (1/t_f) sum integral (F/PCSA)^2 dt [(N/cm^2)^2]
    double minCot = analysis::kNaN;     // E_mus / (m dx) [J/(m kg)]
    double maxSpeed = analysis::kNaN;   // -dx / t_f [m/s]
    double grfImpulseImbalance = analysis::kNaN;  // eps_grf: max(|braking|, propelling) / min - 1
    // The two impulses of the horizontal GRF over the step, both feet [N s]
    // (not in summary.yaml; the constraint GrfImpulse uses their ratio).
    double grfPropellingImpulse = analysis::kNaN, grfBrakingImpulse = analysis::kNaN;
    // Against a reference (present when one is given).
    bool hasReference = false;
    std::map<std::string, analysis::Rmse> rmse;  // hip, knee, ankle, grf_x, grf_y
    double rmseMeanSd = analysis::kNaN;
    std::string referenceFile;
    std::map<std::string, MuscleMeasures> muscles;  // by group
    double simWallTimeS = 0;
    long integratorSteps = 0;
};

struct MeasureOptions {
    const ReferenceData* reference = nullptr;
    const EmgData* emg = nullptr;
    analysis::AnalysisParams params;
};

// `table` is the 101-point stride table of the same step.
Measures computeMeasures(const RunnerModel& model, const StepResult& step, double strideDuration,
                         bool fullStride, const StrideTable& table, const MeasureOptions& options);

// Segment angles (deg, counter-clockwise from the ground x axis) and angular
// velocities (deg/s) of a State, in the order of `names` (trunk, thigh_r, ...).
void segmentAngles(const RunnerModel& model, const SimTK::State& s, std::vector<std::string>& names,
                   std::vector<double>& anglesDeg, std::vector<double>& velocitiesDegPerS);

// summary.yaml text (the top-level keys of the `stride simulate` contract).
std::string summaryYaml(const Measures& m);

}  // namespace stride
