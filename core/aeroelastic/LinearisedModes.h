#pragma once
// The model's modal frequencies and damping ratios against velocity at a root angle: the
// structural roots of the linearisation about the steady branch (SteadyLinearisation.h,
// model.md §11 "first instability"), the quantity a flutter test identifies from the
// response below flutter (docs/modal-identification.md, "The model beside the data"). U-g's
// g is −2ζ only near g = 0; these are the eigenvalues of the time-domain system itself.
//
// The steady branch is continued from a low speed (where the roots are the in-vacuo ±iω_n) in
// steps of at most maxStep, each root followed by Newton's method from its value at the
// previous speed; at each velocity asked for, f = |s|/2π, ζ = −Re s/|s| of each root (in the
// order of the in-vacuo modes) and its eigenvector's torsion share (FirstInstability.h).
#include "core/aeroelastic/AeroelasticModel.h"
#include "core/aeroelastic/SteadyDeflection.h"
#include "core/numerics/SolverStatus.h"

#include <complex>
#include <vector>

namespace flutter::aeroelastic {

struct LinearisedMode {
    std::complex<double> eigenvalue;  // s [1/s]
    double frequencyHz = 0, dampingRatio = 0, torsionShare = 0;
    bool converged = false;
};

struct LinearisedModesPoint {
    double velocity = 0;                // [m/s]
    SteadyPoint steady;                 // the steady state linearised about
    std::vector<LinearisedMode> modes;  // one per structural mode, in-vacuo order
};

struct LinearisedModesOptions {
    double startVelocity = 1.0;  // [m/s] where the roots are seeded
    double maxStep = 0.5;        // [m/s]
    void validate() const;
};

struct LinearisedModesResult {
    SolverStatus status;  // converged: every root at every velocity; else where and why not
    std::vector<LinearisedModesPoint> points;  // one per velocity asked for (up to a failure)
};

// velocities: ascending, > 0 [m/s].
LinearisedModesResult linearisedModes(const AeroelasticModel& model, double rootAngle,
                                      const std::vector<double>& velocities,
                                      const LinearisedModesOptions& options = {});

}  // namespace flutter::aeroelastic
