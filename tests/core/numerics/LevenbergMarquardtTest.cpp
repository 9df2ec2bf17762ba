#include "core/numerics/LevenbergMarquardt.h"
#include "core/common/Error.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

using flutter::levenbergMarquardt;
using flutter::LmProblem;

namespace {
const double kInf = std::numeric_limits<double>::infinity();
}

TEST(LevenbergMarquardt, SolvesRosenbrock) {
    LmProblem p{[](const Eigen::VectorXd& x) {
                    Eigen::VectorXd r(2);
                    r << 10 * (x[1] - x[0] * x[0]), 1 - x[0];
                    return r;
                },
                Eigen::Vector2d(-kInf, -kInf), Eigen::Vector2d(kInf, kInf)};
    flutter::LmOptions o;
    o.maxIterations = 200;
    o.costTolerance = 1e-14;
    const auto r = levenbergMarquardt(p, Eigen::Vector2d(-1.2, 1.0), o);
    EXPECT_TRUE(r.status.converged) << r.status.reason;
    EXPECT_EQ(r.status.code, flutter::SolverReason::Converged) << r.status.reason;
    EXPECT_NEAR(r.x[0], 1.0, 1e-5);
    EXPECT_NEAR(r.x[1], 1.0, 1e-5);
}

// Cut short by its iteration limit in Rosenbrock's curved valley (from (-1.2, 1) the minimum
// at (1, 1) takes tens of iterations), the fit says so with its code and is not converged; a
// start at the minimum stops at once as converged (no step lowers a zero cost).
TEST(LevenbergMarquardt, IterationLimitIsReportedAsItsCode) {
    LmProblem p{[](const Eigen::VectorXd& x) {
                    Eigen::VectorXd r(2);
                    r << 10 * (x[1] - x[0] * x[0]), 1 - x[0];
                    return r;
                },
                Eigen::Vector2d(-kInf, -kInf), Eigen::Vector2d(kInf, kInf)};
    flutter::LmOptions o;
    o.maxIterations = 3;
    o.costTolerance = 1e-14;
    const auto cut = levenbergMarquardt(p, Eigen::Vector2d(-1.2, 1.0), o);
    EXPECT_FALSE(cut.status.converged);
    EXPECT_EQ(cut.status.code, flutter::SolverReason::MaxIterations) << cut.status.reason;
    EXPECT_EQ(cut.status.iterations, 3);
    EXPECT_GT(std::hypot(cut.x[0] - 1, cut.x[1] - 1), 0.1);  // still far from the minimum
    const auto at = levenbergMarquardt(p, Eigen::Vector2d(1.0, 1.0), o);
    EXPECT_TRUE(at.status.converged);
    EXPECT_EQ(at.status.code, flutter::SolverReason::Converged) << at.status.reason;
    EXPECT_EQ(at.status.iterations, 1);
}

TEST(LevenbergMarquardt, LinearRegressionStandardErrorsMatchTheClosedForm) {
    // y = 2 + 0.5 x + deterministic "noise"; se = sqrt(diag(s² (XᵀX)⁻¹)), s² = SSR/(m − 2).
    const int m = 40;
    Eigen::MatrixXd X(m, 2);
    Eigen::VectorXd y(m);
    for (int i = 0; i < m; ++i) {
        const double x = i * 0.25;
        X(i, 0) = 1;
        X(i, 1) = x;
        y[i] = 2 + 0.5 * x + 0.1 * std::sin(7.3 * i);
    }
    LmProblem p{[&](const Eigen::VectorXd& b) { return Eigen::VectorXd(y - X * b); },
                Eigen::Vector2d(-kInf, -kInf), Eigen::Vector2d(kInf, kInf)};
    const auto r = levenbergMarquardt(p, Eigen::Vector2d(0, 0));
    const Eigen::VectorXd b = (X.transpose() * X).ldlt().solve(X.transpose() * y);
    const double s2 = (y - X * b).squaredNorm() / (m - 2);
    const Eigen::MatrixXd cov = s2 * (X.transpose() * X).inverse();
    EXPECT_NEAR(r.x[0], b[0], 1e-7);
    EXPECT_NEAR(r.x[1], b[1], 1e-8);
    EXPECT_NEAR(r.standardErrors[0], std::sqrt(cov(0, 0)), 1e-6);
    EXPECT_NEAR(r.standardErrors[1], std::sqrt(cov(1, 1)), 1e-7);
    EXPECT_LT(r.rms, r.initialRms);
}

TEST(LevenbergMarquardt, BoundsAreHonouredAndReported) {
    // Fit y = b x with the true b = 3 but b ≤ 2: the optimum sits at the bound.
    LmProblem p{[](const Eigen::VectorXd& b) {
                    Eigen::VectorXd r(5);
                    for (int i = 0; i < 5; ++i) r[i] = 3.0 * i - b[0] * i;
                    return r;
                },
                Eigen::VectorXd::Constant(1, 0.0), Eigen::VectorXd::Constant(1, 2.0)};
    const auto r = levenbergMarquardt(p, Eigen::VectorXd::Constant(1, 0.5));
    EXPECT_DOUBLE_EQ(r.x[0], 2.0);
    EXPECT_TRUE(r.atBound[0]);
    EXPECT_TRUE(std::isnan(r.standardErrors[0]));
    EXPECT_THROW(levenbergMarquardt(p, Eigen::VectorXd::Constant(2, 0.5)), flutter::InputError);
}

TEST(LevenbergMarquardt, MultipleStartsEscapeALocalMinimum) {
    // r(x) = (x² − 1)² + 0.3 (x − 1)... written as a residual with minima near −1 (local) and +1
    // (global).
    LmProblem p{[](const Eigen::VectorXd& x) {
                    Eigen::VectorXd r(2);
                    r << x[0] * x[0] - 1, 0.3 * (x[0] - 1);
                    return r;
                },
                Eigen::VectorXd::Constant(1, -3.0), Eigen::VectorXd::Constant(1, 3.0)};
    flutter::LmOptions one, many;
    many.starts = 8;
    const auto a = levenbergMarquardt(p, Eigen::VectorXd::Constant(1, -1.5), one);
    const auto b = levenbergMarquardt(p, Eigen::VectorXd::Constant(1, -1.5), many);
    EXPECT_LT(a.x[0], 0.0);  // stuck in the local basin
    EXPECT_NEAR(b.x[0], 1.0, 1e-6);
    EXPECT_LT(b.rms, a.rms);
}
