// Simulated annealing of Corana et al. (1987) in the form of Goffe, Ferrier &
// Rogers (1994), minimizing over the unit box, with its trial moves evaluated
// in batches in the manner of Higginson, Neptune & Anderson (2005).
//
// Goffe's algorithm (N = the dimension n): from the current point x, a trial
// move changes one coordinate h by a uniform step in [-VM_h, VM_h] (a move
// outside the box is redrawn uniformly inside it); Metropolis accepts it if it
// is downhill, else with probability exp(-(f' - f)/T). One sweep tries every
// coordinate once; after NS sweeps each VM_h is adjusted so that about half of
// its moves are accepted (factor C_h); after NT adjustments the run checks
// its stop rule, then lowers T by RT and restarts from the best point.
// Stop rule (Goffe): the last NEPS temperatures' final costs all lie within
// EPS of each other and of the best cost. Optional (Miller): stop when one
// temperature improved the best cost by less than `min_improvement` of it.
//
// Batches: the moves of `batch_size` consecutive coordinates are all drawn
// from the same current point and evaluated as one batch. They are then
// judged in coordinate order against the cost of that point (never against
// each other), so the order and the result do not depend on which thread
// finished first. The accepted coordinate changes are combined into the new
// point; when more than one was accepted its cost is unknown and it is
// evaluated at the head of the next batch. With batch_size 1 this is Goffe's
// serial algorithm exactly (but for the random generator); the default, one sweep per batch (batch_size = n),
// evaluates the neighbourhood of n trial points around the current point at
// once, as Higginson et al.'s SPAN does (the combination rule is ours, chosen
// so that every batch is judged deterministically). The batch size is an
// option, never the thread count, so results do not depend on the machine.
//
// Options (keys beside `type: simulated_annealing`; Goffe's names, lower
// case): ns, nt, t0, rt, vm, c, eps, neps, batch_size, min_improvement.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "common/config.h"
#include "optimize/batch_optimizer.h"

namespace stride {

struct SimulatedAnnealingOptions {
    long ns = 20;                 // NS: sweeps between step-length adjustments
    long nt = 0;                  // NT: adjustments per temperature; 0: max(100, 5 n) (Goffe)
    double t0 = 10.0;             // T0: initial temperature (Miller's tracking runs)
    double rt = 0.85;             // RT: temperature reduction factor, in (0, 1)
    std::vector<double> vm{0.5};  // VM: initial step lengths, one for all or n values
    std::vector<double> c{2.0};   // C: step-adjustment factors, one for all or n values
    double eps = 1e-6;            // EPS: cost tolerance of the stop rule
    long neps = 4;                // NEPS: temperatures the stop rule compares
    long batchSize = 0;           // trial moves per batch; 0: n (one sweep)
    double minImprovement = 0.0;  // Miller's relative rule; 0: off

    // Read the keys beside `type`; InputError for unknown keys and bad values.
    static SimulatedAnnealingOptions fromConfig(const Config& c);
};

class SimulatedAnnealing : public BatchOptimizer {
public:
    // `origin`: where the options came from, so that errors found only when
    // the dimension is known (a VM list of the wrong length) name the file.
    explicit SimulatedAnnealing(SimulatedAnnealingOptions options = {},
                                std::optional<Config> origin = std::nullopt);

    std::string name() const override { return "simulated_annealing"; }
    std::string optionsText() const override;
    std::size_t candidatesPerBatch(std::size_t dimension) const override;
    const SimulatedAnnealingOptions& options() const { return options_; }

protected:
    void begin(const std::vector<double>& start) override;
    std::size_t nextBatchSize() const override;
    void ask(std::vector<std::vector<double>>& xs) override;
    void tell(const std::vector<std::vector<double>>& xs, const std::vector<double>& costs) override;
    std::string finished() const override { return finished_; }
    void saveState(YAML::Emitter& out) const override;
    void loadState(const Config& state, std::size_t dimension) override;

private:
    enum class Phase { Start, Sweeps, TemperatureEnd, Done };

    std::vector<double> perVariable(const std::vector<double>& v, const char* key) const;
    std::size_t movesInNextBatch() const;
    void advance(std::size_t moves);
    void adjustStepLengths();
    void endTemperature();
    void noteCandidate(const std::vector<double>& x, double f);

    SimulatedAnnealingOptions options_;
    std::optional<Config> origin_;

    // The run's state (all of it is checkpointed).
    Phase phase_ = Phase::Start;
    std::size_t n_ = 0;
    long nt_ = 0;                  // NT resolved for n
    std::vector<double> c_;        // C per variable (fixed)
    double temperature_ = 0;
    std::vector<double> x_;        // current point
    double f_ = 0;                 // its cost, when known
    bool fKnown_ = true;           // false: x_ combines several accepted moves, not yet evaluated
    std::vector<double> vm_;       // step lengths
    std::vector<long> acceptedMoves_;  // NACP: per variable since the last adjustment
    std::size_t nextVariable_ = 0;     // first coordinate of the next batch within the sweep
    long sweep_ = 0;                   // sweeps done since the last adjustment (< NS)
    long adjustments_ = 0;             // adjustments done at this temperature (< NT)
    long temperatures_ = 0;            // temperature reductions done
    std::vector<double> fStar_;        // final costs of the last NEPS temperatures, newest first
    std::vector<double> xOpt_;
    double fOpt_ = 0;
    double fOptAtLastReduction_ = 0;   // for the min_improvement rule
    std::string finished_;
};

}  // namespace stride
