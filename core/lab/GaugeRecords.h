#pragma once
// The strain gauges on a specimen and the immutable calibration versions fitted to them.
#include "core/lab/LabVocabulary.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace flutter::lab {

struct StrainGauge {
    std::int64_t id = 0;  // database id, 0 = not stored
    std::string specimenCode;
    GaugeChannel channel = GaugeChannel::Bending;
    std::string model, serial;
    double gaugeFactor = 2.0;
    BridgeType bridge = BridgeType::Full;
    double excitation = 5.0;      // bridge excitation [V]
    double amplifierGain = 1.0;   // [-]
    double spanwisePosition = 0;  // from the clamp [m]
    std::string location;         // free text ("root, upper surface")
    std::string calibrationDue;   // ISO date or empty
    // The stored version this copy was read as (a database's row version; 0: not read from
    // one). An update of a version that is no longer the stored one is refused.
    std::int64_t rowVersion = 0;

    void validate() const;
};

// An immutable calibration version: y = slope * x + intercept, x the bridge output, y the
// deflection [m] or twist [rad]. A newer version points back through supersededBy.
struct Calibration {
    std::int64_t id = 0;
    std::string specimenCode;
    GaugeChannel channel = GaugeChannel::Bending;
    std::int64_t gaugeId = 0;       // 0 = not tied to a stored gauge
    std::int64_t staticTestId = 0;  // the test the points came from, 0 = none
    double slope = 0, intercept = 0, slopeStdError = 0, interceptStdError = 0;
    double rSquared = 0, residualStdError = 0;
    int n = 0;
    std::vector<std::pair<double, double>> points;  // (x, y) used in the fit
    std::string operatorName, date;
    std::int64_t supersededBy = 0;  // 0 = current
    bool simulated = false;         // fitted to simulated-rig data, never data
    void validate() const;
};

}  // namespace flutter::lab
