#pragma once
#include <functional>
#include <string>
#include <utility>

namespace flutter {

// Why an iterative solver stopped, as a code that tests and scripts can rely on (the free text
// of SolverStatus::reason says the same in words, with numbers, and may change).
enum class SolverReason {
    NotRun,            // the solver has not stopped yet (or was never started)
    Converged,         // the solver's documented criteria are met
    MaxIterations,     // the iteration limit was reached first
    SingularJacobian,  // the linear system of a step could not be solved
    NoDescent,         // no step length reduced the residual
    Diverged,          // non-finite residual or state
    WrongBranch,       // converged, but to a solution the caller rejects (static, other branch)
    NoSolution,        // the problem has no solution in the range asked (no crossing, no onset)
    Partial,           // some points of a sweep or continuation did not converge
    Cancelled,         // the progress callback asked to stop
};

// "not_run", "converged", "max_iterations", "singular_jacobian", "no_descent", "diverged",
// "wrong_branch", "no_solution", "partial", "cancelled": the `reason_code` of the CLI's --json.
std::string toString(SolverReason code);

// What every iterative solver reports alongside its numbers.
struct SolverStatus {
    bool converged = false;
    int iterations = 0;
    double residualNorm = 0.0;  // final residual norm (solver-specific scaling, documented there)
    double stepNorm = 0.0;      // last step norm
    SolverReason code = SolverReason::NotRun;  // why it stopped, as a code
    std::string reason;  // why it stopped, in words: "converged", "iteration limit", ...

    // Sets the code and the words together.
    void stop(SolverReason c, std::string words) {
        code = c;
        reason = std::move(words);
    }
};

// Progress/cancel callback for long analyses: called with a fraction in [0, 1] and a short
// message; return false to cancel. The GUI runs analyses in the background with it.
using ProgressCallback = std::function<bool(double fraction, const std::string& message)>;

// Thrown by an analysis whose ProgressCallback asked it to stop.
struct Cancelled : std::exception {
    const char* what() const noexcept override { return "cancelled by the user"; }
};

}  // namespace flutter
