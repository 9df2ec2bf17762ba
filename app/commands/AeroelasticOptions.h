#pragma once
// Options and JSON pieces shared by the `analyze ug|steady|lco|flutter-boundary|timemarch`
// commands (docs/cli/aeroelastic.md). JSON keys are stable.
#include "core/aeroelastic/AeroelasticModel.h"
#include "core/aeroelastic/HarmonicBalanceSolver.h"

#include <QCommandLineParser>
#include <QJsonObject>

namespace flutter::app {

// --specimen, --modes (default 2), --gauss, --curves, --onera, --no-spanwise-drop,
// --finite-span, --no-drag, --exact-angle, --cubic, --k22c, --rho, --mu.
void addAeroelasticOptions(QCommandLineParser& p);
aeroelastic::AeroelasticModel aeroelasticModelFromOptions(const QCommandLineParser& p);

// --harmonics H (1..7, default 1) and --hb thesis|aft (default thesis; H > 1 needs aft) of the
// harmonic-balance commands (lco, flutter-boundary); --hb-samples N (AFT samples per cycle).
void addHbOptions(QCommandLineParser& p);
aeroelastic::HbSettings hbSettingsFromOptions(const QCommandLineParser& p);
// {"method", "harmonics", "samples"} (samples 0 in thesis mode).
QJsonObject hbSettingsJson(const aeroelastic::HbSettings& hb);

// Degrees from an option (A or A:B:STEP) to radians.
std::vector<double> anglesFromOption(const QCommandLineParser& p, const QString& option);

QJsonObject harmonicJson(const aeroelastic::Harmonic3& h);
// The same with every harmonic h = 1..H: {mean, sin, cos, harmonics: [{sin, cos}, …]}.
QJsonObject harmonicJson(const aeroelastic::Harmonic3& h,
                         const std::vector<aeroelastic::SinCos>& harmonics);
// One LCO point, with its full harmonic state under "state" (what `timemarch --initial` reads).
QJsonObject lcoPointJson(const aeroelastic::LcoPoint& p);
// Reads a state written by lcoPointJson (a point object, or an object with "points": the first).
aeroelastic::HarmonicState harmonicStateFromJsonFile(const QString& path, int modes);

// Prints the first non-converged reason on stderr and returns 1 (0 when all converged).
int convergenceExit(bool allConverged, const std::string& what, const std::string& reason);

}  // namespace flutter::app
