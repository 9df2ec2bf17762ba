#pragma once
// The words of the lab's records (channels, bridges, units, methods, series kinds, run status,
// load kinds) and the ISO time stamps they carry. The records themselves, one header per family:
// GaugeRecords.h (strain gauges, calibration versions), TestRecords.h (static and vibration
// tests), RunRecords.h (test series, wind-tunnel runs, time histories). SI inside: m, rad, N,
// kg, Pa, K, s, Hz. Each record's validate() checks ranges and consistency and throws InputError
// whose field names the record ("run 3 of series 'V-sweep' velocity"), the value and the rule.
#include <string>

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
std::string toString(SeriesKind);  // "constant_velocity" | "constant_root_angle" | "airfoil_frames"
std::string toString(RunStatus);   // "running" | "complete" | "aborted"
std::string toString(StaticLoadKind);  // "force" | "couple"
// Parsers; throw InputError naming `field` for an unknown word.
GaugeChannel gaugeChannelFromString(const std::string& s, const std::string& field = "channel");
BridgeType bridgeTypeFromString(const std::string& s, const std::string& field = "bridge type");
OutputUnit outputUnitFromString(const std::string& s, const std::string& field = "output unit");
VibrationMethod vibrationMethodFromString(const std::string& s,
                                          const std::string& field = "method");
SeriesKind seriesKindFromString(const std::string& s, const std::string& field = "series kind");
RunStatus runStatusFromString(const std::string& s, const std::string& field = "status");
StaticLoadKind staticLoadKindFromString(const std::string& s,
                                        const std::string& field = "load kind");

// ISO 8601 UTC time stamps "YYYY-MM-DDTHH:MM:SS[.fff][Z]" (or a date "YYYY-MM-DD") to seconds
// since 1970; throws InputError naming `field` when malformed.
double isoTimeToSeconds(const std::string& iso, const std::string& field);
// The current UTC time as "YYYY-MM-DDTHH:MM:SS.mmmZ".
std::string nowIso();
// `iso` (as isoTimeToSeconds reads it) plus `seconds` (≥ 0), as YYYY-MM-DDTHH:MM:SS.mmmZ
// (whole seconds without the fraction); InputError naming `field` when `iso` is malformed.
std::string isoPlusSeconds(const std::string& iso, double seconds,
                           const std::string& field = "time");

}  // namespace flutter::lab
