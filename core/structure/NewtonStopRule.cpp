#include "core/structure/NewtonStopRule.h"

#include <cmath>

namespace flutter::structure {

bool newtonShouldStop(SolverStatus& s, int iteration, double residual, double step, double tolerance) {
    s.iterations = iteration;
    s.residualNorm = residual;
    s.stepNorm = step;
    if (!std::isfinite(residual)) {
        s.reason = "diverged (non-finite residual)";
        return true;
    }
    if (residual <= tolerance || (step <= tolerance && residual <= 1e3 * tolerance)) {
        s.converged = true;
        s.reason = "converged";
        return true;
    }
    return false;
}

}  // namespace flutter::structure
