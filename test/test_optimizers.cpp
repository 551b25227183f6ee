// The optimizer layer: evaluators, CMA-ES, simulated annealing and NLopt on
// standard test functions; determinism over thread counts; checkpoint and
// resume to a bitwise identical end; option errors.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include "common/config.h"
#include "common/atomic_file.h"
#include "optimize/checkpoint_io.h"
#include "optimize/cmaes.h"
#include "optimize/evaluator.h"
#include "optimize/nlopt_optimizer.h"
#include "optimize/optimizer.h"
#include "optimize/optimizer_registry.h"
#include "optimize/rng.h"
#include "optimize/simulated_annealing.h"

using namespace stride;

namespace {

using Vec = std::vector<double>;
using Objective = std::function<double(const Vec&)>;
const double kPi = 3.14159265358979323846;

// --- test functions, each on the unit box ---

// Rosenbrock on [-2, 2]^n; minimum 0 at x = 1 (u = 0.75).
double rosenbrock(const Vec& u) {
    double f = 0;
    for (std::size_t i = 0; i + 1 < u.size(); ++i) {
        const double x = -2 + 4 * u[i], y = -2 + 4 * u[i + 1];
        f += 100 * (y - x * x) * (y - x * x) + (1 - x) * (1 - x);
    }
    return f;
}

// Rastrigin with its optimum moved off the centre to u_i = 0.3 + 0.04 i,
// x = 10 (u - u*) in about [-3.7, 7]; minimum 0, the next minima about 1.
double rastrigin(const Vec& u) {
    double f = 10.0 * static_cast<double>(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) {
        const double x = 10.0 * (u[i] - (0.3 + 0.04 * static_cast<double>(i)));
        f += x * x - 10.0 * std::cos(2 * kPi * x);
    }
    return f;
}

// The same with ripples of amplitude 3: still about 20 local minima per
// coordinate in the box, but a global structure annealing can follow.
double rippled(const Vec& u) {
    double f = 0;
    for (std::size_t i = 0; i < u.size(); ++i) {
        const double x = 10.0 * (u[i] - (0.3 + 0.04 * static_cast<double>(i)));
        f += x * x + 3.0 * (1.0 - std::cos(2 * kPi * x));
    }
    return f;
}

// A smooth, ill-conditioned quadratic; minimum 0 at u_i = 0.2 + 0.1 i.
double ellipsoid(const Vec& u) {
    double f = 0;
    for (std::size_t i = 0; i < u.size(); ++i) {
        const double d = u[i] - (0.2 + 0.1 * static_cast<double>(i));
        f += std::pow(10.0, static_cast<double>(i) / 2.0) * d * d;
    }
    return f;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool sameBits(const Vec& a, const Vec& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

void expectIdentical(const OptimizationResult& a, const OptimizationResult& b) {
    EXPECT_TRUE(sameBits(a.bestX, b.bestX));
    EXPECT_TRUE(sameBits(a.bestCost, b.bestCost)) << a.bestCost << " vs " << b.bestCost;
    EXPECT_EQ(a.evaluations, b.evaluations);
    EXPECT_EQ(a.reason, b.reason);
    EXPECT_EQ(a.detail, b.detail);
}

std::unique_ptr<Optimizer> optimizerFrom(const std::string& yaml) {
    return makeOptimizer(Config::loadString(yaml, "optimizer.yaml"));
}

// A per-thread evaluator with private scratch, as a Simbody one would have.
class ObjectiveCandidate : public CandidateEvaluator {
public:
    explicit ObjectiveCandidate(Objective f) : f_(std::move(f)) {}
    Evaluation evaluate(const Vec& x) override {
        scratch_ = x;  // private mutable state: safe only because no one shares it
        Evaluation e;
        e.cost = f_(scratch_);
        e.parts = {e.cost};
        return e;
    }
    std::vector<std::string> partNames() const override { return {"objective"}; }

private:
    Objective f_;
    Vec scratch_;
};

// Throws once `limit` candidates have been evaluated: a crash in mid-run.
class CrashingEvaluator : public BatchEvaluator {
public:
    CrashingEvaluator(Objective f, std::int64_t limit) : f_(std::move(f)), limit_(limit) {}
    void evaluate(const std::vector<Vec>& xs, std::vector<Evaluation>& out) override {
        out.resize(xs.size());
        for (std::size_t i = 0; i < xs.size(); ++i) {
            if (count_++ >= limit_) throw std::runtime_error("simulated crash");
            out[i].cost = f_(xs[i]);
        }
    }

private:
    Objective f_;
    std::int64_t limit_;
    std::int64_t count_ = 0;
};

RunSettings settingsFor(const Vec& start, std::int64_t maxEvaluations, std::uint64_t seed = 7) {
    RunSettings s;
    s.start = start;
    s.seed = seed;
    s.budget.maxEvaluations = maxEvaluations;
    return s;
}

// --- one case per optimizer for the determinism and resume tests ---

struct Case {
    std::string name;
    std::string yaml;
    Objective f;
    std::size_t n;
    std::int64_t budget;
};

std::vector<Case> cases() {
    return {
        // batch_size 3 with n = 4: batches of 3 and 1 moves, and combined
        // moves evaluated at the head of the next batch.
        {"SimulatedAnnealing",
         "type: simulated_annealing\nns: 4\nnt: 3\nt0: 5\nrt: 0.5\nbatch_size: 3\n", rastrigin, 4,
         3000},
        // Loose tol_fun so that restarts (a larger population) happen in the
        // budget; 5 x 7 normal draws per generation, an odd number, so that a
        // cached second normal variate would break the resume.
        {"Cmaes", "type: cmaes\npopulation: 7\nrestarts: 3\ntol_fun: 1e-3\nsigma0: 0.3\n",
         rastrigin, 5, 4000},
        {"NloptCrs", "type: nlopt\nalgorithm: GN_CRS2_LM\n", rastrigin, 4, 1500},
        {"NloptBobyqa", "type: nlopt\nalgorithm: LN_BOBYQA\nxtol_rel: 0\n", ellipsoid, 6, 400},
        {"NloptIsres", "type: nlopt\nalgorithm: GN_ISRES\npopulation: 30\n", rastrigin, 4, 900},
        {"NloptEsch", "type: nlopt\nalgorithm: GN_ESCH\n", rastrigin, 4, 900},
        // Finite-difference gradients: batches of n + 1 (forward) or 2n + 1 (central).
        {"NloptSlsqp", "type: nlopt\nalgorithm: LD_SLSQP\nftol_rel: 1e-12\n", ellipsoid, 6, 400},
        {"NloptMmaCentral", "type: nlopt\nalgorithm: LD_MMA\nftol_rel: 1e-14\nfd_scheme: central\n", rosenbrock, 4, 900},
    };
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class EachOptimizer : public ::testing::TestWithParam<Case> {};

Vec startFor(const Case& c) { return Vec(c.n, 0.55); }

}  // namespace

// ---------------------------------------------------------------- evaluators

TEST(OptimizeEvaluators, ThreadPoolKeepsInputOrderAndItsThreads) {
    std::mutex mutex;
    std::set<std::thread::id> threadsSeen;
    class Recorder : public CandidateEvaluator {
    public:
        Recorder(std::mutex& m, std::set<std::thread::id>& s) : m_(m), s_(s) {}
        Evaluation evaluate(const Vec& x) override {
            {
                std::lock_guard<std::mutex> lock(m_);
                s_.insert(std::this_thread::get_id());
            }
            Evaluation e;
            e.cost = x[0] * 2;
            e.status = static_cast<int>(x[0]);
            return e;
        }

    private:
        std::mutex& m_;
        std::set<std::thread::id>& s_;
    };
    int made = 0;
    ThreadPoolEvaluator pool(
        [&] {
            ++made;
            return std::make_unique<Recorder>(mutex, threadsSeen);
        },
        3);
    EXPECT_EQ(made, 3);
    EXPECT_EQ(pool.concurrency(), 3);
    for (int batch = 0; batch < 20; ++batch) {
        std::vector<Vec> xs;
        for (int i = 0; i < 17; ++i) xs.push_back({static_cast<double>(i + batch)});
        std::vector<Evaluation> out;
        pool.evaluate(xs, out);
        ASSERT_EQ(out.size(), xs.size());
        for (int i = 0; i < 17; ++i) {
            EXPECT_EQ(out[i].cost, 2.0 * (i + batch));
            EXPECT_EQ(out[i].status, i + batch);
        }
    }
    std::vector<Evaluation> none;
    pool.evaluate({}, none);
    EXPECT_TRUE(none.empty());
    // Persistent: the same at most 3 threads served all 20 batches.
    EXPECT_LE(threadsSeen.size(), 3u);
    EXPECT_EQ(threadsSeen.count(std::this_thread::get_id()), 0u);
}

TEST(OptimizeEvaluators, ThreadPoolRethrowsTheLowestIndexError) {
    class Failing : public CandidateEvaluator {
    public:
        Evaluation evaluate(const Vec& x) override {
            if (x[0] >= 5) throw std::runtime_error("bad " + std::to_string(static_cast<int>(x[0])));
            return Evaluation{x[0], {}, 0};
        }
    };
    ThreadPoolEvaluator pool([] { return std::make_unique<Failing>(); }, 4);
    std::vector<Vec> xs;
    for (int i = 0; i < 12; ++i) xs.push_back({static_cast<double>(i)});
    std::vector<Evaluation> out;
    try {
        pool.evaluate(xs, out);
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "bad 5");
    }
    // The pool still works after an error.
    xs.resize(5);
    pool.evaluate(xs, out);
    EXPECT_EQ(out[4].cost, 4.0);
}

TEST(OptimizeEvaluators, FunctionEvaluatorAndCostSanitizing) {
    auto f = FunctionEvaluator::ofCost([](const Vec& x) { return x[0] > 0.5 ? NAN : x[0]; });
    std::vector<Evaluation> out;
    f.evaluate({{0.25}, {0.75}}, out);
    EXPECT_EQ(out[0].cost, 0.25);
    EXPECT_TRUE(std::isnan(out[1].cost));
    EXPECT_EQ(sanitizedCost(out[1].cost), std::numeric_limits<double>::max());
    EXPECT_EQ(f.evaluations(), 2);
}

// ---------------------------------------------------------------- CMA-ES

// Budget: 30-D Rosenbrock on [-2, 2]^30 from x = 0, default options
// (population 4 + floor(3 ln 30) = 14, no restarts): the best cost is below
// 1e-6 within 60,000 evaluations (the run stops by tol_fun after about
// 47,000). Seeds 1..20: 18 succeed (41,000-52,000 evaluations); two end in
// Rosenbrock's known local minimum near x_1 = -1 (cost 3.99).
TEST(OptimizeCmaes, Rosenbrock30D) {
    Cmaes cmaes;
    auto f = FunctionEvaluator::ofCost(rosenbrock);
    auto s = settingsFor(Vec(30, 0.5), 60000, 2);
    const auto r = cmaes.minimize(f, s);
    EXPECT_LT(r.bestCost, 1e-6) << toString(r.reason) << " " << r.detail;
    EXPECT_EQ(r.reason, StopReason::Converged) << r.detail;
    EXPECT_LE(r.evaluations, 60000);
    for (double u : r.bestX) EXPECT_NEAR(u, 0.75, 1e-3);
}

// Success: 10-D shifted Rastrigin (amplitude 10), global minimum 0, every
// other local minimum costs about 1 or more: IPOP restarts (population
// doubling from 10, up to 9 restarts, sigma0 0.3) reach a best cost below
// 1e-8 within 250,000 evaluations. Seeds 1..20 all succeed, within 412,000.
TEST(OptimizeCmaes, Rastrigin10DWithRestarts) {
    CmaesOptions o;
    o.restarts = 9;
    o.sigma0 = 0.3;
    Cmaes cmaes(o);
    auto f = FunctionEvaluator::ofCost(rastrigin);
    auto s = settingsFor(Vec(10, 0.8), 250000, 5);
    s.targetCost = 1e-8;
    const auto r = cmaes.minimize(f, s);
    EXPECT_EQ(r.reason, StopReason::TargetReached) << toString(r.reason) << " " << r.detail;
    EXPECT_LE(r.bestCost, 1e-8);
    EXPECT_LE(r.evaluations, 250000);
}

// A continuation from a good solution must not lose it: the start is
// evaluated with the first batch, so the best of a run is never worse than
// the start. Here the start is the minimum of a narrow well (cost 0) and
// every sample at sigma0 0.2 lands on the plateau (cost 1): the best is the
// start itself, found in the first batch (lambda + 1 evaluations), and a
// point CMA-ES's samples alone never reach.
TEST(OptimizeCmaes, TheBestIsNeverWorseThanTheStart) {
    const Vec start(8, 0.37);
    auto well = [&](const Vec& u) {
        double d2 = 0;
        for (std::size_t i = 0; i < u.size(); ++i) d2 += (u[i] - start[i]) * (u[i] - start[i]);
        return d2 < 1e-12 ? d2 : 1.0;
    };
    CmaesOptions o;
    o.sigma0 = 0.2;
    Cmaes cmaes(o);
    auto f = FunctionEvaluator::ofCost(well);
    const auto firstBatch = static_cast<std::int64_t>(cmaes.firstBatchSize(start.size()));  // lambda + 1
    const auto r = cmaes.minimize(f, settingsFor(start, firstBatch));
    EXPECT_EQ(r.evaluations, firstBatch);
    EXPECT_EQ(r.bestCost, 0.0);
    EXPECT_EQ(r.bestX, start);
}

TEST(OptimizeCmaes, MirrorFoldsIntoTheBox) {
    EXPECT_EQ(Cmaes::mirror(0.3), 0.3);
    EXPECT_EQ(Cmaes::mirror(1.0), 1.0);
    EXPECT_EQ(Cmaes::mirror(0.0), 0.0);
    EXPECT_DOUBLE_EQ(Cmaes::mirror(-0.25), 0.25);
    EXPECT_DOUBLE_EQ(Cmaes::mirror(1.25), 0.75);
    EXPECT_DOUBLE_EQ(Cmaes::mirror(2.5), 0.5);
    EXPECT_DOUBLE_EQ(Cmaes::mirror(-3.75), 0.25);
}

// ---------------------------------------------------------------- annealing

// 4-D shifted Rastrigin-type function (ripples of amplitude 3, 2 x 10^4
// local minima in the box) from a start in the basin of a local minimum:
// BOBYQA converges to that local minimum (cost 6.9), simulated annealing
// (T0 20, RT 0.85, NS 20, NT 10, VM 1) from the same start finds the global
// one (cost < 1e-4). Seeds 1..20 all succeed, within 108,000 evaluations.
TEST(OptimizeAnnealing, FindsTheGlobalMinimumWhereBobyqaDoesNot) {
    const Vec start{0.5, 0.5, 0.5, 0.5};
    auto f = FunctionEvaluator::ofCost(rippled);

    NloptOptions no;
    no.algorithm = "LN_BOBYQA";
    NloptOptimizer bobyqa(no);
    const auto local = bobyqa.minimize(f, settingsFor(start, 5000));
    EXPECT_GT(local.bestCost, 0.5);
    EXPECT_EQ(local.reason, StopReason::Converged) << local.detail;

    SimulatedAnnealingOptions so;
    so.t0 = 20;
    so.rt = 0.85;
    so.nt = 10;
    so.ns = 20;
    so.vm = {1.0};
    SimulatedAnnealing sa(so);
    const auto global = sa.minimize(f, settingsFor(start, 200000, 11));
    EXPECT_LT(global.bestCost, 1e-4) << toString(global.reason) << " " << global.detail;
    EXPECT_EQ(global.reason, StopReason::Converged) << global.detail;
    for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(global.bestX[i], 0.3 + 0.04 * i, 1e-3);
}

// With one move per batch the algorithm is Goffe's serial one; it must still
// solve a smooth problem and respect the budget.
TEST(OptimizeAnnealing, SerialFormConvergesOnASmoothFunction) {
    SimulatedAnnealingOptions so;
    so.batchSize = 1;
    so.nt = 5;
    so.t0 = 1;
    so.rt = 0.5;
    SimulatedAnnealing sa(so);
    auto f = FunctionEvaluator::ofCost(ellipsoid);
    const auto r = sa.minimize(f, settingsFor(Vec(3, 0.9), 60000));
    EXPECT_LT(r.bestCost, 1e-5) << r.detail;
    EXPECT_LE(r.evaluations, 60000);
    EXPECT_EQ(r.evaluations, f.evaluations());
}

TEST(OptimizeAnnealing, MillersRelativeStopRule) {
    SimulatedAnnealingOptions so;
    so.nt = 2;
    so.ns = 5;
    so.minImprovement = 0.5;  // stop as soon as a temperature gains less than half
    SimulatedAnnealing sa(so);
    auto f = FunctionEvaluator::ofCost(ellipsoid);
    const auto r = sa.minimize(f, settingsFor(Vec(3, 0.9), 100000));
    EXPECT_EQ(r.reason, StopReason::Converged);
    EXPECT_NE(r.detail.find("improved the best cost by less than"), std::string::npos) << r.detail;
}

// ---------------------------------------------------------------- NLopt

// 6-D ill-conditioned quadratic (condition 1e2.5) from u = 0.9: each local
// method gets below 1e-10 within 3000 evaluations and stops by its own rule.
TEST(OptimizeNlopt, LocalMethodsConvergeOnASmoothFunction) {
    for (const char* alg : {"LN_BOBYQA", "LN_SBPLX", "LN_NELDERMEAD"}) {
        auto opt = optimizerFrom(std::string("type: nlopt\nalgorithm: ") + alg +
                                 "\nxtol_rel: 1e-10\nftol_abs: 1e-14\n");
        auto f = FunctionEvaluator::ofCost(ellipsoid);
        const auto r = opt->minimize(f, settingsFor(Vec(6, 0.9), 3000));
        EXPECT_LT(r.bestCost, 1e-10) << alg << ": " << r.detail;
        EXPECT_EQ(r.reason, StopReason::Converged) << alg << ": " << r.detail;
        EXPECT_EQ(r.evaluations, f.evaluations()) << alg;
    }
}

TEST(OptimizeNlopt, BudgetAndTargetStopIt) {
    auto opt = optimizerFrom("type: nlopt\nalgorithm: GN_CRS2_LM\n");
    auto f = FunctionEvaluator::ofCost(rastrigin);
    const auto r = opt->minimize(f, settingsFor(Vec(3, 0.5), 321));
    EXPECT_EQ(r.reason, StopReason::MaxEvaluations);
    EXPECT_EQ(r.evaluations, 321);
    EXPECT_EQ(f.evaluations(), 321);

    auto g = FunctionEvaluator::ofCost(ellipsoid);
    auto s = settingsFor(Vec(3, 0.9), 10000);
    s.targetCost = 1e-3;
    const auto t = optimizerFrom("type: nlopt\nalgorithm: LN_BOBYQA\n")->minimize(g, s);
    EXPECT_EQ(t.reason, StopReason::TargetReached);
    EXPECT_LE(t.bestCost, 1e-3);
}

TEST(OptimizeNlopt, OtherAlgorithmsRunInTheBox) {
    for (const char* alg : {"algorithm: LN_COBYLA", "algorithm: LN_PRAXIS", "algorithm: GN_DIRECT_L",
                            "algorithm: LN_NEWUOA_BOUND", "algorithm: GN_AGS",
                            "algorithm: GN_MLSL_LDS\nlocal_algorithm: LN_SBPLX",
                            "algorithm: LN_AUGLAG\nlocal_algorithm: LN_SBPLX"}) {
        SCOPED_TRACE(alg);
        auto f = FunctionEvaluator::ofCost([](const Vec& x) {
            for (double v : x) EXPECT_TRUE(v >= 0 && v <= 1) << v;
            return rippled(x);
        });
        const auto r = optimizerFrom(std::string("type: nlopt\n") + alg)
                           ->minimize(f, settingsFor(Vec(4, 0.5), 800));
        EXPECT_LE(r.evaluations, 800);
        EXPECT_EQ(r.evaluations, f.evaluations());
        EXPECT_LT(r.bestCost, rippled(Vec(4, 0.5)));
        EXPECT_TRUE(r.reason == StopReason::Converged || r.reason == StopReason::MaxEvaluations)
            << toString(r.reason);
    }
}

// ---------------------------------------------------------------- all optimizers

TEST_P(EachOptimizer, CandidatesStayInTheBoxAndTheBudget) {
    const Case& c = GetParam();
    std::int64_t outside = 0;
    auto f = FunctionEvaluator::ofCost([&](const Vec& x) {
        for (double v : x) outside += !(v >= 0 && v <= 1);
        return c.f(x);
    });
    const auto r = optimizerFrom(c.yaml)->minimize(f, settingsFor(startFor(c), c.budget));
    EXPECT_EQ(outside, 0);
    EXPECT_LE(r.evaluations, c.budget);
    EXPECT_EQ(r.evaluations, f.evaluations());
    EXPECT_LT(r.bestCost, c.f(startFor(c)));
    EXPECT_TRUE(sameBits(c.f(r.bestX), r.bestCost));  // the best x is the one that cost that
}

TEST_P(EachOptimizer, SameResultWithOneAndFourThreads) {
    const Case& c = GetParam();
    std::vector<OptimizationResult> results;
    for (int threads : {1, 4}) {
        ThreadPoolEvaluator pool([&] { return std::make_unique<ObjectiveCandidate>(c.f); }, threads);
        results.push_back(optimizerFrom(c.yaml)->minimize(pool, settingsFor(startFor(c), c.budget)));
    }
    expectIdentical(results[0], results[1]);
    EXPECT_EQ(results[0].bestEvaluation.parts.size(), 1u);
    // A different seed is a different run (the seed reaches the algorithm);
    // BOBYQA and the gradient-based ones draw no random numbers.
    if (c.name != "NloptBobyqa" && c.name.rfind("NloptSlsqp", 0) != 0 && c.name.rfind("NloptMma", 0) != 0) {
        auto f = FunctionEvaluator::ofCost(c.f);
        const auto other = optimizerFrom(c.yaml)->minimize(f, settingsFor(startFor(c), c.budget, 99));
        EXPECT_FALSE(sameBits(other.bestX, results[0].bestX));
    }
}

// A run crashes (the evaluator throws) some time after a checkpoint; resumed
// from that checkpoint by a new optimizer object it ends bitwise as the
// uninterrupted run, and evaluates only what was not done before the checkpoint.
TEST_P(EachOptimizer, ResumeAfterACrashIsBitIdentical) {
    const Case& c = GetParam();
    auto plain = FunctionEvaluator::ofCost(c.f);
    const auto full = optimizerFrom(c.yaml)->minimize(plain, settingsFor(startFor(c), c.budget));

    std::string checkpoint;
    auto s = settingsFor(startFor(c), c.budget);
    s.checkpoint.write = [&](const std::string& text) { checkpoint = text; };
    s.checkpoint.everyEvaluations = c.budget / 7;
    CrashingEvaluator crashing(c.f, full.evaluations * 3 / 5);
    EXPECT_THROW(optimizerFrom(c.yaml)->minimize(crashing, s), std::runtime_error);
    ASSERT_FALSE(checkpoint.empty());

    auto resumeSettings = settingsFor({}, c.budget);
    resumeSettings.resume = Config::loadString(checkpoint, "checkpoint.yaml");
    const std::int64_t done = readInt((*resumeSettings.resume)["run"]["evaluations"]);
    EXPECT_GT(done, 0);
    auto rest = FunctionEvaluator::ofCost(c.f);
    const auto resumed = optimizerFrom(c.yaml)->minimize(rest, resumeSettings);
    expectIdentical(full, resumed);
    EXPECT_EQ(rest.evaluations(), full.evaluations - done);
}

// Resuming from any of the checkpoints of a run (at different stages of the
// algorithm) ends as the uninterrupted run.
TEST_P(EachOptimizer, ResumeFromAnyCheckpointIsBitIdentical) {
    const Case& c = GetParam();
    std::vector<std::string> checkpoints;
    auto s = settingsFor(startFor(c), c.budget);
    s.checkpoint.write = [&](const std::string& text) { checkpoints.push_back(text); };
    s.checkpoint.everyEvaluations = c.budget / 25;
    auto f = FunctionEvaluator::ofCost(c.f);
    const auto full = optimizerFrom(c.yaml)->minimize(f, s);
    ASSERT_GE(checkpoints.size(), 5u);
    for (std::size_t i = 0; i < checkpoints.size(); i += checkpoints.size() / 5) {
        auto r = settingsFor({}, c.budget);
        r.resume = Config::loadString(checkpoints[i], "checkpoint.yaml");
        auto g = FunctionEvaluator::ofCost(c.f);
        SCOPED_TRACE("checkpoint " + std::to_string(i));
        expectIdentical(full, optimizerFrom(c.yaml)->minimize(g, r));
    }
}

// The final checkpoint of a run stopped by its budget continues, with a larger
// budget, exactly as one run with the larger budget.
TEST_P(EachOptimizer, ResumeWithALargerBudgetEqualsOneLongerRun) {
    const Case& c = GetParam();
    std::string last;
    auto s = settingsFor(startFor(c), c.budget / 3);
    s.checkpoint.write = [&](const std::string& text) { last = text; };
    auto f = FunctionEvaluator::ofCost(c.f);
    const auto part = optimizerFrom(c.yaml)->minimize(f, s);
    EXPECT_EQ(part.reason, StopReason::MaxEvaluations);

    auto r = settingsFor({}, c.budget);
    r.resume = Config::loadString(last, "checkpoint.yaml");
    auto g = FunctionEvaluator::ofCost(c.f);
    const auto continued = optimizerFrom(c.yaml)->minimize(g, r);
    auto h = FunctionEvaluator::ofCost(c.f);
    expectIdentical(optimizerFrom(c.yaml)->minimize(h, settingsFor(startFor(c), c.budget)), continued);
}

INSTANTIATE_TEST_SUITE_P(Optimize, EachOptimizer, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.name; });

// ---------------------------------------------------------------- checkpoints

TEST(OptimizeCheckpoint, DoublesRoundTripExactly) {
    const Vec values{0.1, 1.0 / 3.0, -0.0, 5e-324, 2.2250738585072014e-308, 1.7976931348623157e308,
                     -123456.789e-10, std::nextafter(1.0, 2.0), HUGE_VAL, -HUGE_VAL};
    YAML::Emitter out;
    out << YAML::BeginMap << YAML::Key << "v" << YAML::Value;
    emitDoubles(out, values);
    out << YAML::EndMap;
    const Config c = Config::loadString(out.c_str(), "doubles.yaml");
    EXPECT_TRUE(sameBits(readDoubles(c["v"], values.size()), values));
    EXPECT_TRUE(std::isnan(readDouble(Config::loadString("x: nan", "n.yaml")["x"])));
    EXPECT_THROW(readDouble(Config::loadString("x: 1.5abc", "n.yaml")["x"]), InputError);
}

TEST(OptimizeCheckpoint, RngStateRoundTrips) {
    Rng a(42);
    for (int i = 0; i < 1000; ++i) a.normal();
    Rng b;
    b.load(a.save());
    for (int i = 0; i < 100; ++i) {
        EXPECT_TRUE(sameBits(a.normal(), b.normal()));
        EXPECT_TRUE(sameBits(a.uniform(), b.uniform()));
    }
    EXPECT_THROW(b.load("not a state"), std::invalid_argument);
}

TEST(OptimizeCheckpoint, AtomicWriteThroughAFileAndResume) {
    char dirTemplate[] = "/tmp/stride_ckpt_XXXXXX";
    ASSERT_NE(mkdtemp(dirTemplate), nullptr);
    const std::string path = std::string(dirTemplate) + "/run.checkpoint.yaml";
    auto s = settingsFor(Vec(5, 0.3), 600);
    s.checkpoint.write = [&](const std::string& text) { writeFileAtomically(path, text); };
    s.checkpoint.everyEvaluations = 100;
    CrashingEvaluator crashing(ellipsoid, 350);
    EXPECT_THROW(Cmaes().minimize(crashing, s), std::runtime_error);

    auto r = settingsFor(Vec(5, 0.3), 600);
    r.resume = Config::loadFile(path);
    auto f = FunctionEvaluator::ofCost(ellipsoid);
    const auto resumed = Cmaes().minimize(f, r);
    auto g = FunctionEvaluator::ofCost(ellipsoid);
    expectIdentical(Cmaes().minimize(g, settingsFor(Vec(5, 0.3), 600)), resumed);

    writeFileAtomically(path, "replaced\n");  // over an existing file
    std::ifstream in(path);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text, "replaced\n");
    std::remove(path.c_str());
    rmdir(dirTemplate);  // fails (and the test notices below) if a temporary file was left
    EXPECT_NE(access(dirTemplate, F_OK), 0);
    EXPECT_THROW(writeFileAtomically("/nonexistent-dir/x.yaml", "x"), FileWriteError);
}

