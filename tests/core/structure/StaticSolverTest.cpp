#include "core/structure/StaticSolver.h"

#include "core/common/Error.h"
#include "core/structure/TestSpecimens.h"

#include <Eigen/Dense>
#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::structure;

namespace {
const laminate::MaterialLibrary& lib() { return laminate::MaterialLibrary::bundled(); }
// q2 of the linear solution under a tip moment (P-0290: mode 2 couples with no other).
double m2Twist(const StructuralModel& m, double moment) {
    return tipLoadVector(m, {0.0, moment})(1) / m.K(1, 1);
}
StructuralModel plate(const char* code, double kc = 0) {
    StructuralOptions o;
    if (kc > 0) {
        o.cubicStiffening = true;
        o.cubicTorsion = kc;
    }
    return buildStructuralModel(bundledSpecimen(code), lib(), o);
}
}  // namespace

TEST(StaticSolver, NewtonWithoutCubicEqualsTheLinearSolve) {
    const StructuralModel m = plate("P+1520");
    const TipLoad load{1.3, 0.05};
    const Eigen::VectorXd lin = m.K.ldlt().solve(tipLoadVector(m, load));
    const Eigen::VectorXd guess = Eigen::VectorXd::Constant(m.size(), 0.01);
    const StaticResult r = solveStatic(m, load, {}, guess);
    ASSERT_TRUE(r.status.converged) << r.status.reason;
    EXPECT_LE(r.status.iterations, 2);
    EXPECT_LT((r.q - lin).norm(), 1e-12 * lin.norm());
    // linear in the load
    const StaticResult r2 = solveStatic(m, {2.6, 0.1});
    EXPECT_LT((r2.q - 2 * lin).norm(), 1e-12 * lin.norm());
}

TEST(StaticSolver, ForceTwistsTheCoupledPlatesOppositeWays) {
    const StaticResult plus = solveStatic(plate("P+1520"), {1.0, 0.0});
    const StaticResult minus = solveStatic(plate("P-1520"), {1.0, 0.0});
    EXPECT_GT(plus.tipDeflection, 0);
    EXPECT_LT(plus.tipTwist, 0);  // wash-out: nose-down (model.md §2)
    EXPECT_GT(minus.tipTwist, 0);
    EXPECT_NEAR(minus.tipTwist, -plus.tipTwist, 1e-12 * std::abs(plus.tipTwist));
    EXPECT_NEAR(minus.tipDeflection, plus.tipDeflection, 1e-12 * plus.tipDeflection);
    // The uncoupled plate does not twist.
    EXPECT_NEAR(solveStatic(plate("P-0290"), {1.0, 0.0}).tipTwist, 0.0, 1e-12);
    // A positive (nose-up) moment twists nose-up.
    EXPECT_GT(solveStatic(plate("P-0290"), {0.0, 0.1}).tipTwist, 0);
}

TEST(StaticSolver, MaxwellBettiReciprocity) {
    // The tip twist per unit force equals the tip deflection per unit moment (symmetric K,
    // and the moment's conjugate displacement [w(c/2) - w(-c/2)]/c is the twist for these ψ).
    for (const char* code : {"P+1520", "P-3020", "W+1520"}) {
        const StructuralModel m = plate(code);
        const double a = solveStatic(m, {1.0, 0.0}).tipTwist,
                     b = solveStatic(m, {0.0, 1.0}).tipDeflection;
        EXPECT_NEAR(a, b, 1e-10 * std::abs(a)) << code;
    }
}

TEST(StaticSolver, CubicStiffeningAgainstCardano) {
    // P-0290 has no bending–torsion coupling and mode 2 couples with no other mode, so under a
    // tip moment q2 solves K22 q + K22^C q³ = Q2 alone; Cardano's real root is independent.
    const double kc = 1e5;
    const StructuralModel m = plate("P-0290", kc);
    const TipLoad load{0.0, 0.2};
    const StaticResult r = solveStatic(m, load);
    ASSERT_TRUE(r.status.converged) << r.status.reason;
    const double p = m.K(1, 1) / kc, qq = -tipLoadVector(m, load)(1) / kc;  // x³ + p x + qq = 0
    const double disc = std::sqrt(qq * qq / 4 + p * p * p / 27);
    const double x = std::cbrt(-qq / 2 + disc) + std::cbrt(-qq / 2 - disc);
    EXPECT_NEAR(r.q(1), x, 1e-10 * std::abs(x));
    // and twist grows less than linearly
    const StaticResult lin = solveStatic(plate("P-0290"), load);
    EXPECT_LT(r.tipTwist, lin.tipTwist);
    const StaticResult twice = solveStatic(m, {0.0, 0.4});
    EXPECT_LT(twice.tipTwist, 2 * r.tipTwist);
    EXPECT_GT(twice.tipTwist, r.tipTwist);
}

