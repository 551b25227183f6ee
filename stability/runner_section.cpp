#include "stability/runner_section.h"

#include <cmath>

#include "simulate/step.h"

namespace stride::stability {

namespace {

// "hip_r" -> "hip_l" and back; "" for a name without a side.
std::string otherSide(const std::string& name) {
    if (name.size() < 2 || name[name.size() - 2] != '_') return "";
    const char side = name.back();
    if (side != 'r' && side != 'l') return "";
    return name.substr(0, name.size() - 1) + (side == 'r' ? "l" : "r");
}

bool allFinite(const SimTK::Vector& v) {
    for (int i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i])) return false;
    return true;
}

}  // namespace

RunnerSection::RunnerSection(const RunnerModel& model, const ControlValues& controls, SectionStates states)
    : model_(model), states_(states), template_(model.defaultState()) {
    model_.controls().upd(template_) = controls;
    template_.setTime(0);
    model_.system().realize(template_, SimTK::Stage::Instance);

    const auto& coords = model_.coordinates();
    const int tx = coords[1].q, ty = coords[2].q;
    for (const auto& c : coords) {
        if (c.q == tx || c.q == ty) continue;
        variables_.push_back({SectionVariable::Kind::Q, static_cast<int>(c.q), "q." + c.name,
                              c.isAngle ? "rad" : "m", 1.0});
    }
    // Speeds: about 10 rad/s of joint speed and 1 m/s of trunk speed are the
    // sizes found in running (Miller 2011's joint speeds reach 10-20 rad/s).
    for (const auto& c : coords)
        variables_.push_back({SectionVariable::Kind::U, static_cast<int>(c.u), "u." + c.name,
                              c.isAngle ? "rad/s" : "m/s", c.isAngle ? 10.0 : 1.0});
    const auto& muscles = model_.muscles();
    if (states_ == SectionStates::All) {
        for (std::size_t i = 0; i < muscles.size(); ++i)
            variables_.push_back({SectionVariable::Kind::Activation, static_cast<int>(i),
                                  "activation." + muscles[i]->name(), "1", 1.0});
        for (std::size_t i = 0; i < muscles.size(); ++i)
            variables_.push_back({SectionVariable::Kind::FiberLength, static_cast<int>(i),
                                  "fiber_length." + muscles[i]->name(), "m", muscles[i]->optimalFiberLength()});
    } else {
        for (const Muscle* m : muscles) periodicActivation_.push_back(periodicInitialActivation(*m, controls));
    }

    for (const auto& c : coords) {
        const std::string twin = otherSide(c.name);
        int k = static_cast<int>(c.q);
        if (!twin.empty()) {
            try {
                k = static_cast<int>(model_.coordinate(twin).q);
            } catch (const std::out_of_range&) {
                throw std::invalid_argument("RunnerSection: coordinate " + c.name + " has no mirror " + twin);
            }
        }
        coordinateTwin_.push_back(k);
    }
    for (const Muscle* m : muscles) {
        int twin = -1;
        for (std::size_t j = 0; j < muscles.size(); ++j)
            if (muscles[j]->group() == m->group() && muscles[j]->side() != m->side()) twin = static_cast<int>(j);
        if (twin < 0) throw std::invalid_argument("RunnerSection: muscle " + m->name() + " has no mirror");
        muscleTwin_.push_back(twin);
    }
}

std::vector<std::string> RunnerSection::names() const {
    std::vector<std::string> out;
    for (const auto& v : variables_) out.push_back(v.name);
    return out;
}

Vector RunnerSection::scales() const {
    Vector out;
    for (const auto& v : variables_) out.push_back(v.scale);
    return out;
}

int RunnerSection::find(const std::string& name) const {
    for (std::size_t i = 0; i < variables_.size(); ++i)
        if (variables_[i].name == name) return static_cast<int>(i);
    return -1;
}