TEST(OptimizeCheckpoint, ResumeChecksOptimizerOptionsAndDimension) {
    std::string last;
    auto s = settingsFor(Vec(4, 0.5), 200);
    s.checkpoint.write = [&](const std::string& text) { last = text; };
    auto f = FunctionEvaluator::ofCost(ellipsoid);
    optimizerFrom("type: cmaes\n")->minimize(f, s);

    auto r = settingsFor({}, 400);
    r.resume = Config::loadString(last, "ck.yaml");
    try {
        optimizerFrom("type: cmaes\nsigma0: 0.1\n")->minimize(f, r);
        FAIL() << "other options accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.key(), "options");
        EXPECT_EQ(e.file(), "ck.yaml");
    }
    try {
        optimizerFrom("type: simulated_annealing\n")->minimize(f, r);
        FAIL() << "other optimizer accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.key(), "optimizer");
    }
    r.start = Vec(5, 0.5);
    EXPECT_THROW(optimizerFrom("type: cmaes\n")->minimize(f, r), InputError);
    r.resume = Config::loadString("format: something else\n", "ck.yaml");
    EXPECT_THROW(optimizerFrom("type: cmaes\n")->minimize(f, r), InputError);
}

TEST(OptimizeProgress, CallbackReportsEvaluationsAndTimeLeft) {
    std::vector<Progress> reports;
    auto s = settingsFor(Vec(4, 0.5), 1000);
    s.progressEverySeconds = 0;  // every batch
    s.onProgress = [&](const Progress& p) { reports.push_back(p); };
    auto f = FunctionEvaluator::ofCost(ellipsoid);
    const auto r = Cmaes().minimize(f, s);
    ASSERT_GE(reports.size(), 2u);
    for (std::size_t i = 1; i < reports.size(); ++i) {
        EXPECT_GE(reports[i].evaluations, reports[i - 1].evaluations);
        EXPECT_LE(reports[i].bestCost, reports[i - 1].bestCost);
        EXPECT_GE(reports[i].secondsLeft, 0.0);  // the budget gives an estimate
    }
    EXPECT_EQ(reports.back().evaluations, r.evaluations);
    EXPECT_EQ(reports.back().bestCost, r.bestCost);
}

