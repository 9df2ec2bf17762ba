#pragma once
// Time marching of the full aeroelastic system (model.md §11) in τ = Ut/b:
//   states x = [q (n), q' (n), per station (C_Lγ, C_Mγ, C_L2, C_L2', C_M2, C_M2')],
//   (U/b)² M q'' + K q + K22^C q_t³ e_t = Q(τ),  the ONERA equations per station (aero core,
//   oneraStateDerivative) driven by α = θ − h̄', α' = θ' − h̄'', θ', θ'' of the station.
// The apparent-mass parts of C_L, C_M (s α' + k_v θ'' contain q'') move to the left:
//   [(U/b)² M − ½ρU² Σ w (c cos θ_R F heave a_Lᵀ + c² pitch a_Mᵀ)] q'' = −K q − cubic
//     + ½ρU² Σ w [c (cos θ_R F (s_L θ' + C_Lγ + C_L2) + sin θ_R C_D) heave + c² (s_M θ' + C_Mγ +
//     C_M2) pitch],
//   a_z = f (k_vz pitch − s_z heave/b)   (f from (C-3), F from (C-2), as in StripAerodynamics).
// Drag has no lag: C_D = C_D0(α) + C_L²/(π AR) with the C_L without its apparent-mass part
// (keeping it would make the left side nonlinear in q''; the neglected part is of the order
// sin θ_R · C_L ΔC_L,app/(π AR), a fraction of a per cent of the lift). Integration: classical
// RK4 with a fixed step. The stall coefficients a, r, e follow ΔC_L(α(τ)) instantaneously
// (Instantaneous) or are frozen at each station's mean ΔC_L (Frozen, the HB's assumption).
#include "core/aero/SectionTimeMarching.h"
#include "core/aeroelastic/AeroelasticModel.h"
#include "core/aeroelastic/HarmonicBalanceResidual.h"
#include "core/numerics/SolverStatus.h"

#include <Eigen/Core>
#include <vector>

namespace flutter::aeroelastic {

class AeroelasticTimeSystem {
public:
    AeroelasticTimeSystem(const AeroelasticModel& model, double velocity, double rootAngle,
                          aero::StallCoefficients mode = aero::StallCoefficients::Instantaneous);
    int size() const { return 2 * n_ + aero::kOneraStates * int(model_->stations().size()); }
    double velocity() const { return U_; }
    double rootAngle() const { return thetaR_; }
    const AeroelasticModel& model() const { return *model_; }

    Eigen::VectorXd derivative(const Eigen::VectorXd& x) const;  // d/dτ
    void step(Eigen::VectorXd& x, double dtau) const;            // one RK4 step

    // The state at τ = 0 of a harmonic cycle (structural and ONERA states from the HB harmonics);
    // in Frozen mode it also freezes each station's ΔC_L at the cycle's mean.
    Eigen::VectorXd stateOnCycle(const HarmonicState& s);
    // The steady state for modal amplitudes q (ONERA states at their steady values).
    Eigen::VectorXd steadyState(const Eigen::VectorXd& q) const;

    double tipDeflection(const Eigen::VectorXd& x) const;
    double tipTwist(const Eigen::VectorXd& x) const;

private:
    const AeroelasticModel* model_;
    double U_, thetaR_;
    int n_;
    aero::StallCoefficients mode_;
    std::vector<double> frozen_;
    Eigen::MatrixXd massTau_;  // left-hand matrix (constant)
    Eigen::MatrixXd massInverse_;
};

struct TimeMarchOptions {
    double stepsPerSecond = 0;  // 0: 256 steps per period of the highest in-vacuo mode in use
    int recordEvery = 1;
    aero::StallCoefficients stallMode = aero::StallCoefficients::Instantaneous;
    void validate() const;
};

struct TimeMarchResult {
    std::vector<double> time, tipDeflection, tipTwist;  // [s], [m], [rad]
    Eigen::VectorXd finalState;
    SolverStatus status;  // converged = marched to the end with finite states
};

TimeMarchResult timeMarch(const AeroelasticTimeSystem& system, const Eigen::VectorXd& initial,
                          double duration, const TimeMarchOptions& options = {},
                          const ProgressCallback& progress = {});

// Mean, amplitude ((max − min)/2) and frequency (mean spacing of upward mean crossings) of the
// tip twist over the tail [t_end − window, t_end] of a history.
struct CycleMeasures {
    double mean = 0, amplitude = 0, frequencyHz = 0;
    int cycles = 0;
};
CycleMeasures measureTail(const std::vector<double>& time, const std::vector<double>& signal,
                          double window);

}  // namespace flutter::aeroelastic
