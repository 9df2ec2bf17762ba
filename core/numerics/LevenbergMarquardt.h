#pragma once
// Bounded Levenberg–Marquardt least squares on Eigen, with multiple starts and standard errors.
// Minimises ½‖r(x)‖² for lower ≤ x ≤ upper: each trial step solves
// (JᵀJ + μ diag(JᵀJ)) δ = −Jᵀr (Marquardt scaling) and is projected onto the bounds; μ falls
// on success and rises on failure. J by forward differences (backward at an upper bound).
// Standard errors from the Gauss–Newton covariance at the optimum, s² (JᵀJ)⁻¹ restricted to
// the parameters that are not at a bound, s² = ‖r‖²/(m − n_free).
#include "core/numerics/SolverStatus.h"

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace flutter {

struct LmProblem {
    std::function<Eigen::VectorXd(const Eigen::VectorXd&)> residuals;
    Eigen::VectorXd lower, upper;  // bounds (use ±inf for none)
};

struct LmOptions {
    int maxIterations = 60;
    double costTolerance =
        1e-9;  // stop when the relative cost decrease of an accepted step is below this
    double stepTolerance = 1e-9;  // or when the scaled step ‖δ‖/(1 + ‖x‖) is below this
    double fdStep = 1e-6;         // relative finite-difference step
    int starts = 1;  // the first start is x0; the others are uniform within finite bounds
    unsigned seed = 1;
    ProgressCallback progress;  // fraction over all starts
};

struct LmResult {
    Eigen::VectorXd x, standardErrors;  // standard error NaN for a parameter at a bound
    std::vector<bool> atBound;
    double initialRms = 0, rms = 0;  // ‖r‖/√m at x0 and at the optimum
    int residualCount = 0, bestStart = 0;
    SolverStatus status;
};

LmResult levenbergMarquardt(const LmProblem& p, const Eigen::VectorXd& x0,
                            const LmOptions& opt = {});

}  // namespace flutter
