#pragma once
// The simulated test rig (docs/calibration.md §9): for training, demos and end-to-end tests,
// NEVER data. Everything it makes carries simulated = true (static and vibration tests, runs, time
// histories; the db layer sets it on the series and calibrations it makes from them), and its
// human-facing names say "SIMULATED" too.
//
// The simulated instrument: the tip motion of a model (w, θ) → gauge strain through stated
// sensitivities → bridge volts through the exact forward bridge model (Bridge.h,
// voltsFromStrain) → plus a wind-off zero offset → plus seeded Gaussian noise. Sensitivities
// default to beam theory for the specimen (not the Ritz model, so the calibration has
// something to find): root bending strain of a tip-loaded cantilever ε = 3 (t/2) w / l², and
// the surface ±45° strain of uniform twist ε = γ/2 = t θ / (2 l) (t laminate thickness).
//
// Static test (thesis §3.2): weights in 5 g steps over the pulleys, first positive then
// negative; a force test at mid-chord (p = 1/2) and a couple test (equal weights at the
// leading and trailing edges: M = m g c). The "true" deflections come from the Ritz static
// model with the rig's K22^C; pointers (leading/trailing edge) read with ruler noise, bridges
// with output noise. Vibration test: the Ritz model's frequencies times (1 + N(0, scatter)),
// and each mode's shape measured at 3 chordwise (LE, mid-chord, TE) x 5 spanwise (l/5 ... l)
// points: the Ritz mode w(x, y) normalised to a peak |w| = 1 over those points, plus
// N(0, shapeNoise) on each amplitude. A run whose tip twist passes maxTwist is a static
// divergence: aborted, divergenceObserved = true.
// Wind-tunnel run: a ResponseModel (a callable, so the aeroelastic time marching plugs in)
// gives the tip motion sampled at the stated rate; it is synthesised into the bridge outputs.
#include "core/calibration/Bridge.h"
#include "core/lab/LabRecords.h"
#include "core/signal/TimeHistory.h"
#include "core/structure/StructuralModel.h"

#include <functional>
#include <string>
#include <vector>

namespace flutter::calibration {

struct SimulatedInstrument {
    BridgeConfig bendingBridge{
        BridgeType::Half, 2.055, 5.0, 250.0, 120.0, 0.0};  // EA-06-125AD-120 pair
    BridgeConfig torsionBridge{
        BridgeType::Full, 2.02, 5.0, 250.0, 120.0, 0.0};  // two EA-06-250TK rosettes
    double bendingStrainPerM = 0;                        // gauge strain per metre of tip deflection
    double torsionStrainPerRad = 0;                      // gauge strain per radian of tip twist
    double bendingZeroV = 0.012, torsionZeroV = -0.007;  // no-load outputs (wind-off zeros) [V]
    double outputNoiseV = 2e-4;                          // Gaussian SD of each recorded output [V]
    void validate() const;
};

// Beam-theory sensitivities (see above) for a specimen of free length l and thickness t.
SimulatedInstrument defaultInstrument(double freeLengthM, double thicknessM);

// Recorded outputs [V] for a tip motion (no noise).
double bendingVolts(const SimulatedInstrument& ins, double tipDeflectionM);
double torsionVolts(const SimulatedInstrument& ins, double tipTwistRad);

struct StaticRigOptions {
    double stepMassKg = 0.005;    // 5 g steps
    int stepsEachWay = 6;         // 0, +1..+N steps, then -1..-N
    double pointerNoiseM = 3e-4;  // SD of a ruler reading
    double cubicTorsion = 0;      // the simulated specimen's "true" K22^C [N/m³]
    unsigned seed = 1;
    std::string date = "2026-01-01";
};

// Force test (label "SIMULATED force N"; loads at mid-chord) and couple test ("SIMULATED moment
// N").
lab::StaticTest simulateForceTest(const structure::StructuralModel& linearModel,
                                  const SimulatedInstrument& ins, const StaticRigOptions& opt,
                                  int number = 1);
lab::StaticTest simulateMomentTest(const structure::StructuralModel& linearModel,
                                   const SimulatedInstrument& ins, const StaticRigOptions& opt,
                                   int number = 1);

// The measured mode-shape grid of the simulated vibration test.
inline constexpr int kShapeChordwise = 3, kShapeSpanwise = 5;
// The noise-free shape points of modal amplitudes q on that grid: x spanwise from the clamp,
// y chordwise from the leading edge [m], amplitude w / max|w| over the grid (sign kept).
std::vector<lab::ModeShapePoint> sampledShape(const structure::StructuralModel& model,
                                              const Eigen::VectorXd& q);

struct VibrationRigOptions {
    double relativeScatter = 0.01;  // SD of the frequency scatter, fraction
    double shapeNoise = 0.02;       // SD of the mode-shape amplitude noise, fraction of the peak
    int modes = 0;                  // 0: all of the model's
    unsigned seed = 2;
    std::string date = "2026-01-01";
};
lab::VibrationTest simulateVibrationTest(const structure::StructuralModel& model,
                                         const VibrationRigOptions& opt);

// Tip motion sampled uniformly from t = 0 (after the model's own settling, if any).
struct TipResponse {
    std::vector<double> tipDeflectionM, tipTwistRad;
    std::string model;  // what produced it (shown in the run's notes)
    bool converged = true;
    std::string message;
};
// (velocity [m/s], root angle [rad], duration [s], sample rate [Hz]) -> response.
using ResponseModel = std::function<TipResponse(double, double, double, double)>;

struct RunRigOptions {
    double velocity = 0, rootAngle = 0;  // [m/s], [rad]
    double durationS = 1.0, sampleRateHz = 500;
    double windOffNoiseV = 5e-5;             // scatter of the wind-off zero readings before/after
    double maxTwistRad = 0.785398163397448;  // 45 deg: beyond it the run is aborted
    unsigned seed = 3;
    std::string startedAt = "2026-01-01T10:00:00Z";
};

// A response that did not converge, or whose tip twist leaves +-maxTwist (45 deg: the model's
// small-angle kinematics and the rig's limits), makes an aborted run (status aborted, reason
// stated) whose record holds the samples before that point (none when fewer than 16).
struct SimulatedRun {
    lab::WindTunnelRun run;  // simulated = true; zeros before/after set; results left empty
    bool aborted = false;
    signal::TimeHistory history;  // channels "bending", "torsion" [V]; simulated = true
    std::string responseModel;
    bool responseConverged = true;
};
SimulatedRun simulateRun(const ResponseModel& response, const SimulatedInstrument& ins,
                         const RunRigOptions& opt);

// A response of known content (NO physics), for tests of the pipeline: w = w0 + A_w sin(2πft),
// θ = θ0 + A_θ sin(2πft + φ). Labelled "synthetic sinusoid" in every run it makes.
ResponseModel sinusoidalResponse(double meanDeflectionM, double meanTwistRad,
                                 double deflectionAmplitudeM, double twistAmplitudeRad,
                                 double frequencyHz, double twistPhaseRad);

}  // namespace flutter::calibration
