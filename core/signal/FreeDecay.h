#pragma once
// Free decay (docs/modal-identification.md, "Free decay"): after a tap or a release the
// response is y_k = C A^k x₀ (+ noise), a sum of damped complex exponentials, so the block
// Hankel matrix of the decay itself,
//   H = [y_{a+b}]_{a = 0…p−1, b = 0…q−1}  (l p × q)  =  O_p [x₀, A x₀, …, A^{q−1} x₀],
// has the observability matrix as its column space (the eigensystem realisation algorithm of
// Juang & Pappa 1985 on the free response; StabilisationDiagram.h gives the poles). The poles
// of the modes found there start a nonlinear least-squares fit of the decay (the
// least-squares complex exponential model), per channel c and sample t_k = k / fs',
//   y_c(t_k) = o_c + Σ_m e^{β_m t_k} (a_cm cos ω_m t_k + b_cm sin ω_m t_k),
// by Levenberg–Marquardt on all parameters with the analytic Jacobian. The channels are
// weighted by their residual variance from a first pass; the covariance of (β_m, ω_m) is the
// Gauss–Newton (JᵀWJ)⁻¹ scaled by the weighted residual variance, on N l − P degrees of freedom.
#include "core/numerics/SolverStatus.h"

#include <Eigen/Core>
#include <complex>
#include <vector>

namespace flutter::signal {

// H of the samples start … end−1 of each channel (channels as rows of the blocks).
Eigen::MatrixXd decayHankel(const std::vector<std::vector<double>>& y, std::size_t start,
                            std::size_t end, int blockRows);

struct DampedExponentialFit {
    std::vector<std::complex<double>> lambda;  // β_m + i ω_m [1/s], ω_m > 0
    Eigen::MatrixXd covariance;                // of (β₁, ω₁, β₂, ω₂, …)
    double residualRms = 0;                    // of the weighted residuals (≈ 1)
    int dof = 0;                               // N l − P
    SolverStatus status;
};

// y[c] holds the decay of channel c from t = 0 at rateHz; start: the initial poles (ω > 0).
DampedExponentialFit fitDampedExponentials(const std::vector<std::vector<double>>& y, double rateHz,
                                           const std::vector<std::complex<double>>& start);

}  // namespace flutter::signal
