#include "core/lab/GaugeRecords.h"

#include "core/common/Error.h"
#include "core/lab/FieldRules.h"

#include <algorithm>
#include <utility>

namespace flutter::lab {

void StrainGauge::validate() const {
    const std::string p = "strain gauge '" + serial + "' of specimen " + specimenCode + " ";
    requireNonEmpty("strain gauge specimen", specimenCode);
    requireName(p + "specimen", specimenCode);
    requireName(p + "serial", serial);
    requireName(p + "model", model, false);
    requireNotes(p + "location", location);
    requireFinite(p + "gauge factor", gaugeFactor);
    if (!(gaugeFactor > 0 && gaugeFactor <= 10))
        throw InputError(p + "gauge factor", InputError::str(gaugeFactor), "must lie in (0, 10]");
    requirePositive(p + "excitation", excitation);
    requirePositive(p + "amplifier gain", amplifierGain);
    requireFinite(p + "spanwise position", spanwisePosition);
    if (spanwisePosition < 0)
        throw InputError(p + "spanwise position", InputError::str(spanwisePosition),
                         "must not be negative");
    requireTimeOrEmpty(p + "calibration due", calibrationDue);
}

void Calibration::validate() const {
    const std::string p = "calibration of specimen " + specimenCode + " " + toString(channel) + " ";
    requireNonEmpty("calibration specimen", specimenCode);
    requireName(p + "specimen", specimenCode);
    requireName(p + "operator", operatorName, false);
    for (auto [name, v] : {std::pair<const char*, double>{"slope", slope},
                           {"intercept", intercept},
                           {"slope std error", slopeStdError},
                           {"intercept std error", interceptStdError},
                           {"residual std error", residualStdError},
                           {"R^2", rSquared}})
        requireFinite(p + name, v);
    if (slope == 0) throw InputError(p + "slope", "0", "must not be zero");
    if (slopeStdError < 0 || interceptStdError < 0 || residualStdError < 0)
        throw InputError(p + "std errors",
                         InputError::str(std::min(slopeStdError, interceptStdError)),
                         "must not be negative");
    if (!(rSquared >= 0 && rSquared <= 1))
        throw InputError(p + "R^2", InputError::str(rSquared), "must lie in [0, 1]");
    if (n < 2) throw InputError(p + "n", std::to_string(n), "must be at least 2");
    if (!points.empty() && static_cast<int>(points.size()) != n)
        throw InputError(p + "points", std::to_string(points.size()),
                         "must number n = " + std::to_string(n));
    for (const auto& [x, y] : points) {
        requireFinite(p + "point x", x);
        requireFinite(p + "point y", y);
    }
    requireTimeOrEmpty(p + "date", date);
}

}  // namespace flutter::lab
