#include "core/numerics/NewtonStopRule.h"

#include <cmath>

namespace flutter::numerics {

NewtonStopRule NewtonStopRule::residualAndStep(double residualTolerance, double stepTolerance) {
    NewtonStopRule r;
    r.form = Form::ResidualAndStep;
    r.residualTolerance = residualTolerance;
    r.stepTolerance = stepTolerance;
    return r;
}

NewtonStopRule NewtonStopRule::residualOrStepAtFloor(double tolerance, double floorFactor) {
    NewtonStopRule r;
    r.form = Form::ResidualOrStepAtFloor;
    r.residualTolerance = tolerance;
    r.stepTolerance = tolerance;
    r.floorFactor = floorFactor;
    return r;
}

bool NewtonStopRule::converged(double residual, double step) const {
    if (form == Form::ResidualAndStep)
        return residual <= residualTolerance && step <= stepTolerance;
    return residual <= residualTolerance ||
           (step <= stepTolerance && residual <= floorFactor * residualTolerance);
}

bool NewtonStopRule::shouldStop(SolverStatus& s, int iteration, double residual,
                                double step) const {
    s.iterations = iteration;
    s.residualNorm = residual;
    s.stepNorm = step;
    if (!std::isfinite(residual)) {
        s.stop(SolverReason::Diverged, "diverged (non-finite residual)");
        return true;
    }
    if (converged(residual, step)) {
        s.converged = true;
        s.stop(SolverReason::Converged, "converged");
        return true;
    }
    return false;
}

}  // namespace flutter::numerics
