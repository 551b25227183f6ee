// The one-step problem of an experiment transcribed by trapezoidal direct
// collocation (docs/collocation.md): the Simbody state at N + 1 mesh points
// over the step (right heel-strike to left heel-strike) and the solution
// file's controls (20 excitation nodes per muscle group, arm swing, MTP
// stiffness, stride duration) are the variables; the dynamics at the mesh
// points come from the model's own System (set state, realize, read the
// derivatives), one System per thread. Jacobians by finite differences
// over each mesh point's own variables, with the excitation nodes through the
// muscles' activation law, evaluated in parallel over the mesh.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "optimize/experiment.h"
#include "simulate/solution.h"

namespace stride {

class RunnerModel;

struct TranscriptionOptions {
    int intervals = 50;          // N mesh intervals over the step
    int threads = 1;             // Systems evaluating the mesh in parallel
    bool centralDifferences = false;
    double relativeStep = 1e-6;  // finite-difference step, times the variable's scale
    // Margins inside the penalties' tolerances, for the forward replay's
    // drift from the mesh trajectory: the periodicity bands shrink by these,
    // the speed floor rises (and the ceiling falls) by speedMargin.
    double angleMarginDeg = 0, velocityMarginDegPerS = 0, speedMargin = 0;
};

// One sparse entry of the constraint Jacobian (row, column).
struct JacobianEntry {
    int row, col;
};

class Transcription {
public:
    // Throws InputError for an experiment collocation cannot represent
    // (a cost term or decision variable it has no constraint or variable for).
    Transcription(const Experiment& e, const TranscriptionOptions& o);
    ~Transcription();

    int numVariables() const { return nx_; }
    int numConstraints() const { return ng_; }
    int intervals() const { return N_; }
    int stateSize() const { return ny_; }
    const std::vector<JacobianEntry>& jacobianStructure() const { return jac_; }

    // Bounds and scales (a typical magnitude per variable and per constraint).
    const std::vector<double>& lowerBounds() const { return xl_; }
    const std::vector<double>& upperBounds() const { return xu_; }
    const std::vector<double>& constraintLower() const { return gl_; }
    const std::vector<double>& constraintUpper() const { return gu_; }
    const std::vector<double>& variableScales() const { return xs_; }
    const std::vector<double>& constraintScales() const { return gs_; }
    double objectiveScale() const { return fs_; }
    // Name of constraint row i (for reports): "defect 12 knee_r.u", "periodicity angle shank_r", ...
    std::string constraintName(int i) const;

    // The variables of a solution: its forward simulation sampled at the mesh
    // points (RK-Merson, accuracy 1e-6) and its controls. Sets the scales.
    std::vector<double> guessFrom(const Solution& s);
    // The same, with the states at the mesh points taken from `states`
    // ((N + 1) x stateSize(), a previous run's collocation.sto) instead of
    // the forward simulation: a warm restart on the same mesh.
    std::vector<double> guessFrom(const Solution& s, const std::vector<std::vector<double>>& states);

    // Values at x (each evaluates the mesh once for a new x).
    double objective(const std::vector<double>& x);
    void objectiveGradient(const std::vector<double>& x, std::vector<double>& grad);
    void constraints(const std::vector<double>& x, std::vector<double>& g);
    void jacobianValues(const std::vector<double>& x, std::vector<double>& values);  // jacobianStructure() order

    // The solution file of x (model path of the experiment).
    Solution solutionOf(const std::vector<double>& x) const;
    // The criterion terms by their measure name ("min_act", ...) at x.
    std::vector<std::pair<std::string, double>> criteria(const std::vector<double>& x);
    // Time and state at mesh point k of x.
    double meshTime(const std::vector<double>& x, int k) const;
    std::vector<double> meshState(const std::vector<double>& x, int k) const;
    // The state derivatives at mesh point k of x (the model's, realized there).
    std::vector<double> meshDerivatives(const std::vector<double>& x, int k);
    const RunnerModel& model() const;
    // The largest |defect| / state scale over the mesh at x, and its state name.
    double maxScaledDefect(const std::vector<double>& x, std::string* where);
    // Realizations and seconds spent in dynamics and Jacobians so far.
    long realizations() const;
    double jacobianSeconds() const { return jacobianSeconds_; }
    double valueSeconds() const { return valueSeconds_; }
    std::string stateName(int i) const;

private:
    struct Worker;
    struct Term {
        std::string type, measure;
        double factor = 1;  // weight / scale
    };
    void layout(const Experiment& e);
    void buildStructure();
    void evaluateMesh(const std::vector<double>& x, bool withJacobian);
    void evaluateBoundary(const std::vector<double>& x, bool withJacobian);
    void setControls(Worker& w, const double* p) const;
    void pointFunction(Worker& w, const double* y, const double* p, int k, double* out) const;
    void boundaryFunction(Worker& w, const double* y0, const double* yN, double* out) const;
    int pIndex(int j) const { return (N_ + 1) * ny_ + j; }

    const Experiment& e_;
    TranscriptionOptions o_;
    std::vector<std::unique_ptr<Worker>> workers_;
    int N_ = 0, nq_ = 0, nu_ = 0, nz_ = 0, ny_ = 0, nx_ = 0, ng_ = 0;
    int channels_ = 0, nNodes_ = 0, np_ = 0;
    int pAmp_ = 0, pPhase_ = 0, pMtp_ = 0, pT_ = 0;  // parameter indices (offsets into p)
    int nOut_ = 3;  // point outputs after ydot: Fx total, sum passive^2, sum stress^2
    int nF_ = 0;    // ny + nOut
    std::vector<int> actIndex_, lceIndex_, muscleChannel_;   // per muscle: Y indices, channel
    std::vector<double> muscleShift_, musclePcsaCm2_;
    std::vector<int> mirrorMuscle_;  // muscle index of the other side's same group
    std::vector<int> mirrorSegment_;
    std::vector<std::string> segmentNames_;
    int ty_ = 2;
    // point-block structure: mask[row * (ny + 4) + col], cols: y then amp, phase, mtp, T
    std::vector<char> mask_;
    int pointCols_ = 0;
    // boundary rows
    int nB_ = 0;
    int bFoot_ = 0, bIso_ = 0, bAngle_ = 0, bVel_ = 0, bVy_ = 0, bAct_ = 0, bDx_ = 0;
    // constraint rows
    int gDefect_ = 0, gFoot_ = 0, gIso_ = 0, gAngle_ = 0, gVel_ = 0, gVy_ = 0, gAct_ = 0, gSpeed_ = -1,
        gSpeedMax_ = -1, gImpulse_ = -1;
    double speedMin_ = 0, speedMax_ = 0, impulseTol_ = 0, angleTol_ = 2, velTol_ = 15, vyTol_ = 0.05;
    std::vector<Term> terms_;
    std::vector<double> xl_, xu_, gl_, gu_, xs_, gs_;
    double fs_ = 1;
    std::vector<JacobianEntry> jac_;
    // value-caching
    std::vector<double> lastX_;
    bool haveValues_ = false, haveJacobian_ = false;
    std::vector<double> F_;       // (N+1) x nF
    std::vector<double> dF_;      // (N+1) x nF x pointCols (masked entries valid)
    std::vector<double> dAdotDu_; // (N+1) x muscles
    std::vector<double> B_, dB_;  // nB, nB x (2 ny)
    // where each Jacobian entry's value comes from is rebuilt in jacobianValues()
    double jacobianSeconds_ = 0, valueSeconds_ = 0;
    double bodyMass_ = 0;
};

}  // namespace stride
