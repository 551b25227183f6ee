// Constraints of an experiment file's `constraints:` list: conditions on a
// simulated step that an optimizer with constraint support (NLopt's LD_SLSQP,
// LD_MMA, LD_CCSAQ, LD_AUGLAG, LN_COBYLA) holds as constraints, and every
// other optimizer sees as a smooth penalty (no cliff). One type per file in
// optimize/constraints/, registered under its YAML `type:`.
//
// Every constraint is a few scalar components, each normalized by its
// tolerance so that 1 means "one tolerance": an inequality c <= 0 or an
// equality c = 0. A band |e| <= tol is the two inequalities e/tol - 1 <= 0
// and -e/tol - 1 <= 0 (smooth, unlike |e|).
//
// The penalty (for optimizers without constraints) is
//     weight * (sum over inequalities of max(0, c)^2 + sum over equalities of c^2),
// continuously differentiable, zero on the feasible set.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "common/config.h"
#include "common/registry.h"
#include "optimize/cost_term.h"  // CostContext

namespace stride {

struct ConstraintComponent {
    std::string name;    // e.g. "periodicity.thigh_r.angle.upper"
    bool equality = false;
};

class Constraint {
public:
    // Reads `penalty_weight` (default 10).
    explicit Constraint(const Config& c);
    virtual ~Constraint() = default;

    virtual std::string name() const = 0;
    // The components, fixed by the options (the same for every candidate).
    virtual std::vector<ConstraintComponent> components() const = 0;
    // One value per component for a completed step, in components() order.
    virtual void values(const CostContext& c, std::vector<double>& out) const = 0;

    double penaltyWeight() const { return penaltyWeight_; }

protected:
    static std::vector<std::string> withCommonKeys(std::vector<std::string> keys);
    // The band |e| <= tolerance as two normalized inequalities (names .upper, .lower).
    static void addBand(const std::string& name, std::vector<ConstraintComponent>& out);
    static void bandValues(double e, double tolerance, std::vector<double>& out);
    // |e| <= tolerance as a band, or e = 0 (an equality) when the tolerance is 0.
    static void addBandOrEquality(const std::string& name, double tolerance, std::vector<ConstraintComponent>& out);
    static void bandOrEqualityValues(double e, double tolerance, std::vector<double>& out);

private:
    double penaltyWeight_ = 10;
};

using ConstraintFactory = std::unique_ptr<Constraint>(const Config& c);
using ConstraintRegistry = Registry<ConstraintFactory>;

inline void registerConstraint(const std::string& type, ConstraintRegistry::Factory f) {
    ConstraintRegistry::instance().add(type, std::move(f));
}
void registerBuiltinConstraints();                        // once; thread-safe
std::unique_ptr<Constraint> makeConstraint(const Config& c);  // InputError on unknown type

// The constraints of one experiment, evaluated together.
class ConstraintSet {
public:
    ConstraintSet() = default;
    explicit ConstraintSet(const std::vector<Config>& list);
    bool empty() const { return constraints_.empty(); }
    const std::vector<ConstraintComponent>& components() const { return components_; }
    // The values of every component, split into equalities and inequalities
    // (each in components() order), and the penalty for these values.
    void evaluate(const CostContext& c, std::vector<double>& equalities, std::vector<double>& inequalities,
                  double& penalty) const;
    // The values a failed step gets: every component `violation` tolerances out.
    void failed(std::vector<double>& equalities, std::vector<double>& inequalities, double violation) const;

private:
    std::vector<std::unique_ptr<Constraint>> constraints_;
    std::vector<ConstraintComponent> components_;
    std::vector<std::size_t> owner_;  // per component: index in constraints_
};

}  // namespace stride
