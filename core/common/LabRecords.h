#pragma once
// The lab's measurement records as plain structs (SI inside: m, rad, N, kg, Pa, K, s, Hz).
// Shared by the database (db/), the calibration and signal code of the core and the GUI.
// Each validate() checks ranges and consistency and throws InputError whose field names the
// record ("run 3 of series 'V-sweep' velocity"), the value and the rule broken.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace flutter::lab {

enum class GaugeChannel { Bending, Torsion };
enum class BridgeType { Quarter, Half, Full };
enum class OutputUnit { MilliVoltPerVolt, Volt };  // bridge outputs: mV/V (ratiometric) or V
enum class VibrationMethod { Sweep, Pluck };
enum class SeriesKind { ConstantVelocity, ConstantRootAngle, AirfoilFrames };
enum class RunStatus { Running, Complete, Aborted };
// How a static test loads the tip (thesis §3.2): weights at a chord position (a tip force and
// its moment about mid-chord) or a couple (equal and opposite forces ±F at the leading and
// trailing edges: no net force, M = F c).
enum class StaticLoadKind { Force, Couple };

std::string toString(GaugeChannel);     // "bending" | "torsion"
std::string toString(BridgeType);       // "quarter" | "half" | "full"
std::string toString(OutputUnit);       // "mV/V" | "V"
std::string toString(VibrationMethod);  // "sweep" | "pluck"
std::string toString(SeriesKind);       // "constant_velocity" | "constant_root_angle" | "airfoil_frames"
std::string toString(RunStatus);        // "running" | "complete" | "aborted"
std::string toString(StaticLoadKind);   // "force" | "couple"
// Parsers; throw InputError naming `field` for an unknown word.
GaugeChannel gaugeChannelFromString(const std::string& s, const std::string& field = "channel");
BridgeType bridgeTypeFromString(const std::string& s, const std::string& field = "bridge type");
OutputUnit outputUnitFromString(const std::string& s, const std::string& field = "output unit");
VibrationMethod vibrationMethodFromString(const std::string& s, const std::string& field = "method");
SeriesKind seriesKindFromString(const std::string& s, const std::string& field = "series kind");
RunStatus runStatusFromString(const std::string& s, const std::string& field = "status");
StaticLoadKind staticLoadKindFromString(const std::string& s, const std::string& field = "load kind");

// ISO 8601 UTC time stamps "YYYY-MM-DDTHH:MM:SS[.fff][Z]" (or a date "YYYY-MM-DD") to seconds
// since 1970; throws InputError naming `field` when malformed.
double isoTimeToSeconds(const std::string& iso, const std::string& field);
// The current UTC time as "YYYY-MM-DDTHH:MM:SS.mmmZ".
std::string nowIso();

struct StrainGauge {
    std::int64_t id = 0;  // database id, 0 = not stored
    std::string specimenCode;
    GaugeChannel channel = GaugeChannel::Bending;
    std::string model, serial;
    double gaugeFactor = 2.0;
    BridgeType bridge = BridgeType::Full;
    double excitation = 5.0;     // bridge excitation [V]
    double amplifierGain = 1.0;  // [-]
    double spanwisePosition = 0; // from the clamp [m]
    std::string location;        // free text ("root, upper surface")
    std::string calibrationDue;  // ISO date or empty
    void validate() const;
};

struct StaticTestPoint {
    int sequence = 0;
    std::optional<double> load;     // applied tip load [N]
    std::optional<double> weights;  // or the mass hung [kg] (weight = g * mass)
    std::optional<double> pointerLeading, pointerTrailing;  // pointer readings [m]
    double bendingOutput = 0, torsionOutput = 0;             // bridge outputs in the test's unit
    std::optional<double> deflection;  // derived tip deflection [m]
    std::optional<double> twist;       // derived tip twist [rad]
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
    std::string label;  // "1B", "1T", "2B", ...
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
    void validate() const;
};

struct TestSeries {
    std::int64_t id = 0;
    std::string name;          // unique
    std::string specimenCode;  // empty only for airfoil-frame series
    SeriesKind kind = SeriesKind::ConstantVelocity;
    std::string tunnel, date, operatorName;
    std::string modelOptionsJson = "{}";  // model options for the predictions (a JSON object)
    std::string notes;
    bool simulated = false;  // a series of the simulated rig, never data
    void validate() const;
};

struct WindTunnelRun {
    std::int64_t id = 0;
    std::int64_t seriesId = 0;
    int sequence = 0;
    std::string startedAt, endedAt;  // ISO; endedAt empty while running
    RunStatus status = RunStatus::Running;
    std::string abortReason;
    double velocity = 0;  // [m/s]
    std::optional<double> manometerReading;
    std::string manometerUnit;  // as read ("inH2O", "mmH2O", "Pa")
    std::optional<double> airTemperature, airPressure, airDensity;  // [K], [Pa], [kg/m^3]
    double rootAngle = 0;  // [rad]
    OutputUnit outputUnit = OutputUnit::MilliVoltPerVolt;
    std::optional<double> zeroBendingBefore, zeroTorsionBefore, zeroBendingAfter, zeroTorsionAfter;
    std::optional<double> meanBending, meanTorsion, oscBending, oscTorsion;  // raw bridge outputs
    std::optional<double> tipDeflectionMean, tipDeflectionAmplitude;  // [m]
    std::optional<double> tipTwistMean, tipTwistAmplitude;            // [rad]
    bool flutterObserved = false;
    bool divergenceObserved = false;  // the wing diverged statically during the run
    std::optional<double> frequency;  // [Hz]
    bool simulated = false;
    std::int64_t bendingCalibrationId = 0, torsionCalibrationId = 0;  // versions used, 0 = none
    std::string notes;
    void validate() const;
};

// Checks the runs of one series together: unique sequences, start times monotone in sequence.
void validateRunSequence(const std::vector<WindTunnelRun>& runs);

struct TimeHistory {
    std::int64_t id = 0;
    std::int64_t runId = 0;
    std::string channel;  // "bending", "torsion", "velocity", ...
    std::string unit;     // unit of the samples ("mV/V", "V", "m", "rad")
    double sampleRate = 0;  // [Hz]
    std::vector<double> samples;
    void validate() const;
};

}  // namespace flutter::lab
