// CMA-ES: Hansen's standard (mu/mu_w, lambda) evolution strategy with
// cumulative step-size adaptation (CSA) and rank-one plus rank-mu covariance
// updates (as in Hansen, "The CMA Evolution Strategy: A Tutorial", 2016),
// positive recombination weights, lazy eigendecomposition (Eigen). Each
// generation's population is one batch.
//
// Bounds: mirroring. The distribution lives in R^n; a sample is evaluated at
// its reflection into [0,1]^n (fold with period 2: -0.1 -> 0.1, 1.2 -> 0.8),
// and the update uses the unreflected sample. Points inside the box are left
// untouched, the method has no parameters, and an optimum on a bound remains
// reachable (the folded problem is symmetric about it).
//
// Stop rules of one run (each then either restarts or ends the optimization):
// tol_fun (range of the last 10 + ceil(30 n / lambda) generations' best costs
// and of the current costs), tol_x (sigma times the largest of |pc_i| and
// sqrt(C_ii)), max_condition of C, no effect of an axis or a coordinate on the
// mean, and sigma * max sqrt(eig C) > 1000 (the distribution dwarfs the box).
// A flat generation (best equal to the 0.7-quantile) enlarges sigma.
// Restarts (optional, IPOP): the population grows by `population_increase`
// and the mean starts anew, uniform in the box or at the start point.
//
// Options (keys beside `type: cmaes`): sigma0, population (lambda; default
// 4 + floor(3 ln n)), restarts, population_increase, restart_from (random |
// start), tol_fun, tol_x, max_condition.
#pragma once
#include <Eigen/Dense>

#include <optional>
#include <string>
#include <vector>

#include "common/config.h"
#include "optimize/batch_optimizer.h"

namespace stride {

struct CmaesOptions {
    double sigma0 = 0.25;            // initial step size, in box widths
    long population = 0;             // lambda; 0: 4 + floor(3 ln n)
    long restarts = 0;               // IPOP restarts after a stop rule
    double populationIncrease = 2.0; // lambda factor per restart, >= 1
    std::string restartFrom = "random";  // "random" (uniform in the box) or "start"
    double tolFun = 1e-12;
    double tolX = 1e-12;
    double maxCondition = 1e14;

    static CmaesOptions fromConfig(const Config& c);
};

class Cmaes : public BatchOptimizer {
public:
    explicit Cmaes(CmaesOptions options = {});

    std::string name() const override { return "cmaes"; }
    std::string optionsText() const override;
    std::size_t candidatesPerBatch(std::size_t dimension) const override;
    std::size_t firstBatchSize(std::size_t dimension) const override;  // lambda and the start
    const CmaesOptions& options() const { return options_; }

    // Fold any real number into [0, 1] (period 2); the identity on [0, 1].
    static double mirror(double v);

protected:
    void begin(const std::vector<double>& start) override;
    std::size_t nextBatchSize() const override;
    void ask(std::vector<std::vector<double>>& xs) override;
    void tell(const std::vector<std::vector<double>>& xs, const std::vector<double>& costs) override;
    std::string finished() const override { return finished_; }
    void saveState(YAML::Emitter& out) const override;
    void loadState(const Config& state, std::size_t dimension) override;

private:
    void setStrategyParameters();  // from n_ and lambda_
    void startRun(const Eigen::VectorXd& mean);
    void decompose();
    std::string stopRule(const std::vector<double>& sortedCosts) const;

    CmaesOptions options_;

    // Derived from n_ and lambda_ (recomputed on resume, never saved).
    std::size_t n_ = 0;
    std::size_t lambda_ = 0, mu_ = 0;
    Eigen::VectorXd weights_;
    double mueff_ = 0, cc_ = 0, cs_ = 0, c1_ = 0, cmu_ = 0, damps_ = 0, chiN_ = 0;
    std::size_t historyLength_ = 0;

    // State (checkpointed).
    std::vector<double> start_;
    long restartsDone_ = 0;
    long generation_ = 0;        // of the current run
    long eigenGeneration_ = 0;   // generation of the last eigendecomposition
    Eigen::VectorXd mean_, pc_, ps_, D_;
    Eigen::MatrixXd C_, B_;
    double sigma_ = 0;
    std::vector<double> bestHistory_;  // best cost per generation, oldest first
    std::string lastStop_;             // why the previous run stopped (information)
    std::string finished_;

    // Between ask() and tell() only: the unmirrored samples.
    std::vector<Eigen::VectorXd> samples_;
    // The first batch of a run from begin() also evaluates the start point
    // itself (after the lambda samples; tell() does not rank it), so the best
    // of a run is never worse than its start: a continuation from a good
    // solution keeps it when the first samples at sigma0 are all worse. Not
    // checkpointed: it is cleared by the first tell(), before any checkpoint.
    bool evaluateStart_ = false;
};

}  // namespace stride
