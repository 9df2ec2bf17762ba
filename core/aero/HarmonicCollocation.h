#pragma once
// The pieces of the alternating frequency–time method (AFT) that the wing's multi-harmonic
// balance (core/aeroelastic/MultiHarmonicResidual.h) and the section's
// (core/aero/SectionMultiHarmonic.h) share: a periodic signal held as its mean and H harmonics,
// x(φ) = x_o + Σ_{h=1..H} (x_sh sin hφ + x_ch cos hφ), φ = kτ, sampled at the N phases
// φ_j = 2πj/N; the ONERA lag states solved harmonic by harmonic in closed form; the stall state
// with periodic coefficients solved by Galerkin projection (model.md §6, §9, §11).
#include "core/aero/OneraCoefficients.h"

#include <Eigen/Core>

namespace flutter::aero {

// Coefficient vectors have M = 2H + 1 entries, ordered mean, sin 1, cos 1, sin 2, cos 2, ….
struct HarmonicBasis {
    HarmonicBasis(int harmonics, int samples);  // H ≥ 1 (not checked here), N ≥ 2H + 1
    int H, N, M;
    Eigen::MatrixXd E;   // N × M: 1, sin φ_j, cos φ_j, sin 2φ_j, … (synthesis at the samples)
    Eigen::MatrixXd P;   // M × N: the projection, mean = Σ x_j / N, sin/cos h = 2 Σ x_j ·/N
    Eigen::MatrixXd D1;  // M × M: d/dφ on the coefficients (d/dτ = k d/dφ)
};

// Harmonics of the lag state C_zγ of coefficient z from the harmonics (M each) of α, α', θ',
// θ'' at reduced frequency k: C_zγ' + λ C_zγ = λ (a0 α + σ θ') + α_z (a0 α' + σ θ'') (2-27c)
// solved per harmonic (λ s − hk c = u_s, λ c + hk s = u_c; mean u_o/λ); λ = 0: the algebraic
// C_zγ = α_z (a0 α + σ θ') (model.md §11).
Eigen::VectorXd lagHarmonics(const OneraLinear& z, double a0, double sigma,
                             const Eigen::VectorXd& alpha, const Eigen::VectorXd& alphaDot,
                             const Eigen::VectorXd& thetaDot, const Eigen::VectorXd& thetaDDot,
                             double k);

// Harmonics of the periodic stall state C_z2 of C_z2'' + a C_z2' + r C_z2 = g (2-27d), with
// a, r, g sampled at the N phases (a, r at the instantaneous or a frozen ΔC_L; g = −r [ΔC_z(α) +
// e dΔC_z/dα α']): (D² + P diag(a) E D + P diag(r) E) c = P g, with d2 = (k D1)², ed = E k D1
// (N × M). Constant a and r: harmonic by harmonic in closed form; g ≡ 0: zero.
Eigen::VectorXd periodicStallHarmonics(const Eigen::MatrixXd& E, const Eigen::MatrixXd& P,
                                       const Eigen::VectorXd& a, const Eigen::VectorXd& r,
                                       const Eigen::VectorXd& g, const Eigen::MatrixXd& d2,
                                       const Eigen::MatrixXd& ed, double k);

// x(φ) from its coefficient vector (any odd length 2H + 1).
double harmonicSeriesAt(const Eigen::VectorXd& c, double phase);

}  // namespace flutter::aero