TEST(OptimizeProgress, InterruptStopsAfterTheCurrentBatch) {
    std::atomic<bool> stop{false};
    auto s = settingsFor(Vec(4, 0.5), 0);
    s.interrupt = &stop;
    int count = 0;
    auto f = FunctionEvaluator([&](const Vec& x) {
        Evaluation e;
        e.cost = rastrigin(x);
        if (++count == 500) stop = true;
        return e;
    });
    const auto r = optimizerFrom("type: simulated_annealing\n")->minimize(f, s);
    EXPECT_EQ(r.reason, StopReason::Interrupted);
    EXPECT_GE(r.evaluations, 500);
    EXPECT_LT(r.evaluations, 510);
}

// ---------------------------------------------------------------- options

namespace {
InputError inputErrorOf(const std::string& yaml) {
    try {
        optimizerFrom(yaml);
    } catch (const InputError& e) {
        return e;
    }
    ADD_FAILURE() << "no InputError for:\n" << yaml;
    return InputError("", 0, "", "");
}
}  // namespace

TEST(OptimizeOptions, UnknownOptimizerName) {
    const auto e = inputErrorOf("type: genetic\n");
    EXPECT_EQ(e.key(), "type");
    EXPECT_EQ(e.file(), "optimizer.yaml");
    EXPECT_NE(e.reason().find("cmaes"), std::string::npos) << e.reason();  // lists the known ones
}

