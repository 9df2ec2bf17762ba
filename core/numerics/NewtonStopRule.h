#pragma once
// One stopping rule for the core's Newton iterations. Each solver states its own criteria with
// one of the two forms below, and they differ on purpose:
//  - residualAndStep (NewtonSolver: the steady and harmonic-balance solvers, model.md §9):
//    converged when ‖R‖ ≤ residualTolerance and the last step ‖Δx‖ ≤ stepTolerance, both;
//  - residualOrStepAtFloor (the structural solvers: the nonlinear static solution, StaticSolver,
//    and the amplitude-dependent free vibration, FreeVibration): converged when the scaled
//    residual ≤ tolerance, or when the relative step ≤ tolerance while the residual is within
//    floorFactor × tolerance (a rounding floor).
// shouldStop() also stops, as diverged, on a non-finite residual.
#include "core/numerics/SolverStatus.h"

namespace flutter::numerics {

struct NewtonStopRule {
    enum class Form { ResidualAndStep, ResidualOrStepAtFloor };
    Form form = Form::ResidualAndStep;
    double residualTolerance = 1e-10;
    double stepTolerance = 1e-9;
    double floorFactor = 1e3;  // ResidualOrStepAtFloor only

    static NewtonStopRule residualAndStep(double residualTolerance, double stepTolerance);
    static NewtonStopRule residualOrStepAtFloor(double tolerance, double floorFactor = 1e3);

    // The criterion alone (finite residual assumed).
    bool converged(double residual, double step) const;
    // After iteration `iteration` with residual and step: record them in the status and decide
    // whether to stop (converged, or diverged on a non-finite residual). Returns true to stop.
    bool shouldStop(SolverStatus& status, int iteration, double residual, double step) const;
};

}  // namespace flutter::numerics
