#pragma once
// Strip aerodynamics on the Ritz wing (model.md §6, §9; thesis (2-60)–(2-72), (C-2)).
//
// Modal amplitudes q_i(τ) = q_io + q_is sin kτ + q_ic cos kτ. At each spanwise Gauss station:
//   h̄ = (heave·q)/b, θ = θ_R + pitch·q   (2-60), (2-61), quarter-chord heave and pitch,
//   α harmonics (2-42) and C_L, C_M (about the quarter chord) from the aero core's section
//   harmonic balance (2-62)–(2-70), stall coefficients at the station's mean ΔC_L;
//   C_L × 1.11 (1 − ξ⁹) when the spanwise drop (C-2) is on (the whole lift: circulatory,
//   apparent mass and stall parts alike); with (C-3) every angle (θ and h̄) is scaled by
//   1/(1 + a0L/(π AR)) before it enters the section.
//   Drag (no lag, model.md §11): the static polar C_D(α) = C_D0(α) + C_Ls(α)²/(π AR), C_Ls the
//   static curve's lift before the spanwise drop, at the effective angle α(τ), by the same
//   Fourier route as the stall term (aero::stallHarmonics on AeroelasticModel::dragPieces).
// Modal forces (2-72), ψ_{i,y} = ψ_i'(η)/c:
//   Q_i = ½ρU² Σ_st w_st {c [C_L cos θ_R + C_D sin θ_R] ψ_i(1/4) + c² C_M ψ_i'(1/4)/c} φ_i(ξ_st)
// for the mean, sine and cosine parts alike.
#include "core/aero/SectionMotion.h"
#include "core/aeroelastic/AeroelasticModel.h"

#include <Eigen/Core>
#include <vector>

namespace flutter::aeroelastic {

// Modal harmonics, templated on the scalar (double; aero::AdScalar for the harmonic-balance
// Jacobian, core/aero/AutoDiff.h).
template <class T> struct ModalHarmonicsT {
    using Vector = Eigen::Matrix<T, Eigen::Dynamic, 1>;
    Vector mean, sin, cos;
    static ModalHarmonicsT zero(int n) {
        return {Vector::Zero(n), Vector::Zero(n), Vector::Zero(n)};
    }
};
using ModalHarmonics = ModalHarmonicsT<double>;

// What happens at one station (for plots of where the span stalls, Figure 18).
struct StationLoads {
    double xi = 0;
    aero::SectionMotion motion;  // angles as the section sees them (after (C-3))
    double alpha0 = 0, alphaS = 0, alphaC = 0;
    aero::Harmonics cl, cm;  // C_L after (C-2), C_M
    double cdMean = 0, cdS = 0, cdC = 0;
    double dclMean = 0;    // mean ΔC_L (before (C-2))
    bool stalled = false;  // |α| exceeds the lift curve's first break during the cycle
};

struct StripOptions {
    bool stall = true;  // ΔC terms and C_z2 (off: linear ONERA, the U-g operator)
};

// Mean and first-harmonic modal forces [N] (2-72) at velocity U [m/s], reduced frequency
// k ≥ 0 and root angle θ_R [rad]. `detail`, when given, receives one entry per station.
ModalHarmonics modalForces(const AeroelasticModel& model, const ModalHarmonics& q, double k,
                           double velocity, double rootAngle, const StripOptions& opt = {},
                           std::vector<StationLoads>* detail = nullptr);
// The same, differentiable (T = double or aero::AdScalar): every step above
// in the scalar T — modal amplitudes → station motion (2-60), (2-61) → section harmonics
// (2-62)–(2-70) → drag (the static polar by the Fourier route) → (2-72) with cos θ_R, sin θ_R
// and ½ρU². The Reynolds number only selects the
// stall law (piecewise constant in U: zero derivative). Drag terms are evaluated whenever θ_R
// carries derivatives, even at θ_R = 0 where their value vanishes but their θ_R-derivative
// (C_D cos θ_R) does not.
template <class T>
ModalHarmonicsT<T> modalForces(const AeroelasticModel& model, const ModalHarmonicsT<T>& q,
                               const T& k, const T& velocity, const T& rootAngle,
                               const StripOptions& opt = {});

// The linear first-harmonic operator at zero root angle, stall off (model.md §8):
// Q = ½ρU² A(k) q in phasors X = x_c − i x_s; A [m] is complex n×n, real at k = 0 (A(0), the
// steady operator: K q − ½ρU² A(0) q = 0 at divergence). Built column by column from
// modalForces, so U-g and the harmonic balance share one strip operator.
Eigen::MatrixXcd linearOperator(const AeroelasticModel& model, double k);

// Mean modal forces per unit dynamic pressure from the root angle alone at q = 0, stall off
// (F(θ_R) of the linear static problem (K − ½ρU²A(0)) q = ½ρU² F(θ_R)) [m].
Eigen::VectorXd rootAngleForce(const AeroelasticModel& model, double rootAngle);

}  // namespace flutter::aeroelastic
