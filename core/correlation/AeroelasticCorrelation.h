#pragma once
// Wind-tunnel runs against the aeroelastic predictions (the correlation report,
// docs/cli/report.md, "What a report contains"; thesis Figures 19-26): divergence speed, flutter
// speed and frequency per root angle, LCO amplitudes.
//
// Measured: runs are grouped by root angle (to 0.01°); the measured flutter onset at an angle
// is the lowest-velocity complete run there with flutter observed (its frequency the run's);
// an angle where no run fluttered has no measured onset. Aborted and running runs are ignored.
// Predicted: U-g divergence (model.md §8), and the stability boundary per measured root angle
// (aeroelastic::stabilityBoundary; positive and negative angles on separate paths from 0): the
// model's first instability (model.md §11) is the predicted onset, with its kind (torsion-like,
// bending-like or divergence); every other branch started there (and the harmonic-balance
// boundary continued from the U-g point, model.md §9) is kept for the plots. LCO: for each
// fluttering run with a measured tip-twist amplitude, the HB cycles on the line of constant root
// angle (tip-twist amplitude as parameter) give U(A); the predicted amplitude at the run's velocity
// is the linear interpolation in U between the first pair of converged, near-branch cycles
// bracketing it. A prediction that cannot be had is absent with the reason (never a number).
#include "core/aeroelastic/LcoContinuation.h"
#include "core/aeroelastic/StabilityBoundary.h"
#include "core/common/Units.h"
#include "core/lab/LabRecords.h"
#include "core/numerics/SolverStatus.h"

#include <optional>
#include <string>
#include <vector>

namespace flutter::correlation {

struct FlutterComparison {
    double rootAngle = 0;                                       // [rad]
    std::optional<double> measuredVelocity, measuredFrequency;  // [m/s], [Hz]
    int measuredRun = 0;                                        // sequence, 0 = none
    bool measuredSimulated = false;
    double highestSteadyVelocity = 0;  // highest velocity run without flutter at this angle
    std::optional<double> predictedVelocity, predictedFrequency;  // the first instability
    std::string predictedKind;    // "torsion-like", "bending-like" or "divergence"
    std::string predictedOrigin;  // "onset", "continued" or "onset, continued"
    std::string missingReason;    // when the prediction is absent
    bool farBranch = false;
};

// Measured divergence (runs' divergenceObserved, a run where the wing diverged statically):
// the lowest velocity of a run that diverged; the bracket's lower end is the highest velocity
// below it of a run that did not diverge (0 when none). Any status counts (a diverged run is
// usually stored aborted); running runs are ignored.
struct MeasuredDivergence {
    std::optional<double> velocity;  // [m/s], nullopt when no run diverged
    double lastSteadyVelocity = 0;   // [m/s]
    int run = 0;                     // sequence of the first diverged run
    bool simulated = false;
};
MeasuredDivergence measuredDivergence(const std::vector<lab::WindTunnelRun>& runs);

struct LcoComparison {
    int run = 0;  // sequence
    double rootAngle = 0, velocity = 0;
    bool simulated = false;
    std::optional<double> measuredTwistAmplitude, measuredDeflectionAmplitude;    // [rad], [m]
    std::optional<double> predictedTwistAmplitude, predictedDeflectionAmplitude;  // [rad], [m]
    std::optional<double> measuredFrequency, predictedFrequency;  // of the cycle [Hz]
    std::string missingReason;
};

// One branch of the stability boundary at one root angle (first: the first instability there).
struct BoundaryCurvePoint {
    double rootAngle = 0, velocity = 0, frequencyHz = 0;
    std::string kind, origin;
    bool first = true;
};

struct AeroelasticCorrelation {
    std::optional<double> predictedDivergence;  // [m/s]
    MeasuredDivergence measuredDivergence;
    std::optional<double> ugFlutterVelocity, ugFlutterFrequency;
    aeroelastic::UgResult ug;                  // for the U-g / U-f plots
    std::vector<FlutterComparison> flutter;    // ascending root angle
    std::vector<LcoComparison> lco;            // in run order
    std::vector<BoundaryCurvePoint> boundary;  // every branch, ascending root angle and speed
    struct LcoCurve {
        double rootAngle = 0;
        std::vector<aeroelastic::LcoPoint> points;  // converged cycles, amplitude order
    };
    std::vector<LcoCurve> lcoCurves;
    std::vector<std::string> notConverged;  // "flutter boundary: continuation stopped at ..."
};

struct AeroelasticCorrelationOptions {
    aeroelastic::FlutterBoundaryOptions boundary;  // the continued branch and the LCO lines
    // The first-instability search (its newton and ug are taken from `boundary`).
    aeroelastic::FirstInstabilityOptions instability;
    std::vector<double> lcoAmplitudes;  // tip-twist amplitudes [rad]; empty: the default grid
    double angleTolerance = units::degToRad(0.01);  // grouping of root angles [rad]
};

// The measured onsets only (no model): one row per root angle, ascending.
std::vector<FlutterComparison> measuredFlutterOnsets(const std::vector<lab::WindTunnelRun>& runs,
                                                     double angleTolerance);

AeroelasticCorrelation correlateAeroelastic(const aeroelastic::AeroelasticModel& model,
                                            const std::vector<lab::WindTunnelRun>& runs,
                                            const AeroelasticCorrelationOptions& options = {},
                                            const ProgressCallback& progress = {});

// The tip-twist amplitudes [rad] of the LCO lines the correlation interpolates the runs on:
// 0.25° to 8° by 0.25° (the closed loop on the simulated rig uses the same grid, so that its
// figures and the report's are one computation).
std::vector<double> defaultLcoTwistAmplitudes();

// Linear interpolation of the cycles' tip-twist [rad] and tip-deflection [m] amplitudes and
// their frequency [Hz] at velocity U (see above); nullopt when no pair of consecutive cycles
// brackets U.
struct LcoAmplitudes {
    double twist = 0, deflection = 0, frequencyHz = 0;
};
std::optional<LcoAmplitudes> lcoAtVelocity(const std::vector<aeroelastic::LcoPoint>& cycles,
                                           double velocity);

}  // namespace flutter::correlation
