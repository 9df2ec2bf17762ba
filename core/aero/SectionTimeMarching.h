#pragma once
#include "core/aero/OneraCoefficients.h"
#include "core/aero/SectionHarmonicBalance.h"
#include "core/aero/SectionMotion.h"
#include "core/aero/StaticCurve.h"

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace flutter::aero {

// The ONERA states of one station (model.md §11), in this order.
enum OneraStateIndex { kClGamma = 0, kCmGamma, kCl2, kCl2Dot, kCm2, kCm2Dot, kOneraStates };
using OneraState = Eigen::Matrix<double, kOneraStates, 1>;

// What the aerodynamics needs from the structure at a station, at time τ (' = d/dτ):
// α = θ − h̄' (2-27e), α' = θ' − h̄''.
struct StationKinematics {
    double alpha = 0, alphaDot = 0, thetaDot = 0, thetaDDot = 0;
};

enum class StallCoefficients {
    Instantaneous,  // a, r, e from ΔC_L(α(τ)) at each instant (the identification's default)
    Frozen          // a, r, e from a fixed ΔC_L (HB evaluates them at the mean ΔC_L)
};

// The per-station model: curves, coefficients, flow regime, how the stall state is taken.
struct OneraStationModel {
    const StaticCurveSet* curves = nullptr;
    const OneraCoefficients* onera = nullptr;
    double reynolds = 0;
    bool stall = true;
    StallCoefficients mode = StallCoefficients::Instantaneous;
    double frozenDCL = 0;  // used when mode == Frozen
};

// Right-hand side of the ONERA equations (2-27c,d) per coefficient z ∈ {L, M}:
//   C_zγ' = −λ C_zγ + λ (a0 α + σ θ') + α_z (a0 α' + σ θ'')
//   C_z2'' = −a C_z2' − r C_z2 − r [ΔC_z(α) + e dΔC_z/dα · α']
// Usable inside a larger ODE system (the strip theory's), which supplies the kinematics.
OneraState oneraStateDerivative(const OneraState& x, const StationKinematics& kin,
                                const OneraStationModel& m);

// C_z = s α' + k_v θ'' + C_zγ + C_z2 (2-27a,b). The apparent-mass part s α' + k_v θ'' is
// returned separately too (the strip theory moves it to its mass matrix).
struct StationForces {
    double cl = 0, cm = 0;
    double clApparent = 0, cmApparent = 0;
};
StationForces oneraForces(const OneraState& x, const StationKinematics& kin,
                          const OneraStationModel& m);

// The steady state of the ONERA states at constant α (α' = θ' = θ'' = 0): C_zγ = a0 α
// (λ > 0; for λ = 0 the lag equation is a pure integrator and C_zγ = α_z a0 α is chosen),
// C_z2 = −ΔC_z(α), C_z2' = 0.
OneraState oneraSteadyState(double alpha, const OneraStationModel& m);

// A prescribed motion θ(τ), h̄(τ) with its first two derivatives.
struct MotionSample {
    double theta = 0, thetaDot = 0, thetaDDot = 0, h = 0, hDot = 0, hDDot = 0;
    StationKinematics kinematics() const {
        return {theta - hDot, thetaDot - hDDot, thetaDot, thetaDDot};
    }
};
using MotionFunction = std::function<MotionSample(double tau)>;
MotionFunction harmonicMotion(const SectionMotion& m, double k);

struct TimeHistory {
    std::vector<double> tau, alpha, cl, cm;
    OneraState finalState = OneraState::Zero();
};

// Classical RK4 from τ = 0 to tauEnd with step h, starting from `initial` (default: the
// steady state at α(0), plus α_z σ θ'(0) in C_zγ where λ = 0). Steps are split where α crosses a
// break ±α_i of the lift or moment curve (found by bisection on α(τ)), so RK4 never integrates
// across a kink of ΔC or a jump of dΔC/dα inside a step and keeps its order.
TimeHistory marchSection(const MotionFunction& motion, double tauEnd, double step,
                         const OneraStationModel& m, const OneraState* initial = nullptr);

struct LoopMarchOptions {
    int stepsPerCycle = 720;
    int cycles = 6;
};
struct LoopMarchResult {
    LoopSamples loop;  // the last cycle, stepsPerCycle points, kτ = 2π i/n
    Harmonics lift,
        moment;  // of the last cycle (rectangle rule, exact for periodic trig. polynomials)
};
// Time-marches a harmonic motion at reduced frequency k (> 0) and returns the last cycle.
LoopMarchResult marchHarmonicLoop(const SectionMotion& motion, double k, const OneraStationModel& m,
                                  const LoopMarchOptions& opt = {});

// Mean and first/second harmonics of one cycle sampled at n equal phase steps from 0.
Harmonics harmonicsOfCycle(const std::vector<double>& samples);

}  // namespace flutter::aero
