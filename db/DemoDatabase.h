#pragma once
// The demo database: generated on first use from the bundled core data, never committed.
#include "db/SimulatedCampaign.h"

#include <string>
#include <vector>

namespace flutter::db {

// Builds a fresh demo database at `path` (an existing file there is replaced atomically: the
// new database is written next to it and renamed over it). Fills the bundled materials and
// the 10 bundled specimens, one SIMULATED campaign for W-0290 (db/SimulatedCampaign.h: static
// tests, calibration, vibration test, a constant-root-angle series through flutter), and, when
// `framesDir` exists, a test series "McAlister frames" (kind airfoil_frames) with every frame_*.csv
// in it. `notes` (may be null) receives what was done or left out (e.g. "frames folder ... not
// found: the McAlister series was left out").
void buildDemoDatabase(const std::string& path, const std::string& framesDir,
                       std::vector<std::string>* notes);

// The demo's SIMULATED campaign (simulated rig, never data): specimen and series settings
// (short records and a modest sample rate keep the build fast).
inline constexpr const char* kDemoCampaignSpecimen = "W-0290";
// Every `written_at` of the demo database (the rig's date): rebuilding gives the same bytes.
inline constexpr const char* kDemoWriteTime = "2026-01-01T00:00:00.000Z";
SeriesRigOptions demoCampaignSeries();
// The demo campaign's couple tests: the test that decides K22^C is repeated, as a lab repeats
// the measurement a prediction hangs on. The limit-cycle amplitude just above the onset moves by
// about −6% per +1% of K22^C (docs/calibration.md §9), and one couple test leaves K22^C a
// standard error of 3.4%; four bring it to 1.9%.
inline constexpr int kDemoCoupleTests = 4;
// The demo's turbulence-driven series of the same specimen (docs/modal-identification.md,
// "Demo"): runs below the campaign's flutter onset at its root angle, each a record of the wing
// shaken by a band-limited random gust, for the damping trend and the flutter margin.
SeriesRigOptions demoTurbulenceSeries();

// $FLUTTERLAB_DEMO_DB, else $XDG_DATA_HOME/FlutterLab/demo.flab, else
// ~/.local/share/FlutterLab/demo.flab.
std::string defaultDemoDatabasePath();
// $FLUTTERLAB_FRAMES_DIR, else <sourceDir>/../shared/data/mcalister when sourceDir is given,
// else "" (none).
std::string defaultFramesDir(const std::string& sourceDir = "");

}  // namespace flutter::db
