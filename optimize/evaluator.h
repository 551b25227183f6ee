// Batch evaluation of candidates. An optimizer hands over a whole batch (a
// CMA-ES population, a sweep of annealing moves) and gets the results back in
// input order; how the batch is spread over threads (or, later, MPI ranks) is
// the evaluator's business and must never change the results.
#pragma once
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace stride {

// The outcome of one candidate. `cost` is what is minimized; a failed
// simulation still gets a finite cost (the problem ranks failures), `status`
// says why it failed. Optimizers treat a non-finite cost as the worst finite
// double (see sanitizedCost).
struct Evaluation {
    double cost = 0.0;
    std::vector<double> parts;  // weighted terms of the cost, named by partNames()
    int status = 0;             // 0 ok, else a failure code of the problem
    // The problem's constraints (optimize/constraint.h), normalized: each
    // equality should be 0, each inequality <= 0. `penalty` is the part of
    // `cost` they contribute for optimizers that do not hold constraints
    // (cost - penalty is the objective alone). Empty without constraints.
    std::vector<double> equalities, inequalities;
    double penalty = 0;
};

// The cost an optimizer ranks by: NaN and +-inf become the largest finite
// double, so comparisons and differences stay well defined.
double sanitizedCost(double cost);

// Evaluates one candidate at a time. Each worker thread owns one, so an
// implementation may keep mutable scratch (a Simbody System and State) without
// locks. It must be a pure function of x: the same x gives bitwise the same
// Evaluation whichever object or thread computes it.
class CandidateEvaluator {
public:
    virtual ~CandidateEvaluator() = default;
    virtual Evaluation evaluate(const std::vector<double>& x) = 0;
    virtual std::vector<std::string> partNames() const { return {}; }
};

class BatchEvaluator {
public:
    virtual ~BatchEvaluator() = default;
    // out is resized to xs.size(); out[i] belongs to xs[i]. Rethrows an
    // exception of a candidate (the one of lowest index) after the batch ends.
    virtual void evaluate(const std::vector<std::vector<double>>& xs,
                          std::vector<Evaluation>& out) = 0;
    // How many candidates run at once (1 for serial evaluators).
    virtual int concurrency() const { return 1; }
    virtual std::vector<std::string> partNames() const { return {}; }
};

// Serial evaluation with a plain function (tests, cheap problems).
class FunctionEvaluator : public BatchEvaluator {
public:
    using Function = std::function<Evaluation(const std::vector<double>&)>;
    using CostFunction = std::function<double(const std::vector<double>&)>;

    explicit FunctionEvaluator(Function f, std::vector<std::string> partNames = {});
    // A function that returns only the cost.
    static FunctionEvaluator ofCost(CostFunction f);

    void evaluate(const std::vector<std::vector<double>>& xs,
                  std::vector<Evaluation>& out) override;
    std::vector<std::string> partNames() const override { return partNames_; }
    // Candidates evaluated so far (tests check budgets with it).
    std::int64_t evaluations() const { return evaluations_; }

private:
    Function f_;
    std::vector<std::string> partNames_;
    std::int64_t evaluations_ = 0;
};

// A persistent pool of worker threads, each owning the CandidateEvaluator the
// factory made for it. Threads are created once in the constructor and serve
// every batch; candidates are handed out one at a time (dynamic scheduling,
// since simulations differ in cost), results land at their input index.
class ThreadPoolEvaluator : public BatchEvaluator {
public:
    using Factory = std::function<std::unique_ptr<CandidateEvaluator>()>;

    // threads <= 0: one per hardware thread. The factory is called `threads`
    // times here, on the calling thread, so it need not be thread-safe.
    ThreadPoolEvaluator(const Factory& factory, int threads);
    ~ThreadPoolEvaluator() override;
    ThreadPoolEvaluator(const ThreadPoolEvaluator&) = delete;
    ThreadPoolEvaluator& operator=(const ThreadPoolEvaluator&) = delete;

    // Not reentrant: one batch at a time (calls from several threads queue up).
    void evaluate(const std::vector<std::vector<double>>& xs,
                  std::vector<Evaluation>& out) override;
    int concurrency() const override { return static_cast<int>(workers_.size()); }
    std::vector<std::string> partNames() const override { return partNames_; }

private:
    void work(CandidateEvaluator& evaluator);

    std::vector<std::unique_ptr<CandidateEvaluator>> evaluators_;
    std::vector<std::thread> workers_;
    std::vector<std::string> partNames_;

    std::mutex batchMutex_;  // serializes evaluate() calls
    std::mutex mutex_;       // guards everything below
    std::condition_variable batchReady_;
    std::condition_variable batchDone_;
    const std::vector<std::vector<double>>* xs_ = nullptr;
    std::vector<Evaluation>* out_ = nullptr;
    std::vector<std::exception_ptr> errors_;
    std::size_t next_ = 0;        // next candidate to hand out
    std::size_t unfinished_ = 0;  // candidates of the batch not yet done
    std::uint64_t batchId_ = 0;   // wakes workers exactly once per batch
    bool stopping_ = false;
};

}  // namespace stride
