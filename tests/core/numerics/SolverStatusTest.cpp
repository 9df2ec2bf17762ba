// The reason codes every iterative solver reports (the `reason_code` of the CLI's --json).
#include "core/numerics/SolverStatus.h"

#include <gtest/gtest.h>
#include <set>
#include <string>

using namespace flutter;

// The words are an interface (scripts read them from --json): each code has its documented
// word, and no two codes share one.
TEST(SolverStatus, EveryCodeHasItsDocumentedWord) {
    const std::pair<SolverReason, const char*> words[] = {
        {SolverReason::NotRun, "not_run"},
        {SolverReason::Converged, "converged"},
        {SolverReason::MaxIterations, "max_iterations"},
        {SolverReason::SingularJacobian, "singular_jacobian"},
        {SolverReason::NoDescent, "no_descent"},
        {SolverReason::Diverged, "diverged"},
        {SolverReason::WrongBranch, "wrong_branch"},
        {SolverReason::NoSolution, "no_solution"},
        {SolverReason::Partial, "partial"},
        {SolverReason::Cancelled, "cancelled"}};
    std::set<std::string> seen;
    for (const auto& [code, word] : words) {
        EXPECT_EQ(toString(code), word);
        EXPECT_TRUE(seen.insert(toString(code)).second) << word << " used twice";
    }
    EXPECT_EQ(seen.size(), 10u);
}

// A fresh status has not run; stop() sets the code and the words together and nothing else.
TEST(SolverStatus, StopSetsTheCodeAndTheWordsTogether) {
    SolverStatus s;
    EXPECT_EQ(s.code, SolverReason::NotRun);
    EXPECT_FALSE(s.converged);
    EXPECT_TRUE(s.reason.empty());
    s.iterations = 4;
    s.stop(SolverReason::MaxIterations, "iteration limit");
    EXPECT_EQ(s.code, SolverReason::MaxIterations);
    EXPECT_EQ(s.reason, "iteration limit");
    EXPECT_EQ(s.iterations, 4);
    EXPECT_FALSE(s.converged);  // converged is the solver's to set, with its criteria
    s.stop(SolverReason::Diverged, "non-finite residual");
    EXPECT_EQ(s.code, SolverReason::Diverged);
    EXPECT_EQ(s.reason, "non-finite residual");
    EXPECT_STREQ(Cancelled().what(), "cancelled by the user");
}