TEST(StaticSolver, CoupledCubicSatisfiesTheEquations) {
    const StructuralModel m = plate("P+1520", 2e5);
    const TipLoad load{2.0, 0.1};
    const StaticResult r = solveStatic(m, load);
    ASSERT_TRUE(r.status.converged) << r.status.reason;
    Eigen::VectorXd R = m.K * r.q - tipLoadVector(m, load);
    R(1) += m.cubicTorsion * std::pow(r.q(1), 3);
    EXPECT_LT(R.norm(), 1e-10 * tipLoadVector(m, load).norm());
    EXPECT_NEAR(r.tipTwist, m.slopeShape(1.0, 0.0).dot(r.q), 1e-15);
    StaticOptions exact;
    exact.exactAngle = true;
    EXPECT_NEAR(solveStatic(m, load, exact).tipTwist, std::atan(r.tipTwist), 1e-12);
}

TEST(StaticSolver, LoadSweepContinuesAndCancels) {
    const StructuralModel m = plate("P-0290", 1e5);
    std::vector<TipLoad> loads;
    for (int k = 0; k <= 10; ++k) loads.push_back({0.0, 0.04 * k});
    const auto sweep = loadSweep(m, loads);
    ASSERT_EQ(sweep.size(), loads.size());
    for (size_t k = 1; k < sweep.size(); ++k) {
        ASSERT_TRUE(sweep[k].status.converged);
        EXPECT_GT(sweep[k].tipTwist, sweep[k - 1].tipTwist);
        // stiffening: each increment of twist is smaller than the previous one
        if (k >= 2) {
            EXPECT_LT(sweep[k].tipTwist - sweep[k - 1].tipTwist,
                      sweep[k - 1].tipTwist - sweep[k - 2].tipTwist);
        }
        EXPECT_NEAR(sweep[k].tipTwist, solveStatic(m, loads[k]).tipTwist, 1e-12);
    }
    EXPECT_THROW(loadSweep(m, loads, {}, [](double f, const std::string&) { return f < 0.5; }),
                 Cancelled);
}

TEST(StaticSolver, BadInput) {
    const StructuralModel m = plate("P-0290");
    EXPECT_THROW(solveStatic(m, {std::nan(""), 0.0}), InputError);
    StaticOptions o;
    o.maxIterations = 0;
    EXPECT_THROW(solveStatic(m, {1.0, 0.0}, o), InputError);
    const StaticResult zero = solveStatic(m, {0.0, 0.0});
    EXPECT_TRUE(zero.status.converged);
    EXPECT_EQ(zero.status.code, SolverReason::Converged);
    EXPECT_EQ(zero.tipDeflection, 0.0);
}

// The reason codes of a static solution that does not converge, on constructed cases.
TEST(StaticSolver, NonConvergedSolutionsCarryTheirReasonCode) {
    // max_iterations: with K22^C the first Newton step from zero is the linear solution, which
    // overshoots the stiffened twist; one iteration cannot meet the 1e-12 tolerance.
    const StructuralModel cubic = plate("P-0290", 1e5);
    StaticOptions one;
    one.maxIterations = 1;
    const StaticResult cut = solveStatic(cubic, {0.0, 0.4}, one);
    EXPECT_FALSE(cut.status.converged);
    EXPECT_EQ(cut.status.code, SolverReason::MaxIterations) << cut.status.reason;
    EXPECT_EQ(cut.status.iterations, 1);
    EXPECT_EQ(solveStatic(cubic, {0.0, 0.4}).status.code, SolverReason::Converged);
    // singular_jacobian: a softening cubic (K22^C < 0) past its limit point: the linear first
    // step lands where K22 + 3 K22^C q² < 0, the tangent stiffness is indefinite.
    StructuralModel soft = plate("P-0290");
    const double q2 = m2Twist(soft, 0.4);
    soft.cubicTorsion = -soft.K(1, 1) / (q2 * q2);  // 3 K22^C q² = −3 K22 at the first step
    const StaticResult limit = solveStatic(soft, {0.0, 0.4});
    EXPECT_FALSE(limit.status.converged);
    EXPECT_EQ(limit.status.code, SolverReason::SingularJacobian) << limit.status.reason;
    EXPECT_EQ(limit.status.iterations, 2);
}
