#pragma once
// The harmonic-balance flutter boundary continued in root angle (model.md §9 "Solving it in
// practice", the thesis' Figure 20): a small-amplitude limit cycle started at zero root angle
// from the U-g flutter point, with adaptive root-angle steps (0.05°–0.5° by default) and a step
// accepted only when U moves little (≤ 5% by default) and the cycle's mean stays on the steady
// branch connected to the wing at rest. When a minimum step fails, one cold restart from the
// U-g point with the steady deflection at the new root angle as the mean is tried, then one
// from the onset where the steady branch loses stability (accepted only as a torsion-like cycle
// about the steady branch connected to rest, off the far branch and within
// maxRestartVelocityChange of the last point's speed). When it stops, the status says where and
// why (docs/validation-aeroelastic.md, "The boundary stays on the steady branch connected to
// rest").
#include "core/aeroelastic/HarmonicBalanceSolver.h"
#include "core/common/Units.h"

#include <vector>

namespace flutter::aeroelastic {

// Where a constant-root-angle LCO line starts: the flutter boundary continued from the
// zero-root-angle U-g point, or the onset where the steady branch loses stability (model.md §9:
// the way to reach the wash-in layups' low-frequency bending flutter).
enum class LcoStart { FlutterBoundary, SteadyOnset };

struct FlutterBoundaryOptions {
    LcoStart start = LcoStart::FlutterBoundary;  // used by lcoLine only
    AmplitudeParameter parameter = AmplitudeParameter::TipTwist;
    double amplitude = units::degToRad(0.05);  // small tip twist [rad] (or deflection [m])
    double minStep = units::degToRad(0.05), maxStep = units::degToRad(0.5);  // root-angle steps
    double maxRelativeVelocityChange = 0.05;
    // A cold restart is taken only within this fraction of the last point's speed: the branch
    // continued in root angle moves by a few % per degree, and a cycle farther away is another
    // instability's branch (reported with its onset by the stability boundary), e.g. the wash-in
    // wings' cycles about their diverged branch at less than half the U-g flutter speed.
    double maxRestartVelocityChange = 0.25;
    numerics::NewtonOptions newton;
    UgOptions ug;
    HbSettings hb;  // harmonics and method of every HB solve (default: the thesis' one harmonic)
    void validate() const;
};

struct FlutterBoundaryPoint {
    double rootAngle = 0, velocity = 0, frequencyHz = 0, k = 0;
    LcoPoint lco;
};

struct FlutterBoundaryResult {
    // converged = every requested angle reached. When the continuation stops short, code is
    // WrongBranch if the last step was rejected because its mean left the steady branch
    // connected to rest (or no such branch could be found to check it), else Partial.
    SolverStatus status;
    std::vector<FlutterBoundaryPoint> points;
    UgResult ug;  // the zero-root-angle start
};

// rootAngles [rad], ascending in |θ_R| from 0 (the first need not be 0: the path starts at 0).
FlutterBoundaryResult flutterBoundary(const AeroelasticModel& model,
                                      const std::vector<double>& rootAngles,
                                      const FlutterBoundaryOptions& options = {},
                                      const ProgressCallback& progress = {});

// Input check shared by the boundary and the LCO lines: every root angle finite and
// |θ_R| < 90° (InputError naming root_angle_deg otherwise).
void requireRootAngles(const std::vector<double>& rootAngles);

}  // namespace flutter::aeroelastic
