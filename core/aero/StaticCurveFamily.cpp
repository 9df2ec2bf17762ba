#include "core/aero/StaticCurveFamily.h"

#include "core/common/Error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flutter::aero {

const MachCurves& StaticCurveFamily::nearest(double mach) const {
    if (members.empty())
        throw InputError("curve_family " + name, "no members", "needs at least one curve set");
    requireFinite("mach", mach);
    const MachCurves* best = &members.front();
    double bestDistance = std::numeric_limits<double>::infinity();
    for (const auto& m : members) {
        if (!std::isfinite(m.mach)) return m;
        const double d = std::abs(m.mach - mach);
        if (d < bestDistance) {
            bestDistance = d;
            best = &m;
        }
    }
    return *best;
}

StaticCurveFamily singleSetFamily(const StaticCurveSet& set) {
    StaticCurveFamily f;
    f.name = set.name;
    f.description = set.description;
    MachCurves m;
    m.mach = std::numeric_limits<double>::quiet_NaN();
    m.reynolds = std::numeric_limits<double>::quiet_NaN();
    m.curves = set;
    f.members.push_back(m);
    return f;
}

std::vector<std::vector<AirfoilFrame>> groupByMach(const std::vector<AirfoilFrame>& qs,
                                                   double tol) {
    if (!(tol >= 0) || !std::isfinite(tol))
        throw InputError("mach_tolerance", InputError::str(tol), "must be finite and >= 0");
    for (const auto& f : qs)
        if (!f.quasiStatic())
            throw InputError("static_frames " + f.name + " reduced_frequency",
                             InputError::str(f.reducedFrequency),
                             "a quasi-static frame has k < 0.01");
    std::vector<AirfoilFrame> sorted = qs;
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const AirfoilFrame& a, const AirfoilFrame& b) { return a.mach < b.mach; });
    std::vector<std::vector<AirfoilFrame>> groups;
    for (const auto& f : sorted) {
        if (groups.empty() || f.mach - groups.back().front().mach > tol) groups.emplace_back();
        groups.back().push_back(f);
    }
    return groups;
}

}  // namespace flutter::aero
