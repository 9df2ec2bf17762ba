#pragma once
// The stopping rule shared by the structural Newton iterations (the nonlinear static solution,
// StaticSolver, and the amplitude-dependent free vibration, FreeVibration): after iteration
// `iteration` with scaled residual `residual` and relative step `step`, record them in the
// status and decide whether to stop. Stops as "converged" when residual ≤ tolerance, or when
// the step ≤ tolerance while the residual is within 10³ tolerance (a rounding floor); stops as
// "diverged (non-finite residual)" when the residual is not finite. Returns true to stop.
#include "core/common/SolverStatus.h"

namespace flutter::structure {

bool newtonShouldStop(SolverStatus& status, int iteration, double residual, double step, double tolerance);

}  // namespace flutter::structure
