#pragma once
#include "core/numerics/SolverStatus.h"
#include "core/structure/StructuralModel.h"

#include <Eigen/Core>

namespace flutter::structure {

// Linear free vibration (2-25): K q = ω² M q by Eigen's GeneralizedSelfAdjointEigenSolver
// (Cholesky of M), ascending frequencies. K22^C is ignored (zero amplitude).
struct VibrationModes {
    Eigen::VectorXd omega2;         // [rad²/s²]
    Eigen::VectorXd frequenciesHz;  // ω/2π
    Eigen::MatrixXd shapes;         // column k: eigenvector, M-normalised (qᵀMq = 1), its largest
                                    // component positive
    SolverStatus status;
};
VibrationModes freeVibration(const StructuralModel& model);

// The seed's nonlinear scheme (§2.6, Appendix F): harmonic motion q(t) = q sin ωt with the
// coordinate `fixedIndex` held at `amplitude` [m]; the other n - 1 amplitudes and ω² are found
// by Newton–Raphson on R = (K + 0.75 K22^C q_t² e_t e_tᵀ - ω² M) q = 0 (the first-harmonic
// balance of the cubic term, model.md §4). Start: q = amplitude·e_fixed, ω² = K_ii/M_ii (2-26),
// or the given guesses. Analytic Jacobian: ∂R/∂q_j = (K_eff - ω²M)_{:,j} + 1.5 K22^C q_t² δ_jt e_t,
// ∂R/∂ω² = -M q.
struct NonlinearModeOptions {
    int maxIterations = 50;
    double tolerance = 1e-12;  // on |R| / (|K q|) and the relative step
    double omega2Guess = 0;    // 0: K_ii / M_ii
    Eigen::VectorXd qGuess;    // empty: amplitude·e_fixed
};
struct NonlinearMode {
    double omega2 = 0, frequencyHz = 0;
    Eigen::VectorXd q;
    SolverStatus status;
};
NonlinearMode amplitudeDependentMode(const StructuralModel& model, int fixedIndex, double amplitude,
                                     const NonlinearModeOptions& options = {});

}  // namespace flutter::structure
