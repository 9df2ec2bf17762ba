#include "core/numerics/SolverStatus.h"

namespace flutter {

std::string toString(SolverReason c) {
    switch (c) {
    case SolverReason::NotRun: return "not_run";
    case SolverReason::Converged: return "converged";
    case SolverReason::MaxIterations: return "max_iterations";
    case SolverReason::SingularJacobian: return "singular_jacobian";
    case SolverReason::NoDescent: return "no_descent";
    case SolverReason::Diverged: return "diverged";
    case SolverReason::WrongBranch: return "wrong_branch";
    case SolverReason::NoSolution: return "no_solution";
    case SolverReason::Partial: return "partial";
    case SolverReason::Cancelled: return "cancelled";
    }
    return "not_run";
}

}  // namespace flutter
