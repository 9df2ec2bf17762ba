// The two forms of the core's Newton stopping rule on hand-built (residual, step) sequences.
#include "core/numerics/NewtonStopRule.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <utility>
#include <vector>

using namespace flutter;
using namespace flutter::numerics;

namespace {
// Feeds (residual, step) pairs to shouldStop as iterations 1, 2, ...; returns the iteration it
// stopped at (0 if it never did) and leaves the status as the rule left it.
int stopsAt(const NewtonStopRule& rule, const std::vector<std::pair<double, double>>& seq,
            SolverStatus& s) {
    for (size_t k = 0; k < seq.size(); ++k)
        if (rule.shouldStop(s, int(k) + 1, seq[k].first, seq[k].second)) return int(k) + 1;
    return 0;
}
}  // namespace

// residualAndStep (the steady and harmonic-balance solvers): both criteria at once. A residual
// at tolerance while the step is still large is not convergence (the iterate is still moving).
TEST(NewtonStopRule, ResidualAndStepNeedsBoth) {
    const auto rule = NewtonStopRule::residualAndStep(1e-10, 1e-9);
    EXPECT_EQ(rule.form, NewtonStopRule::Form::ResidualAndStep);
    SolverStatus s;
    const int at = stopsAt(rule, {{1e-2, 1e-1}, {1e-11, 1e-6}, {1e-4, 1e-12}, {5e-11, 1e-9}}, s);
    EXPECT_EQ(at, 4);  // residual alone at 2, step alone at 3, both (the step at equality) at 4
    EXPECT_TRUE(s.converged);
    EXPECT_EQ(s.code, SolverReason::Converged);
    EXPECT_EQ(s.iterations, 4);
    EXPECT_EQ(s.residualNorm, 5e-11);
    EXPECT_EQ(s.stepNorm, 1e-9);
    EXPECT_TRUE(rule.converged(1e-10, 1e-9));  // both at equality
    EXPECT_FALSE(rule.converged(1e-10 * (1 + 1e-15), 0.0));
    EXPECT_FALSE(rule.converged(0.0, 2e-9));
}

// residualOrStepAtFloor (the structural solvers): a small scaled residual alone is enough, or a
// small relative step while the residual is within floorFactor × tolerance (the rounding floor
// of a well-converged iterate); a small step with a residual above the floor is stagnation,
// not convergence.
TEST(NewtonStopRule, ResidualOrStepAtTheRoundingFloor) {
    const auto rule = NewtonStopRule::residualOrStepAtFloor(1e-12);  // floor 1e3 × 1e-12
    EXPECT_EQ(rule.form, NewtonStopRule::Form::ResidualOrStepAtFloor);
    EXPECT_EQ(rule.floorFactor, 1e3);
    EXPECT_TRUE(rule.converged(1e-12, 1.0));     // residual alone, whatever the step
    EXPECT_TRUE(rule.converged(9e-10, 1e-13));   // step at the floor
    EXPECT_FALSE(rule.converged(2e-9, 1e-13));   // step small but residual above the floor
    EXPECT_FALSE(rule.converged(5e-12, 1e-11));  // neither
    SolverStatus s;
    EXPECT_EQ(stopsAt(rule, {{1e-3, 1e-1}, {1e-6, 1e-4}, {2e-9, 1e-14}, {8e-10, 1e-14}}, s), 4);
    EXPECT_EQ(s.code, SolverReason::Converged);
    // The same pair decides differently under the two forms, on purpose.
    const auto both = NewtonStopRule::residualAndStep(1e-12, 1e-12);
    EXPECT_TRUE(rule.converged(1e-13, 0.5));
    EXPECT_FALSE(both.converged(1e-13, 0.5));
    EXPECT_TRUE(NewtonStopRule::residualOrStepAtFloor(1e-12, 10).converged(1e-11, 0));
    EXPECT_FALSE(NewtonStopRule::residualOrStepAtFloor(1e-12, 10).converged(1e-10, 0));
}

// Either form stops as diverged on a non-finite residual, before looking at the criteria, and
// does not stop (nor touch the code) while the criteria are not met.
TEST(NewtonStopRule, NonFiniteResidualIsDivergedAndUnmetCriteriaContinue) {
    for (const auto& rule :
         {NewtonStopRule::residualAndStep(1e-10, 1e-9), NewtonStopRule::residualOrStepAtFloor(1)}) {
        SolverStatus s;
        EXPECT_FALSE(rule.shouldStop(s, 1, 1e3, 1e3));
        EXPECT_FALSE(s.converged);
        EXPECT_EQ(s.code, SolverReason::NotRun);
        EXPECT_EQ(s.iterations, 1);
        for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
            SolverStatus d;
            EXPECT_TRUE(rule.shouldStop(d, 7, bad, 0.0));
            EXPECT_FALSE(d.converged);
            EXPECT_EQ(d.code, SolverReason::Diverged) << d.reason;
            EXPECT_EQ(d.iterations, 7);
        }
    }
}
