#pragma once
// Stability of the steady (possibly stalled) equilibrium: the eigenvalues of the time-marching
// system linearised about the steady solution (model.md §9: for wash-in layups the nonlinear
// flutter onset is where the system linearised about the stalled steady branch loses
// stability). The Jacobian ∂ẋ/∂x of AeroelasticTimeSystem::derivative is taken by central
// differences; an eigenvalue s (per unit τ) gives the growth rate Re s·U/b [1/s] and the
// frequency |Im s|·U/(2πb) [Hz]. Every state is a motion: a lag with λ_z = 0 is carried
// algebraically by the time-marching system (TimeMarching.h), so no neutral zero eigenvalue of
// a lag integrator appears.
#include "core/aeroelastic/SteadyDeflection.h"
#include "core/aeroelastic/TimeMarching.h"

#include <vector>

namespace flutter::aeroelastic {

struct SteadyStabilityPoint {
    double velocity = 0, rootAngle = 0;
    SteadyPoint steady;
    double growthRate = 0;   // largest Re of the eigenvalues [1/s]
    double frequencyHz = 0;  // of that eigenvalue
    bool stable = false;
    // Modal part q of that eigenvector as a phasor (X = q_c − i q_s, model.md §1), for an
    // HB start; the eigenvalue of positive frequency is taken.
    Eigen::VectorXcd mode;
    Eigen::VectorXcd eigenvalues;  // every eigenvalue of the linearisation, s·U/b [1/s]
};

SteadyStabilityPoint steadyStability(const AeroelasticModel& model, double velocity,
                                     double rootAngle, const Eigen::VectorXd& guess = {});

// ∂ẋ/∂x of the time-marching system at x0 by central differences (step 1e-7 max(1, |x0_j|)),
// per unit τ: the matrix whose eigenvalues steadyStability reports.
Eigen::MatrixXd linearisedJacobian(const AeroelasticTimeSystem& system, const Eigen::VectorXd& x0);

// Along a line of constant root angle (continued); the onset is the first velocity where the
// equilibrium turns unstable, linearly interpolated in the growth rate.
struct SteadyOnset {
    std::vector<SteadyStabilityPoint> points;
    bool found = false;
    double velocity = 0, frequencyHz = 0;
    Eigen::VectorXcd mode;  // of the first unstable point
};
// stopAtOnset: stop sweeping at the first unstable point (points ends there); guess: the steady
// solution to continue from at the first velocity (empty: a cold start).
SteadyOnset steadyInstabilityOnset(const AeroelasticModel& model, double rootAngle,
                                   const std::vector<double>& velocities, bool stopAtOnset = false,
                                   const Eigen::VectorXd& guess = {});

}  // namespace flutter::aeroelastic
