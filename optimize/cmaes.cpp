#include "optimize/cmaes.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "optimize/checkpoint_io.h"
#include "optimize/option_reading.h"

namespace stride {

namespace {
std::vector<double> toStd(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

Eigen::VectorXd toEigen(const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

void emitVector(YAML::Emitter& out, const char* key, const Eigen::VectorXd& v) {
    out << YAML::Key << key << YAML::Value;
    emitDoubles(out, toStd(v));
}

void emitMatrix(YAML::Emitter& out, const char* key, const Eigen::MatrixXd& m) {
    out << YAML::Key << key << YAML::Value << YAML::BeginSeq;
    for (Eigen::Index i = 0; i < m.rows(); ++i) emitDoubles(out, toStd(m.row(i).transpose()));
    out << YAML::EndSeq;
}

Eigen::VectorXd readVector(const Config& c, std::size_t n) { return toEigen(readDoubles(c, n)); }

Eigen::MatrixXd readMatrix(const Config& c, std::size_t n) {
    if (!c.isSequence() || c.size() != n) c.fail("expected " + std::to_string(n) + " rows");
    Eigen::MatrixXd m(n, n);
    for (std::size_t i = 0; i < n; ++i) m.row(static_cast<Eigen::Index>(i)) = readVector(c.at(i), n);
    return m;
}

// Copy the lower triangle onto the upper one: the updates are symmetric in
// exact arithmetic only.
void symmetrize(Eigen::MatrixXd& m) {
    for (Eigen::Index j = 1; j < m.cols(); ++j)
        for (Eigen::Index i = 0; i < j; ++i) m(i, j) = m(j, i);
}
}  // namespace

CmaesOptions CmaesOptions::fromConfig(const Config& c) {
    c.allowOnly({"type", "sigma0", "population", "restarts", "population_increase",
                 "restart_from", "tol_fun", "tol_x", "max_condition"});
    CmaesOptions o;
    o.sigma0 = option::positiveNumber(c, "sigma0", o.sigma0);
    o.population = option::integerAtLeast(c, "population", o.population, 2);
    o.restarts = option::integerAtLeast(c, "restarts", o.restarts, 0);
    if (c.has("population_increase")) {
        o.populationIncrease = c.number("population_increase");
        if (!(o.populationIncrease >= 1.0 && o.populationIncrease <= 100.0))
            c["population_increase"].fail("must lie in [1, 100]");
    }
    o.restartFrom = option::choice(c, "restart_from", o.restartFrom, {"random", "start"});
    o.tolFun = option::nonNegativeNumber(c, "tol_fun", o.tolFun);
    o.tolX = option::nonNegativeNumber(c, "tol_x", o.tolX);
    o.maxCondition = option::positiveNumber(c, "max_condition", o.maxCondition);
    return o;
}

Cmaes::Cmaes(CmaesOptions options) : options_(std::move(options)) {
    const auto& o = options_;
    if (!(o.sigma0 > 0) || (o.population != 0 && o.population < 2) || o.restarts < 0 ||
        !(o.populationIncrease >= 1) || (o.restartFrom != "random" && o.restartFrom != "start") ||
        !(o.tolFun >= 0) || !(o.tolX >= 0) || !(o.maxCondition > 0))
        throw std::invalid_argument("Cmaes: option out of range");
}

std::string Cmaes::optionsText() const {
    const auto& o = options_;
    std::ostringstream s;
    s << "sigma0=" << formatDouble(o.sigma0) << " population=" << o.population
      << " restarts=" << o.restarts << " population_increase=" << formatDouble(o.populationIncrease)
      << " restart_from=" << o.restartFrom << " tol_fun=" << formatDouble(o.tolFun)
      << " tol_x=" << formatDouble(o.tolX) << " max_condition=" << formatDouble(o.maxCondition);
    return s.str();
}

double Cmaes::mirror(double v) {
    double t = std::fmod(v, 2.0);  // exact
    if (t < 0) t += 2.0;
    return t <= 1.0 ? t : 2.0 - t;
}

void Cmaes::setStrategyParameters() {
    const double n = static_cast<double>(n_);
    mu_ = lambda_ / 2;
    weights_.resize(static_cast<Eigen::Index>(mu_));
    for (std::size_t i = 0; i < mu_; ++i)
        weights_[static_cast<Eigen::Index>(i)] =
            std::log((static_cast<double>(lambda_) + 1.0) / 2.0) - std::log(static_cast<double>(i + 1));
    weights_ /= weights_.sum();
    mueff_ = 1.0 / weights_.squaredNorm();
    cc_ = (4.0 + mueff_ / n) / (n + 4.0 + 2.0 * mueff_ / n);
    cs_ = (mueff_ + 2.0) / (n + mueff_ + 5.0);
    c1_ = 2.0 / ((n + 1.3) * (n + 1.3) + mueff_);
    cmu_ = std::min(1.0 - c1_, 2.0 * (mueff_ - 2.0 + 1.0 / mueff_) / ((n + 2.0) * (n + 2.0) + mueff_));
    damps_ = 1.0 + 2.0 * std::max(0.0, std::sqrt((mueff_ - 1.0) / (n + 1.0)) - 1.0) + cs_;
    chiN_ = std::sqrt(n) * (1.0 - 1.0 / (4.0 * n) + 1.0 / (21.0 * n * n));
    historyLength_ = 10 + static_cast<std::size_t>(std::ceil(30.0 * n / static_cast<double>(lambda_)));
}

void Cmaes::startRun(const Eigen::VectorXd& mean) {
    const auto n = static_cast<Eigen::Index>(n_);
    mean_ = mean;
    sigma_ = options_.sigma0;
    pc_ = Eigen::VectorXd::Zero(n);
    ps_ = Eigen::VectorXd::Zero(n);
    C_ = Eigen::MatrixXd::Identity(n, n);
    B_ = Eigen::MatrixXd::Identity(n, n);
    D_ = Eigen::VectorXd::Ones(n);
    generation_ = 0;
    eigenGeneration_ = 0;
    bestHistory_.clear();
}

void Cmaes::begin(const std::vector<double>& start) {
    n_ = start.size();
    start_ = start;
    lambda_ = options_.population > 0
                  ? static_cast<std::size_t>(options_.population)
                  : 4 + static_cast<std::size_t>(std::floor(3.0 * std::log(static_cast<double>(n_))));
    setStrategyParameters();
    startRun(toEigen(start));
    restartsDone_ = 0;
    lastStop_.clear();
    finished_.clear();
    evaluateStart_ = true;
}

std::size_t Cmaes::candidatesPerBatch(std::size_t dimension) const {
    if (options_.population > 0) return static_cast<std::size_t>(options_.population);
    const double n = static_cast<double>(std::max<std::size_t>(1, dimension));
    return 4 + static_cast<std::size_t>(std::floor(3.0 * std::log(n)));
}

std::size_t Cmaes::firstBatchSize(std::size_t dimension) const { return candidatesPerBatch(dimension) + 1; }

std::size_t Cmaes::nextBatchSize() const {
    return finished_.empty() ? lambda_ + (evaluateStart_ ? 1 : 0) : 0;
}

void Cmaes::ask(std::vector<std::vector<double>>& xs) {
    const auto n = static_cast<Eigen::Index>(n_);
    samples_.resize(lambda_);
    Eigen::VectorXd z(n);
    for (std::size_t k = 0; k < lambda_; ++k) {
        for (Eigen::Index i = 0; i < n; ++i) z[i] = rng().normal();
        samples_[k] = mean_ + sigma_ * (B_ * D_.cwiseProduct(z));
        std::vector<double> x(n_);
        for (std::size_t i = 0; i < n_; ++i) x[i] = mirror(samples_[k][static_cast<Eigen::Index>(i)]);
        xs.push_back(std::move(x));
    }
    if (evaluateStart_) xs.push_back(start_);
}

void Cmaes::decompose() {
    symmetrize(C_);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(C_);
    if (eig.info() != Eigen::Success) throw std::runtime_error("CMA-ES: eigendecomposition failed");
    B_ = eig.eigenvectors();
    // Round-off can make tiny eigenvalues negative; the condition rule stops
    // long before this floor matters.
    const double floor = eig.eigenvalues().maxCoeff() * 1e-20;
    D_ = eig.eigenvalues().cwiseMax(floor).cwiseSqrt();
    eigenGeneration_ = generation_;
}

void Cmaes::tell(const std::vector<std::vector<double>>& /*xs*/, const std::vector<double>& costs) {
    evaluateStart_ = false;  // costs[lambda_], if any, is the start's: recorded, not ranked
    // Rank by cost, ties by index, so the order is fully determined.
    std::vector<std::size_t> order(lambda_);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return costs[a] < costs[b]; });
    std::vector<double> sorted(lambda_);
    for (std::size_t k = 0; k < lambda_; ++k) sorted[k] = costs[order[k]];

