#pragma once
// The multi-harmonic balance of the stall-flutter limit cycle by the alternating frequency–time
// method (AFT; model.md §9 extended to H harmonics, with §11's time-domain rules).
//
// Modal coordinates q(τ) = q_o + Σ_{h=1..H} (q_sh sin hkτ + q_ch cos hkτ). Per Gauss station,
// as the time marching (TimeMarching.h) does it:
//   θ = f (θ_R + pitch·q), h̄ = f heave·q / b, α = θ − h̄', α' = θ' − h̄''   (2-60), (2-61);
//   the lags C_zγ' + λ_z C_zγ = λ_z (a0z α + σ_z θ') + α_z (a0z α' + σ_z θ'') are linear with
//   constant coefficients: solved harmonic by harmonic in closed form (λ_z = 0: the algebraic
//   C_zγ = α_z (a0z α + σ_z θ'), model.md §11);
//   the stall states C_z2'' + a C_z2' + r C_z2 = −r [ΔC_z(α) + e dΔC_z/dα α'] with a, r, e
//   at the instantaneous ΔC_L(α(τ)) are linear in C_z2 for a given motion but with periodic
//   coefficients: C_z2 is sought as mean + H harmonics, the equation sampled at the N phases
//   φ_j = 2πj/N and projected onto the harmonics (Galerkin), a (2H + 1)² linear system per
//   station and coefficient solved inside the residual;
//   C_L = F (s_L α' + k_vL θ'' + C_Lγ + C_L2), C_M = s_M α' + k_vM θ'' + C_Mγ + C_M2 (F from
//   (C-2)), drag the static polar at the sampled α (no lag), projected likewise.
// Modal forces Q(τ) = ½ρU² Σ w {c [C_L cos θ_R + C_D sin θ_R] heave + c² C_M pitch} (2-72);
// the cubic torsion K22^C q_t³ sampled and projected. Residual, per harmonic h (ω = kU/b):
//   [K q_o + c_o − Q_o;  (K − (hω)² M) q_sh + c_sh − Q_sh;  (K − (hω)² M) q_ch + c_ch − Q_ch]
// divided by ½ρU²cl, rows ordered mean, sin 1, cos 1, sin 2, cos 2, … (n each).
// Projection: mean = Σ_j x_j / N, sine/cosine h = 2 Σ_j x_j {sin, cos}(hφ_j) / N (exact for
// trigonometric polynomials of degree < N − H; the kinks of ΔC alias at O(N⁻²)).
#include "core/aeroelastic/HarmonicBalanceResidual.h"

#include <Eigen/Core>

namespace flutter::aeroelastic {

class AftEvaluator {
public:
    AftEvaluator(const AeroelasticModel& model, const HbSettings& settings);

    int harmonics() const { return H_; }
    int samples() const { return N_; }
    // n (2H + 1) rows (order above), scaled by ½ρU²cl. The state's first harmonic is q.sin,
    // q.cos, higher ones from `higher` (missing columns count as zero).
    Eigen::VectorXd residual(const HarmonicState& s) const;
    // The modal-force harmonics Q [N] (n × (2H + 1), columns mean, sin 1, cos 1, …).
    Eigen::MatrixXd modalForces(const HarmonicState& s) const;

    // The state's modal harmonics as an n × (2H + 1) matrix (columns as above).
    Eigen::MatrixXd modalMatrix(const HarmonicState& s) const;

private:
    // Periodic stall state of one coefficient: solve (D² + P diag(a) E D + P diag(r) E) c = P g.
    Eigen::VectorXd stallState(const Eigen::VectorXd& a, const Eigen::VectorXd& r,
                               const Eigen::VectorXd& g, const Eigen::MatrixXd& d2,
                               const Eigen::MatrixXd& ed, double k) const;
    // Lag state harmonics of one coefficient from the forcing harmonics.
    Eigen::VectorXd lag(const aero::OneraLinear& z, double a0, double sigma,
                        const Eigen::VectorXd& alpha, const Eigen::VectorXd& alphaDot,
                        const Eigen::VectorXd& thetaDot, const Eigen::VectorXd& thetaDDot,
                        double k) const;
    const AeroelasticModel* m_;
    HbSettings hb_;
    int H_, N_, M_;
    Eigen::MatrixXd E_;   // N × M: 1, sin φ_j, cos φ_j, sin 2φ_j, …
    Eigen::MatrixXd P_;   // M × N: the projection (P E = I)
    Eigen::MatrixXd D1_;  // M × M: d/dφ on the coefficients (d/dτ = k d/dφ)
};

// The tip outputs of a multi-harmonic state: (max − min)/2 and (max + min)/2 of the signal
// shape·q(τ) over one cycle sampled at `points` phases (the time marching's measureTail).
struct CyclePeak {
    double mean = 0, amplitude = 0;
};
CyclePeak cyclePeak(const Eigen::VectorXd& shape, const HarmonicState& s, int points = 2048);

}  // namespace flutter::aeroelastic
