#pragma once
// Steady nonlinear aeroelastic deflection (model.md §9, mean rows of (2-73) only; thesis §2.10,
// Figure 18): K q + K22^C q_t³ e_t = Q_o(q; θ_R, U), solved by Newton–Raphson with the
// analytic Jacobian. At k = 0 the section sees α = f(θ_R + pitch·q) (f from (C-3)), so
//   C_L = F(ξ)·C_Ls(α), C_M = C_Ms(α) (+ the λ_M = 0 convention α_M a0M α of the aero core),
//   C_D = C_D0(α) + C_Ls(α)²/(π AR) (the static polar with the lift before the drop, §11),
//   ∂Q_i/∂q_j = ½ρU² Σ w f [c (cos θ_R F C_Ls' + sin θ_R C_D') heave_i + c² C_M' pitch_i] pitch_j,
//   C_D' = C_D0' + 2 C_Ls C_Ls'/(π AR).
// The residual is divided by ½ρU²cl (the HB's scaling). Lines of constant velocity over root
// angle and of constant root angle over velocity are continued point to point (previous
// solution, then the secant through the last two, as the guess).
#include "core/aeroelastic/AeroelasticModel.h"
#include "core/numerics/NewtonSolver.h"
#include "core/numerics/SolverStatus.h"

#include <Eigen/Core>
#include <vector>

namespace flutter::aeroelastic {

struct SteadyPoint {
    double velocity = 0, rootAngle = 0;      // [m/s], [rad]
    Eigen::VectorXd q;                       // modal amplitudes [m]
    double tipDeflection = 0, tipTwist = 0;  // mid-chord [m], [rad]
    double stallStartXi = -1;                // smallest ξ of a stalled station (-1: none stalls)
    double stalledFraction = 0;              // span fraction (quadrature weight) stalled
    SolverStatus status;
};

struct SteadyOptions {
    numerics::NewtonOptions newton;
    bool cubicStiffening = true;  // use the model's K22^C when it has one (config.cubicStiffening)
};

// Residual (scaled) and its analytic Jacobian of the mean rows.
Eigen::VectorXd steadyResidual(const AeroelasticModel& m, const Eigen::VectorXd& q, double velocity,
                               double rootAngle, bool cubic = true);
Eigen::MatrixXd steadyJacobian(const AeroelasticModel& m, const Eigen::VectorXd& q, double velocity,
                               double rootAngle, bool cubic = true);

// One point from the guess q0 (zero when empty).
SteadyPoint solveSteady(const AeroelasticModel& m, double velocity, double rootAngle,
                        const Eigen::VectorXd& guess = {}, const SteadyOptions& opt = {});

// Lines with continuation; every point is returned, with its own status.
std::vector<SteadyPoint> steadyOverRootAngle(const AeroelasticModel& m, double velocity,
                                             const std::vector<double>& rootAngles,
                                             const SteadyOptions& opt = {},
                                             const ProgressCallback& progress = {});
std::vector<SteadyPoint> steadyOverVelocity(const AeroelasticModel& m, double rootAngle,
                                            const std::vector<double>& velocities,
                                            const SteadyOptions& opt = {},
                                            const ProgressCallback& progress = {});

// The linear static aeroelastic solution (K − ½ρU²A(0)) q = ½ρU² F(θ_R) (stall off).
Eigen::VectorXd linearStaticSolution(const AeroelasticModel& m, double velocity, double rootAngle);

// Input checks shared by the nonlinear analyses: U > 0 finite, |θ_R| < 90°.
void requireFlightCondition(double velocity, double rootAngle);

}  // namespace flutter::aeroelastic
