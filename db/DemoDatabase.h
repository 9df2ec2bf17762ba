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
// The author of every record the demo writes (written_by, schema 7): not this machine's
// "user@host", so that the demo database is the same file on every machine.
inline constexpr const char* kDemoAuthor = "FlutterLab demo";
SeriesRigOptions demoCampaignSeries();
// The demo campaign's couple tests: the test that decides K22^C is repeated, as a lab repeats
// the measurement a prediction hangs on. Each test twists the tip to about 13 deg, past the
// largest twist of the limit cycles it must predict (mean + amplitude: 10.4 deg at 35.5 m/s,
// 11.8 deg at 36), and no farther: the 2-mode model's K22^C is the equivalent of the rig's
// 5-mode law over the range fitted, 1.5% lower for a range to 15 deg, 4.5% to 17 deg. The
// limit-cycle amplitude at 36 m/s moves by about −7.5% per +1% of K22^C (docs/calibration.md
// §9): 15% needs K22^C within 2%, i.e. 2.5 standard errors of at most 0.8%. n couple tests leave
// an SE of about 3.9%/√n (over five seeds of the ruler noise 1.9–2.3% with 4 tests, 0.9% with
// 20, 0.7% with 30): 24 tests, 0.8%.
inline constexpr int kDemoCoupleTests = 24;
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
