#pragma once
// A lab database built through the db repositories for the report tests (independent of the
// demo database): bundled materials, specimen P-0290 (and optionally one named
// kNastySpecimen), a static test, a bending calibration, a vibration test, and series:
//   "P-0290 root 2 deg"  constant root angle 2°, runs at 20..26 m/s, flutter from 24 m/s
//   (simulated) "P-0290 empty"       no runs "P-0290 no boundary" runs at 2°, model options
//   {"newton_max_iterations": 1} (HB cannot converge)
#include <QString>

namespace flutter::ui::test {

// Synthetic "measured" values used by the database (SI).
inline constexpr double kBendingStiffness = 30.0;                // N/m: deflection = F / k + offset
inline constexpr double kTorsionStiffness = 0.25;                // N·m/rad
inline constexpr double kFlutterFrequency = 27.5;                // Hz, runs with flutter
inline constexpr double kMeasured1B = 10.5, kMeasured1T = 41.0;  // Hz

// Builds the database at path (must not exist). nastyCode: also a specimen with that code and
// a series "nasty series" of it with no runs.
void buildReportTestDatabase(const QString& path, const QString& nastyCode = {});

}  // namespace flutter::ui::test
