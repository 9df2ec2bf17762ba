#pragma once
// Continuation of harmonic-balance limit cycles (model.md §9 "Solving it in practice"):
// along the amplitude (previous solution as the guess, LCO curves of Figures 21–26) and along
// the root angle at a small amplitude (the flutter boundary of Figure 20), starting at zero
// root angle from the U-g flutter point, with adaptive root-angle steps (0.05°–0.5° by
// default) and a step accepted only when U moves little (≤ 5% by default). When a minimum
// step fails, one cold restart from the U-g point with the steady deflection at the new root
// angle as the mean is tried (accepted unless it is on the far branch).
#include "core/aeroelastic/HarmonicBalanceSolver.h"

#include <string>
#include <vector>

namespace flutter::aeroelastic {

// Where a constant-root-angle LCO line starts: the flutter boundary continued from the
// zero-root-angle U-g point, or the onset where the steady branch loses stability (model.md §9:
// the way to reach the wash-in layups' low-frequency bending flutter).
enum class LcoStart { FlutterBoundary, SteadyOnset };

struct FlutterBoundaryOptions {
    LcoStart start = LcoStart::FlutterBoundary;  // used by lcoLine only
    AmplitudeParameter parameter = AmplitudeParameter::TipTwist;
    double amplitude = 0.05 * M_PI / 180;  // small tip twist [rad] (or deflection [m])
    double minStep = 0.05 * M_PI / 180, maxStep = 0.5 * M_PI / 180;  // root-angle steps [rad]
    double maxRelativeVelocityChange = 0.05;
    numerics::NewtonOptions newton;
    UgOptions ug;
    void validate() const;
};

struct FlutterBoundaryPoint {
    double rootAngle = 0, velocity = 0, frequencyHz = 0, k = 0;
    LcoPoint lco;
};

struct FlutterBoundaryResult {
    SolverStatus status;  // converged = every requested angle reached
    std::vector<FlutterBoundaryPoint> points;
    UgResult ug;  // the zero-root-angle start
};

// rootAngles [rad], ascending in |θ_R| from 0 (the first need not be 0: the path starts at 0).
FlutterBoundaryResult flutterBoundary(const AeroelasticModel& model,
                                      const std::vector<double>& rootAngles,
                                      const FlutterBoundaryOptions& options = {},
                                      const ProgressCallback& progress = {});

// Amplitude continuation on one line (constant root angle: fixedValue = θ_R, unknowns k, U²;
// constant velocity: fixedValue = U, unknowns k, θ_R) from a converged start state.
std::vector<LcoPoint> lcoOverAmplitude(const AeroelasticModel& model, AmplitudeParameter parameter,
                                       LcoLine line, double fixedValue,
                                       const std::vector<double>& amplitudes,
                                       const HarmonicState& start,
                                       const numerics::NewtonOptions& newton = {},
                                       const ProgressCallback& progress = {});

// A full line: the start at the first amplitude comes from the flutter boundary continued to
// θ_R (constant root angle), or to the root angle where the boundary passes U (constant
// velocity, linear interpolation between boundary points); every point is checked against the
// U-g branches for the far branch.
// With LcoStart::SteadyOnset the start is lcoAtSteadyOnset's (LcoOnsetStart.h: direct, then
// an amplitude homotopy from above, then the steady mean on both sides of the stall break).
struct LcoLineResult {
    SolverStatus status;
    std::vector<LcoPoint> points;
    std::string start;  // how the first point's guess was reached (empty when it was not)
};
LcoLineResult lcoLine(const AeroelasticModel& model, AmplitudeParameter parameter, LcoLine line,
                      double fixedValue, const std::vector<double>& amplitudes,
                      const FlutterBoundaryOptions& options = {},
                      const ProgressCallback& progress = {});

}  // namespace flutter::aeroelastic
