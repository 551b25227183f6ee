#include "optimize/simulated_annealing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "optimize/checkpoint_io.h"
#include "optimize/option_reading.h"

namespace stride {

namespace {
// Goffe starts FSTAR at 1e20 (maximizing, -1e20); "never seen" for a minimizer.
constexpr double kNoCost = std::numeric_limits<double>::max();

std::string listText(const std::vector<double>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + formatDouble(v[i]);
    return s + "]";
}

const char* phaseName(int p) {
    static const char* names[] = {"start", "sweeps", "temperature_end", "done"};
    return names[p];
}
}  // namespace

SimulatedAnnealingOptions SimulatedAnnealingOptions::fromConfig(const Config& c) {
    c.allowOnly({"type", "ns", "nt", "t0", "rt", "vm", "c", "eps", "neps", "batch_size",
                 "min_improvement"});
    SimulatedAnnealingOptions o;
    o.ns = option::integerAtLeast(c, "ns", o.ns, 1);
    o.nt = option::integerAtLeast(c, "nt", o.nt, 0);
    o.t0 = option::positiveNumber(c, "t0", o.t0);
    o.rt = option::numberBetween(c, "rt", o.rt, 0.0, 1.0);
    o.vm = option::positiveNumbers(c, "vm", o.vm);
    o.c = option::positiveNumbers(c, "c", o.c, /*allowZero=*/true);
    o.eps = option::nonNegativeNumber(c, "eps", o.eps);
    o.neps = option::integerAtLeast(c, "neps", o.neps, 1);
    o.batchSize = option::integerAtLeast(c, "batch_size", o.batchSize, 0);
    o.minImprovement = c.has("min_improvement")
                           ? c.inRange("min_improvement", 0.0, 1.0)
                           : o.minImprovement;
    return o;
}

SimulatedAnnealing::SimulatedAnnealing(SimulatedAnnealingOptions options,
                                       std::optional<Config> origin)
    : options_(std::move(options)), origin_(std::move(origin)) {
    const auto& o = options_;
    if (o.ns < 1 || o.nt < 0 || !(o.t0 > 0) || !(o.rt > 0 && o.rt < 1) || o.vm.empty() ||
        o.c.empty() || !(o.eps >= 0) || o.neps < 1 || o.batchSize < 0 ||
        !(o.minImprovement >= 0 && o.minImprovement < 1))
        throw std::invalid_argument("SimulatedAnnealing: option out of range");
}

std::string SimulatedAnnealing::optionsText() const {
    const auto& o = options_;
    std::ostringstream s;
    s << "ns=" << o.ns << " nt=" << o.nt << " t0=" << formatDouble(o.t0)
      << " rt=" << formatDouble(o.rt) << " vm=" << listText(o.vm) << " c=" << listText(o.c)
      << " eps=" << formatDouble(o.eps) << " neps=" << o.neps << " batch_size=" << o.batchSize
      << " min_improvement=" << formatDouble(o.minImprovement);
    return s.str();
}

std::vector<double> SimulatedAnnealing::perVariable(const std::vector<double>& v,
                                                    const char* key) const {
    if (v.size() == 1) return std::vector<double>(n_, v[0]);
    if (v.size() == n_) return v;
    const std::string what = std::string("has ") + std::to_string(v.size()) +
                             " values; give one for all variables or " + std::to_string(n_);
    if (origin_) origin_->failAt(key, what);
    throw std::invalid_argument(std::string("SimulatedAnnealing: ") + key + " " + what);
}

void SimulatedAnnealing::begin(const std::vector<double>& start) {
    n_ = start.size();
    nt_ = options_.nt > 0 ? options_.nt : std::max<long>(100, 5 * static_cast<long>(n_));
    c_ = perVariable(options_.c, "c");
    vm_ = perVariable(options_.vm, "vm");
    for (double& v : vm_) v = std::min(v, 1.0);  // Goffe: never more than the box
    temperature_ = options_.t0;
    x_ = start;
    fKnown_ = false;
    acceptedMoves_.assign(n_, 0);
    nextVariable_ = 0;
    sweep_ = adjustments_ = temperatures_ = 0;
    fStar_.assign(static_cast<std::size_t>(options_.neps), kNoCost);
    finished_.clear();
    phase_ = Phase::Start;
}

std::size_t SimulatedAnnealing::movesInNextBatch() const {
    const std::size_t b = options_.batchSize > 0 ? static_cast<std::size_t>(options_.batchSize) : n_;
    return std::min(b, n_ - nextVariable_);  // a batch never crosses the end of a sweep
}

std::size_t SimulatedAnnealing::candidatesPerBatch(std::size_t dimension) const {
    // A batch's moves, plus the combined point of the last batch when it is re-evaluated.
    return (options_.batchSize > 0 ? static_cast<std::size_t>(options_.batchSize) : dimension) + 1;
}

std::size_t SimulatedAnnealing::nextBatchSize() const {
    switch (phase_) {
        case Phase::Start:
        case Phase::TemperatureEnd: return 1;
        case Phase::Sweeps: return (fKnown_ ? 0 : 1) + movesInNextBatch();
        case Phase::Done: return 0;
    }
    return 0;
}

void SimulatedAnnealing::ask(std::vector<std::vector<double>>& xs) {
    if (phase_ == Phase::Done) return;
    if (!fKnown_) xs.push_back(x_);  // the start point or a combined move
    if (phase_ != Phase::Sweeps) return;
    const std::size_t moves = movesInNextBatch();
    for (std::size_t k = 0; k < moves; ++k) {
        const std::size_t h = nextVariable_ + k;
        std::vector<double> xp = x_;
        xp[h] = x_[h] + (2.0 * rng().uniform() - 1.0) * vm_[h];
        if (xp[h] < 0.0 || xp[h] > 1.0) xp[h] = rng().uniform();  // Goffe: redraw inside
        xs.push_back(std::move(xp));
    }
}

void SimulatedAnnealing::noteCandidate(const std::vector<double>& x, double f) {
    if (f < fOpt_) {
        fOpt_ = f;
        xOpt_ = x;
    }
}

void SimulatedAnnealing::tell(const std::vector<std::vector<double>>& xs,
                              const std::vector<double>& costs) {
    std::size_t k = 0;
    if (!fKnown_) {
        f_ = costs[0];
        fKnown_ = true;
        k = 1;
        if (phase_ == Phase::Start) {
            xOpt_ = x_;
            fOpt_ = f_;
            fOptAtLastReduction_ = f_;
            fStar_[0] = f_;
            phase_ = Phase::Sweeps;
            return;
        }
        noteCandidate(x_, f_);
        if (phase_ == Phase::TemperatureEnd) {
            endTemperature();
            return;
        }
    }

    // Judge the moves in coordinate order, each against the batch's base point.
    const double fBase = f_;
    std::vector<double> xNew = x_;
    std::size_t accepted = 0;
    double fAccepted = 0;
    const std::size_t moves = xs.size() - k;
    for (std::size_t m = 0; m < moves; ++m, ++k) {
        const std::size_t h = nextVariable_ + m;
        const double fp = costs[k];
        // The uniform draw only for uphill moves, as in Goffe's code.
        const bool accept =
            fp <= fBase || rng().uniform() < std::exp((fBase - fp) / temperature_);
        if (accept) {
            ++acceptedMoves_[h];
            xNew[h] = xs[k][h];
            fAccepted = fp;
            ++accepted;
        }
        noteCandidate(xs[k], fp);
    }
    if (accepted > 0) x_ = std::move(xNew);
    if (accepted == 1) f_ = fAccepted;
    if (accepted > 1) fKnown_ = false;  // evaluated at the head of the next batch

    advance(moves);
}

void SimulatedAnnealing::advance(std::size_t moves) {
    nextVariable_ += moves;
    if (nextVariable_ < n_) return;
    nextVariable_ = 0;
    if (++sweep_ < options_.ns) return;
    sweep_ = 0;
    adjustStepLengths();
    if (++adjustments_ < nt_) return;
    adjustments_ = 0;
    // The stop rule needs the cost of the current point.
    phase_ = Phase::TemperatureEnd;
    if (fKnown_) endTemperature();
}

void SimulatedAnnealing::adjustStepLengths() {
    // Goffe: aim at accepting about half of the moves of each variable.
    const double ns = static_cast<double>(options_.ns);
    for (std::size_t i = 0; i < n_; ++i) {
        const double ratio = static_cast<double>(acceptedMoves_[i]) / ns;
        if (ratio > 0.6)
            vm_[i] *= 1.0 + c_[i] * (ratio - 0.6) / 0.4;
        else if (ratio < 0.4)
            vm_[i] /= 1.0 + c_[i] * ((0.4 - ratio) / 0.4);
        vm_[i] = std::min(vm_[i], 1.0);
        acceptedMoves_[i] = 0;
    }
}

void SimulatedAnnealing::endTemperature() {
    fStar_[0] = f_;
    bool quit = f_ - fOpt_ <= options_.eps;
    for (double fs : fStar_)
        if (std::fabs(f_ - fs) > options_.eps) quit = false;
    if (quit) {
        finished_ = "the last " + std::to_string(options_.neps) +
                    " temperatures ended within eps = " + formatDouble(options_.eps) +
                    " of the best cost";
    } else if (options_.minImprovement > 0 &&
               fOptAtLastReduction_ - fOpt_ <
                   options_.minImprovement * std::fabs(fOptAtLastReduction_)) {
        finished_ = "a temperature improved the best cost by less than " +
                    formatDouble(options_.minImprovement) + " of it";
    }
    if (!finished_.empty()) {
        x_ = xOpt_;
        f_ = fOpt_;
        phase_ = Phase::Done;
        return;
    }
    // Goffe: cool, remember this temperature's end, continue from the best point.
    temperature_ *= options_.rt;
    ++temperatures_;
    for (std::size_t i = fStar_.size() - 1; i > 0; --i) fStar_[i] = fStar_[i - 1];
    x_ = xOpt_;
    f_ = fOpt_;
    fKnown_ = true;
    fOptAtLastReduction_ = fOpt_;
    phase_ = Phase::Sweeps;
}

void SimulatedAnnealing::saveState(YAML::Emitter& out) const {
    out << YAML::Key << "phase" << YAML::Value << phaseName(static_cast<int>(phase_));
    out << YAML::Key << "nt" << YAML::Value;
    emitInt(out, nt_);
    out << YAML::Key << "temperature" << YAML::Value;
    emitDouble(out, temperature_);
    out << YAML::Key << "temperatures_done" << YAML::Value;
    emitInt(out, temperatures_);
    out << YAML::Key << "x" << YAML::Value;
    emitDoubles(out, x_);
    out << YAML::Key << "f" << YAML::Value;
    emitDouble(out, f_);
    out << YAML::Key << "f_known" << YAML::Value << fKnown_;
    out << YAML::Key << "vm" << YAML::Value;
    emitDoubles(out, vm_);
    out << YAML::Key << "accepted_moves" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (long a : acceptedMoves_) emitInt(out, a);
    out << YAML::EndSeq;
    out << YAML::Key << "next_variable" << YAML::Value;
    emitInt(out, static_cast<std::int64_t>(nextVariable_));
    out << YAML::Key << "sweep" << YAML::Value;
    emitInt(out, sweep_);
    out << YAML::Key << "adjustments" << YAML::Value;
    emitInt(out, adjustments_);
    out << YAML::Key << "f_star" << YAML::Value;
    emitDoubles(out, fStar_);
    out << YAML::Key << "x_opt" << YAML::Value;
    emitDoubles(out, xOpt_);
    out << YAML::Key << "f_opt" << YAML::Value;
    emitDouble(out, fOpt_);
    out << YAML::Key << "f_opt_at_last_reduction" << YAML::Value;
    emitDouble(out, fOptAtLastReduction_);
    out << YAML::Key << "finished" << YAML::Value << YAML::DoubleQuoted << finished_;
}

void SimulatedAnnealing::loadState(const Config& s, std::size_t dimension) {
    n_ = dimension;
    c_ = perVariable(options_.c, "c");
    const std::string phase = s.string("phase");
    int p = 0;
    while (p < 4 && phase != phaseName(p)) ++p;
    if (p == 4) s["phase"].fail("unknown phase '" + phase + "'");
    phase_ = static_cast<Phase>(p);
    nt_ = static_cast<long>(readInt(s["nt"]));
    temperature_ = readDouble(s["temperature"]);
    temperatures_ = static_cast<long>(readInt(s["temperatures_done"]));
    x_ = readDoubles(s["x"], n_);
    f_ = readDouble(s["f"]);
    fKnown_ = s.boolean("f_known");
    vm_ = readDoubles(s["vm"], n_);
    const Config acc = s["accepted_moves"];
    if (!acc.isSequence() || acc.size() != n_) acc.fail("expected " + std::to_string(n_) + " counts");
    acceptedMoves_.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) acceptedMoves_[i] = static_cast<long>(readInt(acc.at(i)));
    nextVariable_ = static_cast<std::size_t>(readInt(s["next_variable"]));
    if (nextVariable_ >= n_) s["next_variable"].fail("out of range");
    sweep_ = static_cast<long>(readInt(s["sweep"]));
    adjustments_ = static_cast<long>(readInt(s["adjustments"]));
    fStar_ = readDoubles(s["f_star"], static_cast<std::size_t>(options_.neps));
    xOpt_ = readDoubles(s["x_opt"]);
    fOpt_ = readDouble(s["f_opt"]);
    fOptAtLastReduction_ = readDouble(s["f_opt_at_last_reduction"]);
    finished_ = s.has("finished") ? s.string("finished") : std::string();
}

}  // namespace stride
