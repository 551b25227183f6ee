#include "simulate/compare.h"

#include <cmath>
#include <stdexcept>

namespace stride {

namespace {

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

double rms(const std::vector<double>& a, const std::vector<double>& b) {
    double sum = 0;
    for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
    return a.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(a.size()));
}

double relative(double a, double ref) { return std::fabs(a - ref) / std::fabs(ref); }

}  // namespace

StrideDifference compareStrides(const StrideTable& a, const Measures& ma, const StrideTable& ref,
                                const Measures& mref) {
    if (a.names != ref.names || a.pct.size() != ref.pct.size())
        throw std::invalid_argument("compareStrides: the stride tables have different columns");
    StrideDifference d;
    for (std::size_t c = 0; c < ref.names.size(); ++c) {
        const std::string& name = ref.names[c];
        const double e = rms(a.columns[c], ref.columns[c]);
        if (endsWith(name, "_deg") && !(e <= d.maxAngleRmsDeg)) {
            d.maxAngleRmsDeg = e;
            d.worstAngle = name;
        } else if (name.rfind("GRF_", 0) == 0 && !(e <= d.maxGrfRmsBW)) {
            d.maxGrfRmsBW = e;
            d.worstGrf = name;
        }
    }
    d.speedRelative = relative(ma.speed, mref.speed);
    d.strideLengthRelative = relative(ma.strideLength, mref.strideLength);
    d.cotRelative = relative(ma.costOfTransport, mref.costOfTransport);
    return d;
}

}  // namespace stride
