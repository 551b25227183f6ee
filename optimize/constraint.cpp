#include "optimize/constraint.h"

#include <cmath>
#include <mutex>

namespace stride {

Constraint::Constraint(const Config& c) {
    if (c.has("penalty_weight")) penaltyWeight_ = c.nonNegative("penalty_weight");
}

std::vector<std::string> Constraint::withCommonKeys(std::vector<std::string> keys) {
    keys.insert(keys.end(), {"type", "penalty_weight"});
    return keys;
}

void Constraint::addBand(const std::string& name, std::vector<ConstraintComponent>& out) {
    out.push_back({name + ".upper", false});
    out.push_back({name + ".lower", false});
}

void Constraint::bandValues(double e, double tolerance, std::vector<double>& out) {
    out.push_back(e / tolerance - 1);
    out.push_back(-e / tolerance - 1);
}

void Constraint::addBandOrEquality(const std::string& name, double tolerance,
                                   std::vector<ConstraintComponent>& out) {
    if (tolerance > 0) addBand(name, out);
    else out.push_back({name, true});
}

void Constraint::bandOrEqualityValues(double e, double tolerance, std::vector<double>& out) {
    if (tolerance > 0) bandValues(e, tolerance, out);
    else out.push_back(e);
}

// Defined in optimize/constraints/*.cpp.
void registerPeriodicityConstraint();
void registerVerticalPeriodicityConstraint();
void registerGrfImpulseConstraint();
void registerSpeedConstraint();

void registerBuiltinConstraints() {
    static std::once_flag once;
    std::call_once(once, [] {
        registerPeriodicityConstraint();
        registerVerticalPeriodicityConstraint();
        registerGrfImpulseConstraint();
        registerSpeedConstraint();
    });
}

std::unique_ptr<Constraint> makeConstraint(const Config& c) {
    registerBuiltinConstraints();
    if (!c.isMap()) c.fail("a constraint is a map with a `type:`");
    const std::string type = c.string("type");
    const auto* f = ConstraintRegistry::instance().find(type);
    if (!f) {
        std::string known;
        for (const auto& t : ConstraintRegistry::instance().types()) known += (known.empty() ? "" : ", ") + t;
        c["type"].fail("unknown constraint '" + type + "' (known: " + known + ")");
    }
    return (*f)(c);
}

ConstraintSet::ConstraintSet(const std::vector<Config>& list) {
    for (const Config& c : list) {
        constraints_.push_back(makeConstraint(c));
        for (const ConstraintComponent& k : constraints_.back()->components()) {
            components_.push_back(k);
            owner_.push_back(constraints_.size() - 1);
        }
    }
}

void ConstraintSet::evaluate(const CostContext& c, std::vector<double>& equalities,
                             std::vector<double>& inequalities, double& penalty) const {
    equalities.clear();
    inequalities.clear();
    penalty = 0;
    std::vector<double> v;
    std::size_t k = 0;
    for (const auto& con : constraints_) {
        v.clear();
        con->values(c, v);
        const std::size_t count = con->components().size();
        if (v.size() != count) throw std::logic_error("constraint " + con->name() + " gave the wrong count");
        for (std::size_t i = 0; i < count; ++i, ++k) {
            const double x = std::isfinite(v[i]) ? v[i] : 1e3;  // a failed measure is a violation
            if (components_[k].equality) {
                equalities.push_back(x);
                penalty += con->penaltyWeight() * x * x;
            } else {
                inequalities.push_back(x);
                if (x > 0) penalty += con->penaltyWeight() * x * x;
            }
        }
    }
}

void ConstraintSet::failed(std::vector<double>& equalities, std::vector<double>& inequalities,
                           double violation) const {
    equalities.clear();
    inequalities.clear();
    for (const auto& k : components_) (k.equality ? equalities : inequalities).push_back(violation);
}

}  // namespace stride
