#pragma once
// Newton–Raphson with relaxation and backtracking, shared by the steady and the harmonic-balance
// solvers (model.md §9): x ← x − λ J⁻¹R with λ = relaxation, halved (down to minRelaxation)
// while ‖R‖ does not fall; steps longer than maxStep (per component, in the caller's scaled
// unknowns) are shortened. Stops when ‖R‖∞ ≤ residualTolerance and the last step ‖Δx‖∞ ≤
// stepTolerance (both: NewtonStopRule::residualAndStep), or reports why not: "iteration limit",
// "singular Jacobian", "no descent", "non-finite residual".
#include "core/numerics/SolverStatus.h"

#include <Eigen/Core>
#include <functional>
#include <limits>

namespace flutter::numerics {

// How a solver that offers both builds its Jacobian (the harmonic balance; the steady solver's
// is always analytic): forward-mode automatic differentiation (aero::AdScalar, the default) or
// central differences.
enum class JacobianMethod { AutoDiff, CentralDifference };

struct NewtonOptions {
    int maxIterations = 60;
    double residualTolerance = 1e-10;
    double stepTolerance = 1e-9;
    double relaxation = 1.0;  // initial step fraction in (0, 1]
    double minRelaxation = 1.0 / 64;
    double maxStep = std::numeric_limits<double>::infinity();
    JacobianMethod jacobian = JacobianMethod::AutoDiff;  // see JacobianMethod
    void validate() const;
};

using ResidualFunction = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;
using JacobianFunction = std::function<Eigen::MatrixXd(const Eigen::VectorXd&)>;

SolverStatus newtonSolve(const ResidualFunction& residual, const JacobianFunction& jacobian,
                         Eigen::VectorXd& x, const NewtonOptions& options = {});

// Central differences, column j with step h_j: (R(x + h_j e_j) − R(x − h_j e_j)) / 2h_j.
Eigen::MatrixXd centralDifferenceJacobian(const ResidualFunction& residual,
                                          const Eigen::VectorXd& x, const Eigen::VectorXd& steps);

}  // namespace flutter::numerics
