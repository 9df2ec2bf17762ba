#pragma once
// Continuation of harmonic-balance limit cycles along the amplitude (model.md §9: previous
// solution as the guess, the LCO curves of the thesis' Figures 21–26), and the full lines of
// constant root angle or constant velocity, started on the flutter boundary (FlutterBoundary.h)
// or at the steady-branch onset (LcoOnsetStart.h).
#include "core/aeroelastic/FlutterBoundary.h"
#include "core/aeroelastic/HarmonicBalanceSolver.h"

#include <string>
#include <vector>

namespace flutter::aeroelastic {

// Amplitude continuation on one line (constant root angle: fixedValue = θ_R, unknowns k, U²;
// constant velocity: fixedValue = U, unknowns k, θ_R) from a converged start state.
std::vector<LcoPoint>
lcoOverAmplitude(const AeroelasticModel& model, AmplitudeParameter parameter, LcoLine line,
                 double fixedValue, const std::vector<double>& amplitudes,
                 const HarmonicState& start, const numerics::NewtonOptions& newton = {},
                 const ProgressCallback& progress = {}, const HbSettings& hb = {});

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
