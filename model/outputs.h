// What a force element reports: named scalar outputs, sampled by the
// simulation into outputs.sto. Values are read from a State realized to
// Stage::Dynamics (the element computes them in calcForce and caches them).
#pragma once
#include "model/simbody_build_check.h"
#include <Simbody.h>

#include <string>
#include <vector>

namespace stride {

class OutputSource {
public:
    virtual ~OutputSource() = default;
    // Append this element's output names (OpenSim style: "<element>.<quantity>").
    virtual void outputNames(std::vector<std::string>& names) const = 0;
    // Append the values, in the order of outputNames.
    virtual void outputValues(const SimTK::State& s, std::vector<double>& values) const = 0;
};

// A passive joint element reports its moments: the eps_pas penalty integrates
// their squares. Units N m, one per joint the element acts on.
class PassiveMomentSource {
public:
    virtual ~PassiveMomentSource() = default;
    virtual void passiveMomentNames(std::vector<std::string>& names) const = 0;
    virtual void passiveMoments(const SimTK::State& s, std::vector<double>& moments) const = 0;
};

}  // namespace stride
