#include "core/calibration/CubicTorsionRecord.h"

#include "core/common/Error.h"

#include <algorithm>
#include <cmath>

namespace flutter::calibration {

void CubicTorsionRecord::validate() const {
    requireFinite("K22^C", value);
    if (!(std::isfinite(standardError) && standardError >= 0))
        throw InputError("K22^C standard error", InputError::str(standardError),
                         "must be finite and >= 0");
    if (staticTests.empty())
        throw InputError("K22^C static tests", "(none)",
                         "a fitted K22^C needs the static tests it came from");
    for (size_t i = 0; i < staticTests.size(); ++i) {
        if (staticTests[i] <= 0)
            throw InputError("K22^C static test id", std::to_string(staticTests[i]),
                             "must be positive");
        if (std::count(staticTests.begin(), staticTests.end(), staticTests[i]) > 1)
            throw InputError("K22^C static test id", std::to_string(staticTests[i]),
                             "appears more than once");
    }
    if (modes < 2 || modes > 5)
        throw InputError("K22^C Ritz modes", std::to_string(modes),
                         "must lie in 2..5 (the fit needs the 1st torsion mode)");
    if (points < 2)
        throw InputError("K22^C static points", std::to_string(points), "must be at least 2");
}

std::string CubicTorsionRecord::provenance() const {
    std::string ids;
    for (size_t i = 0; i < staticTests.size(); ++i)
        ids += (i ? ", " : "") + std::to_string(staticTests[i]);
    return "fitted to static test" + std::string(staticTests.size() > 1 ? "s " : " ") + ids + " (" +
           std::to_string(points) + " points, " + std::to_string(modes) +
           " Ritz modes): " + InputError::str(value) + " +- " + InputError::str(standardError) +
           " N/m^3";
}

CubicTorsionRecord cubicTorsionRecord(const StiffnessCorrelation& fit,
                                      const std::vector<std::int64_t>& staticTests, int modes) {
    if (!fit.status.converged)
        throw InputError("K22^C fit", fit.status.reason, "did not converge: nothing is stored");
    CubicTorsionRecord r;
    r.value = fit.cubicTorsion;
    r.standardError = fit.cubicTorsionSE;
    r.staticTests = staticTests;
    r.modes = modes;
    r.points = fit.n;
    r.validate();
    return r;
}

}  // namespace flutter::calibration