TEST(OptimizeOptions, UnknownKey) {
    EXPECT_EQ(inputErrorOf("type: cmaes\npopulaton: 10\n").key(), "populaton");
    EXPECT_EQ(inputErrorOf("type: simulated_annealing\nT0: 10\n").line(), 2);
    EXPECT_EQ(inputErrorOf("type: nlopt\nalgorithm: LN_SBPLX\nmaxeval: 3\n").key(), "maxeval");
}

TEST(OptimizeOptions, NegativePopulation) {
    EXPECT_EQ(inputErrorOf("type: cmaes\npopulation: -4\n").key(), "population");
    EXPECT_EQ(inputErrorOf("type: cmaes\npopulation: 1\n").key(), "population");
    EXPECT_EQ(inputErrorOf("type: cmaes\npopulation: 4.5\n").key(), "population");
    EXPECT_EQ(inputErrorOf("type: nlopt\nalgorithm: GN_ISRES\npopulation: -1\n").key(), "population");
}

TEST(OptimizeOptions, BadValues) {
    EXPECT_EQ(inputErrorOf("type: simulated_annealing\nrt: 1.5\n").key(), "rt");
    EXPECT_EQ(inputErrorOf("type: simulated_annealing\nvm: [0.1, -0.2]\n").key(), "vm[1]");
    EXPECT_EQ(inputErrorOf("type: simulated_annealing\nns: 0\n").key(), "ns");
    EXPECT_EQ(inputErrorOf("type: cmaes\nsigma0: 0\n").key(), "sigma0");
    EXPECT_EQ(inputErrorOf("type: cmaes\nrestart_from: best\n").key(), "restart_from");
    EXPECT_EQ(inputErrorOf("type: nlopt\nalgorithm: LN_NOSUCH\n").key(), "algorithm");
    EXPECT_EQ(inputErrorOf("type: nlopt\nalgorithm: LD_NOSUCH\n").key(), "algorithm");
    EXPECT_EQ(inputErrorOf("type: nlopt\nalgorithm: LD_AUGLAG\n").key(), "local_algorithm");
    EXPECT_EQ(inputErrorOf("type: nlopt\n").key(), "algorithm");
    EXPECT_EQ(inputErrorOf("type: nlopt\nalgorithm: G_MLSL\n").key(), "local_algorithm");
    EXPECT_EQ(inputErrorOf("type: nlopt\nalgorithm: LN_SBPLX\nlocal_algorithm: LN_BOBYQA\n").key(),
              "local_algorithm");
}

// Errors found only once the dimension is known still name the file and key.
TEST(OptimizeOptions, StepListOfTheWrongLength) {
    auto sa = optimizerFrom("type: simulated_annealing\nvm: [0.1, 0.2]\n");
    auto f = FunctionEvaluator::ofCost(ellipsoid);
    try {
        sa->minimize(f, settingsFor(Vec(3, 0.5), 100));
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.key(), "vm");
        EXPECT_EQ(e.line(), 2);
    }
    EXPECT_THROW(sa->minimize(f, settingsFor(Vec{0.5, 1.5}, 100)), std::invalid_argument);
}
