#pragma once
// The simulated test rig on a database (docs/calibration.md §7–9): a specimen's static tests,
// calibration, vibration test and a constant-root-angle series of wind-tunnel runs, every record
// marked simulated (the `simulated` column of every record it writes: static and vibration tests,
// calibrations fitted to them, series, runs and time histories; people see "SIMULATED" in
// labels and names and operator "simulated rig"). Measured mode shapes: 3 x 5 points per mode.
#include "core/aeroelastic/StabilityBoundary.h"
#include "core/calibration/AeroelasticResponse.h"
#include "core/calibration/SimulatedRig.h"
#include "core/calibration/TurbulenceGust.h"
#include "core/laminate/Material.h"
#include "core/numerics/SolverStatus.h"
#include "db/Acquisition.h"
#include "db/Connection.h"
#include "db/SpecimenRepository.h"

#include <optional>
#include <string>
#include <vector>

namespace flutter::db {

// The rig's instrument and "true" K22^C for a specimen (deterministic: beam-theory
// sensitivities from its length and laminate thickness; K22^C doubling the torsional
// stiffness at a tip twist of kRigStiffeningTwistDeg in the 5-mode Ritz model).
inline constexpr double kRigStiffeningTwistDeg = 14.0;
struct RigSetup {
    structure::StructuralModel model;  // linear (cubicTorsion = 0), 5 modes
    calibration::SimulatedInstrument instrument;
    double cubicTorsion = 0;
};
RigSetup rigSetup(Connection& c, const std::string& code);
// The rig's "true" K22^C in the basis of a `modes`-mode Ritz model (2..5; docs/calibration.md
// §9). K22^C multiplies the cube of the first torsion coordinate, and with more modes the second
// torsion mode carries part of the tip twist, so one number does not stiffen every basis alike
// (on W-0290 the 2-mode model needs half the 5-mode value for the same moment–twist curve). The
// rig's truth is its 5-mode static model with RigSetup::cubicTorsion; in fewer modes its K22^C is
// the value that basis needs to reproduce the rig's own static tests without noise: the fit of
// the calibration (calibration::correlateStiffness) to the noise-free points of the loads of
// simulateStaticTests. The rig's time marching uses it, so the rig is one specimen.
double rigCubicTorsion(Connection& c, const std::string& code, int modes);

struct SimulatedStatic {
    std::int64_t forceTestId = 0, momentTestId = 0;
    lab::StaticTest force, moment;
    std::vector<std::int64_t> testIds;  // every static test of a campaign (force first)
};
// Stores a force and a couple test: 4..20 steps each way, the force test in 5 g steps to about
// 15% of the span in deflection, the couple test to about `coupleTwistDeg` of tip twist in
// steps of 5 g or a multiple of it (the fewest 5 g multiples that reach it in 20 steps). The
// couple test has to reach the twists where K22^C matters — it doubles the torsional stiffness
// at kRigStiffeningTwistDeg — for the fit to pin it down (docs/calibration.md §9).
inline constexpr double kRigCoupleTwistDeg = 20.0;
SimulatedStatic simulateStaticTests(Connection& c, const std::string& code, unsigned seed = 1,
                                    int number = 1, double coupleTwistDeg = kRigCoupleTwistDeg);
// One more couple test as simulateStaticTests makes it (a repeat with its own seed and number,
// as a lab repeats the test that decides K22^C); stored, its id returned.
std::int64_t simulateCoupleTest(Connection& c, const std::string& code, unsigned seed, int number,
                                double coupleTwistDeg = kRigCoupleTwistDeg);
// A campaign's static tests: simulateStaticTests (seed, number 1) and coupleTests − 1 repeats of
// its couple test (seeds seed + 7 i, numbers i = 2..coupleTests), every id in testIds. Seeds
// 1..7 give disjoint sets of noise seeds; the demo's is seed 1.
inline constexpr int kMaxCoupleTests = 40;
SimulatedStatic simulateCampaignStatics(Connection& c, const std::string& code, int coupleTests,
                                        unsigned seed = 1);

std::int64_t simulateVibration(Connection& c, const std::string& code,
                               double relativeScatter = 0.01, unsigned seed = 2);

struct SeriesRigOptions {
    std::string name;                 // "" = "SIMULATED <code> root angle <deg> deg"
    double rootAngleRad = 0.0349066;  // 2 deg
    std::vector<double> velocities;   // [m/s], increasing
    double durationS = 1.0, sampleRateHz = 400;
    double settleS = 1.0;
    double amplitudeThresholdV = -1;  // steady/unsteady threshold; <= 0: 20 output-noise SDs
    int modes = 2;                    // of the aeroelastic model
    int gaussPoints = 8;
    bool cubicStiffening = true;  // the rig's K22^C (rigCubicTorsion in `modes` modes) too
    double stepsPerSecond = 0;    // RK4 steps of the time marching; 0 = its default
    unsigned seed = 3;
    // Inputs for the modal identification (calibration/AeroelasticResponse.h), off by default:
    // a band-limited random gust (seeded per run by its velocity) and a tap at the tip.
    std::optional<calibration::TurbulenceOptions> turbulence;
    double tapImpulseNs = 0;
    double tapTimeS = 0.1, tapChordPosition = 0.1;  // into each record [s]; p from the LE
    // The series' model options (a JSON object, keys of docs/cli/report.md): what the GUI and
    // the report predict it with. The demo's: 2 modes with cubic stiffening, i.e. the K22^C
    // fitted to the campaign's static tests (stored with the specimen), like for like with the
    // rig, which marches with its own "true" K22^C.
    std::string modelOptionsJson = "{}";
    ProgressCallback progress;
};
struct SimulatedSeries {
    std::int64_t seriesId = 0;
    std::vector<std::int64_t> runIds;
    std::vector<ReducedRun> reduced;  // the reduced runs (none when no calibration was in force)
    std::vector<std::int64_t> abortedRunIds;  // runs whose simulated response diverged
    std::string responseModel;
    double amplitudeThresholdV = 0;
};
// Runs from the aeroelastic time marching (calibration/AeroelasticResponse.h). Each run and its
// time histories are stored; when a calibration is in force each run is reduced through it.
SimulatedSeries simulateSeries(Connection& c, const std::string& code, const SeriesRigOptions& opt);
// What the rig's response to a series' options is made of (its model: modes, Gauss points, cubic
// stiffening with the rig's K22^C; its march: settling, step rate, gust, tap — with a gust or a
// tap, no initial twist perturbation), read on the caller's connection; build() makes the
// response without the database (the Live panel builds it on a worker thread).
struct SeriesResponseInputs {
    structure::Specimen specimen;
    laminate::MaterialLibrary library;
    aeroelastic::AeroelasticConfig config;
    calibration::AeroelasticResponseOptions options;
    calibration::ResponseModel build() const;
};
SeriesResponseInputs seriesResponseInputs(Connection& c, const std::string& code,
                                          const SeriesRigOptions& opt);
// The same with any response model (e.g. calibration::sinusoidalResponse for tests).
SimulatedSeries simulateSeries(Connection& c, const std::string& code, const SeriesRigOptions& opt,
                               const calibration::ResponseModel& response);

struct SimulatedCampaign {
    SimulatedStatic statics;
    StoredCalibration calibration;
    CubicTorsionFit k22c;  // fitted to both static tests in the series' modes, stored (k22c_modes)
    std::int64_t vibrationTestId = 0;
    SimulatedSeries series;
};
// Static tests (simulateCampaignStatics, seed 1) -> calibration and K22^C fit from all of them in
// the series' Ritz basis (series.modes:
// the value the series' predictions use belongs to their model; stored with the specimen when
// the fit converged) -> vibration test -> series.
SimulatedCampaign simulateCampaign(Connection& c, const std::string& code,
                                   const SeriesRigOptions& series, int coupleTests = 1);

// The closed loop on the simulated rig (docs/calibration.md §9, "Closed loop"): a simulated
// series' reduced runs against the predictions of a model. `predicted` is the prediction's
// configuration — the series' model options (the demo's: 2 modes, cubic stiffening with the
// K22^C stored with the specimen, i.e. fitted to the campaign's static tests); the rig's own
// model (its "true" K22^C) is compared too, as the reference a perfect calibration would give.
// The rig's figures are those of the reduced runs (sine fit at the fundamental, converted through
// the calibration in force); the predictions come from the first instability at the series'
// root angle and the harmonic-balance line started there (aeroelastic::lcoLinesFromOnsets,
// tip-twist amplitudes `twistAmplitudes`; empty: 0.05° and then the report's grid,
// correlation::defaultLcoTwistAmplitudes), interpolated linearly in U between its points.
struct RigRunComparison {
    double velocity = 0;                                  // the rig's run [m/s]
    double rigFrequencyHz = 0, rigTwistAmplitudeRad = 0;  // its reduced record
    // The line at the run's speed (empty below the onset or beyond the line's last point).
    std::optional<double> frequencyHz, twistAmplitudeRad;
    // The line at the rig's amplitude: the speed and frequency of the predicted cycle of that
    // size (well-conditioned where the amplitude grows steeply with U, just above the onset).
    std::optional<double> velocityAtRigAmplitude, frequencyAtRigAmplitudeHz;
    std::string note;
};
struct RigPrediction {
    double cubicTorsion = 0;                             // K22^C the model used [N/m³]
    std::optional<aeroelastic::InstabilityOnset> onset;  // the first instability
    std::vector<aeroelastic::LcoPoint> line;             // the HB line from it
    std::vector<RigRunComparison> runs;                  // one per oscillating run
    SolverStatus status;
};
struct RigComparison {
    double rootAngleRad = 0;
    double lastSteadyVelocity = 0, firstOscillatingVelocity = 0;  // the rig's bracket (0: none)
    RigPrediction predicted;                                      // with `predicted`
    RigPrediction rigModel;  // the same options with the rig's K22^C
};
RigComparison compareWithRig(Connection& c, std::int64_t seriesId,
                             const aeroelastic::AeroelasticConfig& predicted,
                             const std::vector<double>& twistAmplitudes = {},
                             const aeroelastic::HbSettings& hb = {});

}  // namespace flutter::db
