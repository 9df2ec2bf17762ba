#pragma once
// Time marching of the full aeroelastic system (model.md §11) in τ = Ut/b:
//   states x = [q (n), q' (n), per station the ONERA lag and stall states],
//   (U/b)² M q'' + K q + K22^C q_t³ e_t = Q(τ),  the ONERA equations per station (aero core,
//   oneraStateDerivative) driven by α = θ − h̄', α' = θ' − h̄'', θ', θ'' of the station.
// Per station the states are C_Lγ, C_Mγ, C_L2, C_L2', C_M2, C_M2' — except a lag with λ_z = 0
// (Appendix D: the moment's): C_zγ' = α_z (a0z α' + σ_z θ'') integrates to the algebraic
// C_zγ = α_z (a0z α + σ_z θ'), carried as that term and not as a state (model.md §11
// "Clarifications of the time domain": a state would add a neutral eigenvalue with a free
// constant to the linearised system and a multiplier 1 to the monodromy).
// The apparent-mass parts of C_L, C_M (s α' + k_v θ'' contain q'') move to the left:
//   [(U/b)² M − ½ρU² Σ w (c cos θ_R F heave a_Lᵀ + c² pitch a_Mᵀ)] q'' = −K q − cubic
//     + ½ρU² Σ w [c (cos θ_R F (s_L θ' + C_Lγ + C_L2) + sin θ_R C_D) heave + c² (s_M θ' + C_Mγ +
//     C_M2) pitch],
//   a_z = f (k_vz pitch − s_z heave/b)   (f from (C-3), F from (C-2), as in StripAerodynamics).
// The stall equations see α' = θ' − h̄'' with the q'' of that balance: e dΔC/dτ = e ΔC'(α) α'
// carries the plunge and pitch accelerations (the stall equation's own apparent-mass terms).
// Drag has no lag: the static polar C_D(α) = C_D0(α) + C_Ls(α)²/(π AR) at the station's
// instantaneous angle, C_Ls the static curve's lift before the spanwise drop (model.md §11),
// never the unsteady ONERA lift. There is no structural damping (the thesis' model has none).
// Integration: classical RK4 with a fixed step. The stall coefficients a, r, e follow
// ΔC_L(α(τ)) instantaneously (Instantaneous, the default and model.md §11's rule) or are frozen
// at each station's mean ΔC_L (Frozen, the HB's approximation).
#include "core/aero/SectionTimeMarching.h"
#include "core/aeroelastic/AeroelasticModel.h"
#include "core/aeroelastic/HarmonicBalanceResidual.h"
#include "core/numerics/SolverStatus.h"

#include <Eigen/Core>
#include <array>
#include <functional>
#include <vector>

namespace flutter::aeroelastic {

// A spanwise-uniform gust angle of attack α_g = w_g/U added to every station's α (a vertical
// gust much longer than the chord: no Sears lag, the ONERA lags see it as they see α) and its
// rate dα_g/dτ added to α' in the ONERA equations. Zero: the undisturbed system.
struct GustAngle {
    double alpha = 0, rate = 0;  // [rad], [rad per unit τ]
};

class AeroelasticTimeSystem {
public:
    AeroelasticTimeSystem(const AeroelasticModel& model, double velocity, double rootAngle,
                          aero::StallCoefficients mode = aero::StallCoefficients::Instantaneous);
    int size() const { return 2 * n_ + perStation_ * int(model_->stations().size()); }
    // ONERA states carried per station (6, one less for each lag with λ_z = 0).
    int stationStates() const { return perStation_; }
    // The full ONERA state of a station (aero::OneraStateIndex order) at x, the algebraic lags
    // C_zγ = α_z (a0z α + σ_z θ') filled in from the station's motion.
    aero::OneraState oneraState(const Eigen::VectorXd& x, int station) const;
    double velocity() const { return U_; }
    double rootAngle() const { return thetaR_; }
    const AeroelasticModel& model() const { return *model_; }

    Eigen::VectorXd derivative(const Eigen::VectorXd& x, const GustAngle& gust = {}) const;
    void step(Eigen::VectorXd& x, double dtau) const;  // one RK4 step
    // One RK4 step with the gust at the step's start, middle and end.
    void step(Eigen::VectorXd& x, double dtau, const GustAngle (&gust)[3]) const;

    // The state at τ = 0 of a harmonic cycle (structural and ONERA states from the HB harmonics);
    // in Frozen mode it also freezes each station's ΔC_L at the cycle's mean.
    Eigen::VectorXd stateOnCycle(const HarmonicState& s);
    // The steady state for modal amplitudes q (ONERA states at their steady values).
    Eigen::VectorXd steadyState(const Eigen::VectorXd& q) const;

    double tipDeflection(const Eigen::VectorXd& x) const;
    double tipTwist(const Eigen::VectorXd& x) const;

private:
    struct StationMotion {
        double alpha = 0, thetaDot = 0;
    };
    StationMotion motion(const Eigen::VectorXd& x, int station, double gustAlpha = 0) const;
    aero::OneraState fullState(const Eigen::VectorXd& x, int station, const StationMotion& k) const;
    void pack(Eigen::VectorXd& x, int station, const aero::OneraState& full) const;
    const AeroelasticModel* model_;
    double U_, thetaR_;
    int n_;
    aero::StallCoefficients mode_;
    std::vector<double> frozen_;
    Eigen::MatrixXd massTau_;  // left-hand matrix (constant)
    Eigen::MatrixXd massInverse_;
    // Position of each ONERA state in a station's block, −1 for an algebraic lag.
    std::array<int, aero::kOneraStates> slot_{};
    int perStation_ = aero::kOneraStates;
};

// The most steps one march may take (about a minute of simulated time at the step rate of
// five Ritz modes, minutes of computing): a longer one is refused before the first step.
inline constexpr long kMaxTimeMarchSteps = 10'000'000;

// A gust in the time of the march: α_g [rad] and dα_g/dt [rad/s] at t [s] (TurbulenceGust.h).
struct GustSample {
    double alpha = 0, rate = 0;
};
using GustSignal = std::function<GustSample(double)>;

struct TimeMarchOptions {
    double stepsPerSecond = 0;  // 0: 256 steps per period of the highest in-vacuo mode in use
    int recordEvery = 1;
    aero::StallCoefficients stallMode = aero::StallCoefficients::Instantaneous;
    GustSignal gust = nullptr;  // none: the undisturbed system
    double startTimeS = 0;      // the gust's time at the march's start (t = startTimeS + step·dt)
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
