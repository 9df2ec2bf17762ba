#pragma once
#include "core/numerics/SolverStatus.h"
#include "core/structure/StructuralModel.h"

#include <Eigen/Core>
#include <vector>

namespace flutter::structure {

// Loads at the tip (model.md §5): a force F [N] at (l, 0), positive up, and/or a moment
// M_t [N·m] as ±M_t/c at the leading/trailing edge, positive nose-up.
struct TipLoad {
    double force = 0;
    double moment = 0;
};

struct StaticOptions {
    bool exactAngle = false;  // tip twist as atan(Σ q φ ψ'/c)
    int maxIterations = 50;
    double tolerance = 1e-12;  // on |Δq|/|q| and |R|/|Q|
};

struct StaticResult {
    Eigen::VectorXd q;         // modal amplitudes [m]
    double tipDeflection = 0;  // mid-chord [m]
    double tipTwist = 0;       // [rad]
    TipLoad load;
    SolverStatus status;  // residualNorm = |K(q)q - Q| / |Q| (0 for zero load)
};

// Generalised forces (2-22), (2-23): Q_i = F φ_i(1) ψ_i(0) + (M_t/c) φ_i(1)[ψ_i(1/2) - ψ_i(-1/2)].
Eigen::VectorXd tipLoadVector(const StructuralModel& model, const TipLoad& load);

// Solves K q + K22^C q_t³ e_t = Q (2-13) by Newton–Raphson (Appendix F) with the Jacobian
// K + 3 K22^C q_t² e_t e_tᵀ, from `guess` (zero if empty). Linear models converge in one step.
StaticResult solveStatic(const StructuralModel& model, const TipLoad& load,
                         const StaticOptions& options = {},
                         const Eigen::VectorXd& guess = Eigen::VectorXd());

// Load–deflection / load–twist curves: one solve per load, each started from the previous
// solution. Cancellable through progress (throws Cancelled).
std::vector<StaticResult> loadSweep(const StructuralModel& model, const std::vector<TipLoad>& loads,
                                    const StaticOptions& options = {},
                                    const ProgressCallback& progress = {});

}  // namespace flutter::structure
