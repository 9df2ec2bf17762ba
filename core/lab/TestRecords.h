#pragma once
// The lab's static tests (loads and bridge outputs) and vibration tests (modes, node lines,
// mode shapes) of a specimen.
#include "core/lab/LabVocabulary.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace flutter::lab {

struct StaticTestPoint {
    int sequence = 0;
    std::optional<double> load;     // applied tip load [N]
    std::optional<double> weights;  // or the mass hung [kg] (weight = g * mass)
    std::optional<double> pointerLeading, pointerTrailing;  // pointer readings [m]
    double bendingOutput = 0, torsionOutput = 0;            // bridge outputs in the test's unit
    std::optional<double> deflection;                       // derived tip deflection [m]
    std::optional<double> twist;                            // derived tip twist [rad]
};

struct StaticTest {
    std::int64_t id = 0;
    std::string specimenCode;
    std::string label;  // unique per specimen ("bending 1")
    std::string date;   // ISO
    std::string operatorName;
    StaticLoadKind loadKind = StaticLoadKind::Force;
    double loadChordPosition = 0.25;  // where a force test's load acts, fraction of chord from LE
    OutputUnit outputUnit = OutputUnit::MilliVoltPerVolt;
    std::string notes;
    bool simulated = false;  // made by the simulated rig, never data
    std::vector<StaticTestPoint> points;
    // The stored version this copy was read as (a database's row version; 0: not read from
    // one). An update of a version that is no longer the stored one is refused.
    std::int64_t rowVersion = 0;

    void validate() const;
};

struct NodeLinePoint {
    double spanwise = 0;   // from the clamp [m]
    double chordwise = 0;  // from the leading edge [m]
};

// One measured point of a mode shape: x spanwise from the clamp [m], y chordwise from the
// leading edge [m], amplitude normalised (any scale; the sign carries the phase, 0 or 180 deg).
struct ModeShapePoint {
    double x = 0, y = 0, amplitude = 0;
};

struct VibrationMode {
    std::string label;     // "1B", "1T", "2B", ...
    double frequency = 0;  // [Hz]
    std::optional<double> dampingRatio;
    std::vector<NodeLinePoint> nodeLine;
    std::vector<ModeShapePoint> shapePoints{};  // measured mode shape, empty when not measured
};

struct VibrationTest {
    std::int64_t id = 0;
    std::string specimenCode;
    VibrationMethod method = VibrationMethod::Sweep;
    std::string date, operatorName, notes;
    bool simulated = false;  // made by the simulated rig, never data
    std::vector<VibrationMode> modes;
    // The stored version this copy was read as (a database's row version; 0: not read from
    // one). An update of a version that is no longer the stored one is refused.
    std::int64_t rowVersion = 0;

    void validate() const;
};

}  // namespace flutter::lab
