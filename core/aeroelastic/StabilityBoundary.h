#pragma once
// The stability boundary a flutter lab reads as "below this speed it is safe": per root angle
// the model's first instability (FirstInstability.h) and every branch of flutter that starts at
// an onset there, each with its kind (bending-like, torsion-like, divergence) and `first` on
// the lowest. A Hopf onset starts a small harmonic-balance cycle from its eigenvector
// (LcoOnsetStart.h: direct, amplitude homotopy from above, steady mean either side of a break);
// a divergence onset is a branch of its own (a static instability: no cycle). The HB flutter
// boundary continued from the zero-root-angle U-g point (FlutterBoundary.h, the thesis'
// Figure 20) stays as one of the branches; where it is the same cycle as an onset's (speed
// within 0.5%, frequency within 2%) the two are one branch with origin "onset, continued".
//
// Limit-cycle lines from every Hopf onset (lcoLinesFromOnsets): the constant-root-angle HB line
// over the amplitude from the cycle started at the onset, tip deflection as the amplitude of a
// bending-like onset and tip twist of a torsion-like one; the onset is supercritical when U
// rises with the amplitude from the onset (stable cycles above the onset speed) and subcritical
// when it falls (unstable cycles below it). With the piecewise-linear static curves a cycle whose
// swing stays on one piece of every curve is nearly linear and U hardly moves with its amplitude
// (by 1e-6 relative on P-0290), so the verdict is read at the first converged point whose speed
// differs from the first one's by more than 0.01%: "undetermined" when none does. Verify the
// cycles with verifyLco (time marching and Floquet, LcoVerification.h).
#include "core/aeroelastic/FirstInstability.h"
#include "core/aeroelastic/FlutterBoundary.h"
#include "core/aeroelastic/HarmonicBalanceSolver.h"

#include <optional>
#include <string>
#include <vector>

namespace flutter::aeroelastic {

struct StabilityBranch {
    InstabilityKind kind = InstabilityKind::TorsionLike;
    std::string origin;  // "onset", "continued", or "onset, continued"
    bool first = false;  // the lowest speed at this root angle
    // The small cycle's speed and frequency; the onset's for divergence or when the HB start
    // did not converge.
    double velocity = 0, frequencyHz = 0;
    int onset = -1;               // index into the point's instability.onsets (-1: continued only)
    std::optional<LcoPoint> lco;  // the small-amplitude HB cycle
    SolverStatus status;          // of the HB start (Converged, or why not)
    std::string start;            // how the HB start was reached
};

struct StabilityBoundaryPoint {
    double rootAngle = 0;
    FirstInstabilityResult instability;     // every onset (allOnsets)
    std::vector<StabilityBranch> branches;  // ascending in speed
    const StabilityBranch* first() const;
};

struct StabilityBoundaryOptions {
    FirstInstabilityOptions instability;  // allOnsets is set by stabilityBoundary
    FlutterBoundaryOptions continued;     // the continued branch (its amplitude: tip twist)
    bool continuedBranch = true;
    double twistAmplitude = units::degToRad(0.05);  // small cycle of a torsion-like onset [rad]
    double deflectionAmplitude = 1e-4;              // of a bending-like onset [m]
    void validate() const;
};

struct StabilityBoundaryResult {
    SolverStatus status;  // converged = a first instability at every root angle
    std::vector<StabilityBoundaryPoint> points;
    FlutterBoundaryResult continued;  // the continued branch as flutterBoundary returns it
    UgResult ug;
};

StabilityBoundaryResult stabilityBoundary(const AeroelasticModel& model,
                                          const std::vector<double>& rootAngles,
                                          const StabilityBoundaryOptions& options = {},
                                          const ProgressCallback& progress = {});

// The kind of a harmonic-balance cycle by its first harmonic (the eigenvector rule of
// FirstInstability.h on X = q_c − i q_s).
InstabilityKind cycleKind(const AeroelasticModel& model, const LcoPoint& cycle);

struct OnsetLcoLine {
    InstabilityOnset onset;
    AmplitudeParameter parameter = AmplitudeParameter::TipTwist;
    std::vector<LcoPoint> points;
    SolverStatus status;
    std::string start;                  // how the first cycle was reached
    std::optional<bool> supercritical;  // empty when undetermined
    std::string criticality;            // "supercritical", "subcritical" or "undetermined"
};

struct OnsetLcoOptions {
    FirstInstabilityOptions instability;
    // Amplitudes of the lines: tip twist [rad] for torsion-like onsets, tip deflection [m] for
    // bending-like ones; ascending, the first small (the start at the onset).
    std::vector<double> twistAmplitudes{units::degToRad(0.05), units::degToRad(0.25),
                                        units::degToRad(0.5), units::degToRad(1),
                                        units::degToRad(2)};
    std::vector<double> deflectionAmplitudes{1e-4, 5e-4, 1e-3, 2e-3, 5e-3};
    numerics::NewtonOptions newton;
    HbSettings hb;  // harmonics and method of the lines' HB solves
    void validate() const;
};

// One line per Hopf onset at the root angle (every onset, ascending in speed).
std::vector<OnsetLcoLine> lcoLinesFromOnsets(const AeroelasticModel& model, double rootAngle,
                                             const OnsetLcoOptions& options = {},
                                             const ProgressCallback& progress = {});

}  // namespace flutter::aeroelastic
