#pragma once
// Stability of a limit cycle from the Floquet multipliers (model.md §11): the monodromy matrix
// Φ = ∂x(T)/∂x(0) of the time-marched system over one period T about a point of the cycle,
// column by column from central differences of RK4 marches (relative state perturbation
// 1e-6 of the state's scale). The autonomous system always has one multiplier near 1 (the
// phase along the cycle); the cycle is stable when every other multiplier lies inside the unit
// circle. The point should be on the time-marched cycle (march the transients off first), and
// T its period; then the trivial multiplier is 1 to the accuracy of T. The states are those of
// the time-marched system, which carries a lag with λ_z = 0 algebraically (TimeMarching.h), so
// no neutral multiplier of a conserved lag integrator appears.
#include "core/aeroelastic/TimeMarching.h"

#include <Eigen/Core>

namespace flutter::aeroelastic {

struct FloquetResult {
    Eigen::VectorXcd multipliers;  // sorted by modulus, largest first
    double trivial = 0;            // |μ − 1| of the multiplier closest to 1
    double largestNonTrivial = 0;  // max |μ| of the others
    bool stable = false;
    SolverStatus status;
};

// period [s]; stepsPerPeriod RK4 steps per march.
FloquetResult floquetMultipliers(const AeroelasticTimeSystem& system,
                                 const Eigen::VectorXd& pointOnCycle, double period,
                                 int stepsPerPeriod = 400, const ProgressCallback& progress = {});

}  // namespace flutter::aeroelastic