    const auto n = static_cast<Eigen::Index>(n_);
    const auto mu = static_cast<Eigen::Index>(mu_);
    const Eigen::VectorXd oldMean = mean_;
    Eigen::MatrixXd steps(n, mu);  // selected steps, in units of sigma
    for (Eigen::Index i = 0; i < mu; ++i)
        steps.col(i) = (samples_[order[static_cast<std::size_t>(i)]] - oldMean) / sigma_;
    const Eigen::VectorXd meanStep = steps * weights_;
    mean_ = oldMean + sigma_ * meanStep;

    // CSA path, with C^(-1/2) = B D^-1 B^T.
    const Eigen::VectorXd whitened = B_ * D_.cwiseInverse().cwiseProduct(B_.transpose() * meanStep);
    ps_ = (1.0 - cs_) * ps_ + std::sqrt(cs_ * (2.0 - cs_) * mueff_) * whitened;
    ++generation_;
    const double psNorm = ps_.norm();
    const bool hsig = psNorm / std::sqrt(1.0 - std::pow(1.0 - cs_, 2.0 * static_cast<double>(generation_))) /
                          chiN_ <
                      1.4 + 2.0 / (static_cast<double>(n_) + 1.0);
    pc_ = (1.0 - cc_) * pc_ + (hsig ? std::sqrt(cc_ * (2.0 - cc_) * mueff_) : 0.0) * meanStep;