Vector RunnerSection::reduce(const SimTK::State& s) const {
    Vector x;
    x.reserve(variables_.size());
    const auto& muscles = model_.muscles();
    for (const auto& v : variables_) {
        switch (v.kind) {
            case SectionVariable::Kind::Q: x.push_back(s.getQ()[v.index]); break;
            case SectionVariable::Kind::U: x.push_back(s.getU()[v.index]); break;
            case SectionVariable::Kind::Activation: x.push_back(muscles[v.index]->activation(s)); break;
            case SectionVariable::Kind::FiberLength: x.push_back(muscles[v.index]->fiberLength(s)); break;
        }
    }
    return x;
}

SimTK::State RunnerSection::expand(const Vector& x) const {
    if (x.size() != variables_.size())
        throw MapFailure("section: " + std::to_string(x.size()) + " values for " +
                         std::to_string(variables_.size()) + " variables");
    const SimTK::MultibodySystem& sys = model_.system();
    SimTK::State s = template_;
    s.setTime(0);
    s.updQ() = 0;
    s.updU() = 0;
    const auto& muscles = model_.muscles();
    for (std::size_t i = 0; i < variables_.size(); ++i) {
        const SectionVariable& v = variables_[i];
        switch (v.kind) {
            case SectionVariable::Kind::Q: s.updQ()[v.index] = x[i]; break;
            case SectionVariable::Kind::U: s.updU()[v.index] = x[i]; break;
            case SectionVariable::Kind::Activation: muscles[v.index]->setActivation(s, x[i]); break;
            case SectionVariable::Kind::FiberLength: muscles[v.index]->setFiberLength(s, x[i]); break;
        }
    }
    if (!allFinite(s.getQ()) || !allFinite(s.getU())) throw MapFailure("section: non-finite coordinates or speeds");
    // The section condition: the right foot's lowest point touches the ground
    // (the height is linear in trunk_y, so one correction places it exactly).
    const int ty = model_.coordinates()[2].q;
    if (const FootGroundContact* right = model_.foot("r")) {
        sys.realize(s, SimTK::Stage::Position);
        s.updQ()[ty] = -right->lowestPointHeight(s);
    }
    if (states_ == SectionStates::Mechanical) {
        for (std::size_t i = 0; i < muscles.size(); ++i) muscles[i]->setActivation(s, periodicActivation_[i]);
        sys.realize(s, SimTK::Stage::Position);
        for (const Muscle* m : muscles) {
            const double lce = m->isometricFiberLength(s, m->activation(s));
            if (!std::isfinite(lce))
                throw MapFailure("section: muscle " + m->name() + " has no isometric equilibrium at this state");
            m->setFiberLength(s, lce);
        }
    }
    if (!allFinite(s.getY())) throw MapFailure("section: non-finite state");
    sys.realize(s, SimTK::Stage::Position);
    return s;
}

SimTK::State RunnerSection::mirrored(const SimTK::State& s) const {
    SimTK::State m = s;
    const auto& coords = model_.coordinates();
    for (std::size_t i = 0; i < coords.size(); ++i) {
        const auto& twin = coords[coordinateTwin_[i]];
        m.updQ()[coords[i].q] = s.getQ()[twin.q];
        m.updU()[coords[i].u] = s.getU()[twin.u];
    }
    const auto& muscles = model_.muscles();
    for (std::size_t i = 0; i < muscles.size(); ++i) {
        const Muscle* twin = muscles[muscleTwin_[i]];
        muscles[i]->setActivation(m, twin->activation(s));
        muscles[i]->setFiberLength(m, twin->fiberLength(s));
    }
    return m;
}

double RunnerSection::footHeight(const SimTK::State& s, const std::string& side) const {
    const FootGroundContact* foot = model_.foot(side);
    if (!foot) throw std::invalid_argument("the model has no foot contact on side " + side);
    model_.system().realize(s, SimTK::Stage::Position);
    return foot->lowestPointHeight(s);
}

}  // namespace stride::stability
