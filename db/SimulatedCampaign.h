#pragma once
// The simulated test rig on a database (docs/calibration.md §7–9): a specimen's static tests,
// calibration, vibration test and a constant-root-angle series of wind-tunnel runs, every record
// marked simulated (the `simulated` column of every record it writes: static and vibration tests,
// calibrations fitted to them, series, runs and time histories; people see "SIMULATED" in
// labels and names and operator "simulated rig"). Measured mode shapes: 3 x 5 points per mode.
#include "core/calibration/SimulatedRig.h"
#include "core/numerics/SolverStatus.h"
#include "db/Acquisition.h"
#include "db/Connection.h"

#include <string>
#include <vector>

namespace flutter::db {

// The rig's instrument and "true" K22^C for a specimen (deterministic: beam-theory
// sensitivities from its length and laminate thickness; K22^C doubling the torsional
// stiffness at a tip twist of kRigStiffeningTwistDeg in the 5-mode Ritz model).
inline constexpr double kRigStiffeningTwistDeg = 20.0;
struct RigSetup {
    structure::StructuralModel model;  // linear (cubicTorsion = 0), 5 modes
    calibration::SimulatedInstrument instrument;
    double cubicTorsion = 0;
};
RigSetup rigSetup(Connection& c, const std::string& code);

struct SimulatedStatic {
    std::int64_t forceTestId = 0, momentTestId = 0;
    lab::StaticTest force, moment;
};
// Stores a force and a couple test (5 g steps; the number of steps so that the largest load
// gives about 10 deg of twist / 15% of the span in deflection, 4..20 steps each way).
SimulatedStatic simulateStaticTests(Connection& c, const std::string& code, unsigned seed = 1,
                                    int number = 1);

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
    bool cubicStiffening = true;  // the rig's K22^C in the aeroelastic model too
    double stepsPerSecond = 0;    // RK4 steps of the time marching; 0 = its default
    unsigned seed = 3;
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
// The same with any response model (e.g. calibration::sinusoidalResponse for tests).
SimulatedSeries simulateSeries(Connection& c, const std::string& code, const SeriesRigOptions& opt,
                               const calibration::ResponseModel& response);

struct SimulatedCampaign {
    SimulatedStatic statics;
    StoredCalibration calibration;
    std::int64_t vibrationTestId = 0;
    SimulatedSeries series;
};
// Static tests -> calibration from both -> vibration test -> series.
SimulatedCampaign simulateCampaign(Connection& c, const std::string& code,
                                   const SeriesRigOptions& series);

}  // namespace flutter::db