    // Rank-one and rank-mu updates.
    const double stall = hsig ? 0.0 : cc_ * (2.0 - cc_);
    C_ = (1.0 - c1_ - cmu_ + c1_ * stall) * C_ + c1_ * (pc_ * pc_.transpose()) +
         cmu_ * (steps * weights_.asDiagonal() * steps.transpose());
    symmetrize(C_);

    sigma_ *= std::exp((cs_ / damps_) * (psNorm / chiN_ - 1.0));
    const std::size_t q = static_cast<std::size_t>(std::ceil(0.7 * static_cast<double>(lambda_))) - 1;
    if (sorted[0] == sorted[q]) sigma_ *= std::exp(0.2 + cs_ / damps_);  // flat: look further

    if (static_cast<double>(generation_ - eigenGeneration_) >
        1.0 / ((c1_ + cmu_) * static_cast<double>(n_) * 10.0))
        decompose();

    bestHistory_.push_back(sorted[0]);
    if (bestHistory_.size() > historyLength_)
        bestHistory_.erase(bestHistory_.begin(),
                           bestHistory_.begin() + static_cast<long>(bestHistory_.size() - historyLength_));

    const std::string stop = stopRule(sorted);
    if (stop.empty()) return;
    if (restartsDone_ < options_.restarts) {
        ++restartsDone_;
        lastStop_ = stop;
        lambda_ = std::max<std::size_t>(
            2, static_cast<std::size_t>(std::floor(static_cast<double>(lambda_) * options_.populationIncrease)));
        setStrategyParameters();
        Eigen::VectorXd mean(n);
        if (options_.restartFrom == "start") {
            mean = toEigen(start_);
        } else {
            for (Eigen::Index i = 0; i < n; ++i) mean[i] = rng().uniform();
        }
        startRun(mean);
    } else {
        finished_ = stop + (restartsDone_ > 0 ? " (after " + std::to_string(restartsDone_) + " restarts)" : "");
    }
}

std::string Cmaes::stopRule(const std::vector<double>& sorted) const {
    if (bestHistory_.size() >= historyLength_) {
        const auto [lo, hi] = std::minmax_element(bestHistory_.begin(), bestHistory_.end());
        const double range = std::max(*hi, sorted.back()) - std::min(*lo, sorted.front());
        if (range < options_.tolFun) return "tol_fun: the costs vary by less than " + formatDouble(options_.tolFun);
    }
    double spread = 0;
    for (std::size_t i = 0; i < n_; ++i) {
        const auto k = static_cast<Eigen::Index>(i);
        spread = std::max({spread, std::fabs(pc_[k]), std::sqrt(C_(k, k))});
    }
    if (sigma_ * spread < options_.tolX) return "tol_x: the steps are below " + formatDouble(options_.tolX);
    const double dMax = D_.maxCoeff(), dMin = D_.minCoeff();
    if ((dMax / dMin) * (dMax / dMin) > options_.maxCondition)
        return "max_condition: the condition of C exceeds " + formatDouble(options_.maxCondition);
    const auto axis = static_cast<Eigen::Index>(static_cast<std::size_t>(generation_) % n_);
    if ((mean_ + 0.1 * sigma_ * D_[axis] * B_.col(axis)) == mean_)
        return "no_effect_axis: a principal axis no longer moves the mean";
    for (Eigen::Index i = 0; i < mean_.size(); ++i)
        if (mean_[i] + 0.2 * sigma_ * std::sqrt(C_(i, i)) == mean_[i])
            return "no_effect_coord: a coordinate no longer moves the mean";
    if (sigma_ * dMax > 1e3) return "sigma_too_large: the distribution is far wider than the box";
    return "";
}

void Cmaes::saveState(YAML::Emitter& out) const {
    out << YAML::Key << "lambda" << YAML::Value;
    emitInt(out, static_cast<std::int64_t>(lambda_));
    out << YAML::Key << "restarts_done" << YAML::Value;
    emitInt(out, restartsDone_);
    out << YAML::Key << "generation" << YAML::Value;
    emitInt(out, generation_);
    out << YAML::Key << "eigen_generation" << YAML::Value;
    emitInt(out, eigenGeneration_);
    out << YAML::Key << "sigma" << YAML::Value;
    emitDouble(out, sigma_);
    out << YAML::Key << "start" << YAML::Value;
    emitDoubles(out, start_);
    emitVector(out, "mean", mean_);
    emitVector(out, "pc", pc_);
    emitVector(out, "ps", ps_);
    emitVector(out, "d", D_);
    out << YAML::Key << "best_history" << YAML::Value;
    emitDoubles(out, bestHistory_);
    out << YAML::Key << "last_stop" << YAML::Value << YAML::DoubleQuoted << lastStop_;
    out << YAML::Key << "finished" << YAML::Value << YAML::DoubleQuoted << finished_;
    emitMatrix(out, "c", C_);
    emitMatrix(out, "b", B_);
}

void Cmaes::loadState(const Config& s, std::size_t dimension) {
    n_ = dimension;
    const std::int64_t lambda = readInt(s["lambda"]);
    if (lambda < 2) s["lambda"].fail("must be >= 2");
    lambda_ = static_cast<std::size_t>(lambda);
    setStrategyParameters();
    restartsDone_ = static_cast<long>(readInt(s["restarts_done"]));
    generation_ = static_cast<long>(readInt(s["generation"]));
    eigenGeneration_ = static_cast<long>(readInt(s["eigen_generation"]));
    sigma_ = readDouble(s["sigma"]);
    start_ = readDoubles(s["start"], n_);
    mean_ = readVector(s["mean"], n_);
    pc_ = readVector(s["pc"], n_);
    ps_ = readVector(s["ps"], n_);
    D_ = readVector(s["d"], n_);
    bestHistory_ = readDoubles(s["best_history"]);
    lastStop_ = s.has("last_stop") ? s.string("last_stop") : std::string();
    finished_ = s.has("finished") ? s.string("finished") : std::string();
    C_ = readMatrix(s["c"], n_);
    B_ = readMatrix(s["b"], n_);
    samples_.clear();
}

}  // namespace stride
