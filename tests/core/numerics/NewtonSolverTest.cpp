// Newton–Raphson with relaxation and backtracking (model.md §9) on problems with closed-form
// roots, and the reason codes of the ways it can stop.
#include "core/numerics/NewtonSolver.h"

#include "core/common/Error.h"

#include <Eigen/Dense>
#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::numerics;

namespace {
Eigen::VectorXd vec(std::initializer_list<double> v) {
    Eigen::VectorXd x(static_cast<Eigen::Index>(v.size()));
    Eigen::Index i = 0;
    for (double d : v) x(i++) = d;
    return x;
}
// R(x) = x² − 2, root √2.
Eigen::VectorXd sqrt2Residual(const Eigen::VectorXd& x) { return vec({x(0) * x(0) - 2}); }
Eigen::MatrixXd sqrt2Jacobian(const Eigen::VectorXd& x) {
    return Eigen::MatrixXd::Constant(1, 1, 2 * x(0));
}
}  // namespace

// Quadratic convergence, exactly: for x² − 2 a full Newton step gives
//   x_{k+1} − √2 = (x_k − √2)² / (2 x_k),
// so each error is the square of the previous one over 2 x_k. The iterates are read by
// stopping the solver after k iterations.
TEST(NewtonSolver, ConvergesQuadraticallyOnAClosedFormRoot) {
    const double root = std::sqrt(2.0);
    std::vector<double> x;
    for (int k = 0; k <= 4; ++k) {
        Eigen::VectorXd xk = vec({1.0});
        if (k > 0) {
            NewtonOptions o;
            o.maxIterations = k;
            newtonSolve(sqrt2Residual, sqrt2Jacobian, xk, o);
        }
        x.push_back(xk(0));
    }
    for (int k = 0; k + 1 < int(x.size()); ++k) {
        const double e = x[k] - root, next = x[k + 1] - root;
        // the last error (1.6e-12) carries the rounding of √2 itself, 2e-16/1.6e-12 of it
        EXPECT_NEAR(next, e * e / (2 * x[k]), 1e-3 * e * e / (2 * x[k]) + 1e-15) << k;
    }
    Eigen::VectorXd xs = vec({1.0});
    const SolverStatus s = newtonSolve(sqrt2Residual, sqrt2Jacobian, xs);
    EXPECT_TRUE(s.converged);
    EXPECT_EQ(s.code, SolverReason::Converged) << s.reason;
    EXPECT_NEAR(xs(0), root, 4e-16);
    EXPECT_LE(s.iterations, 6);  // errors 9e-2, 2e-3, 2e-6, 2e-12, then rounding
    EXPECT_LE(s.residualNorm, NewtonOptions{}.residualTolerance);
    EXPECT_LE(s.stepNorm, NewtonOptions{}.stepTolerance);
}

// A coupled system with a closed-form root: the circle x² + y² = 4 cut by y = x at (√2, √2).
TEST(NewtonSolver, SolvesACoupledSystem) {
    const auto R = [](const Eigen::VectorXd& x) {
        return vec({x(0) * x(0) + x(1) * x(1) - 4, x(0) - x(1)});
    };
    const auto J = [](const Eigen::VectorXd& x) {
        Eigen::MatrixXd j(2, 2);
        j << 2 * x(0), 2 * x(1), 1, -1;
        return j;
    };
    Eigen::VectorXd x = vec({3.0, 0.5});
    const SolverStatus s = newtonSolve(R, J, x);
    ASSERT_EQ(s.code, SolverReason::Converged) << s.reason;
    EXPECT_NEAR(x(0), std::sqrt(2.0), 1e-15);
    EXPECT_NEAR(x(1), std::sqrt(2.0), 1e-15);
    // and with the Jacobian by central differences, exact for a quadratic residual up to
    // rounding (eps |R| / h)
    const Eigen::MatrixXd cd = centralDifferenceJacobian(R, vec({0.7, -1.3}), vec({1e-4, 1e-4}));
    EXPECT_LT((cd - J(vec({0.7, -1.3}))).cwiseAbs().maxCoeff(), 1e-10);
}

// maxStep shortens a long first step (per component) and the solver still converges.
TEST(NewtonSolver, StepLimitShortensButStillConverges) {
    Eigen::VectorXd x = vec({1e-3});  // the first full step would be 1000
    NewtonOptions o;
    o.maxStep = 0.5;
    o.maxIterations = 100;
    const SolverStatus s = newtonSolve(sqrt2Residual, sqrt2Jacobian, x, o);
    EXPECT_EQ(s.code, SolverReason::Converged) << s.reason;
    EXPECT_NEAR(x(0), std::sqrt(2.0), 4e-16);
}

// Constructed failures, each with its code.
TEST(NewtonSolver, ReportsWhyItStopped) {
    // singular_jacobian: an inconsistent linear system, x + y = 1 and 2x + 2y = 3 (rank 1)
    const auto Rlin = [](const Eigen::VectorXd& x) {
        return vec({x(0) + x(1) - 1, 2 * x(0) + 2 * x(1) - 3});
    };
    const auto Jlin = [](const Eigen::VectorXd&) {
        Eigen::MatrixXd j(2, 2);
        j << 1, 1, 2, 2;
        return j;
    };
    Eigen::VectorXd x = vec({0.0, 0.0});
    SolverStatus s = newtonSolve(Rlin, Jlin, x);
    EXPECT_FALSE(s.converged);
    EXPECT_EQ(s.code, SolverReason::SingularJacobian) << s.reason;
    EXPECT_EQ(s.iterations, 1);
    EXPECT_EQ(x, vec({0.0, 0.0}));  // the guess is left as it was

    // no_descent: a Jacobian of the wrong sign points uphill, so no step length lowers |R|:
    // R = x − 1 from 0 with J = −1 tries x = −λ, |R| = 1 + λ > 1.
    x = vec({0.0});
    s = newtonSolve([](const Eigen::VectorXd& v) { return vec({v(0) - 1}); },
                    [](const Eigen::VectorXd&) { return Eigen::MatrixXd::Constant(1, 1, -1.0); },
                    x);
    EXPECT_FALSE(s.converged);
    EXPECT_EQ(s.code, SolverReason::NoDescent) << s.reason;
    EXPECT_EQ(x(0), 0.0);

    // max_iterations: two iterations from 1 leave x² − 2 at 7e-3
    x = vec({1.0});
    NewtonOptions two;
    two.maxIterations = 2;
    s = newtonSolve(sqrt2Residual, sqrt2Jacobian, x, two);
    EXPECT_FALSE(s.converged);
    EXPECT_EQ(s.code, SolverReason::MaxIterations) << s.reason;
    EXPECT_EQ(s.iterations, 2);
    EXPECT_NEAR(s.residualNorm, x(0) * x(0) - 2, 1e-16);

    // diverged: a residual that is not finite at the guess
    x = vec({-1.0});
    s = newtonSolve([](const Eigen::VectorXd& v) { return vec({std::sqrt(v(0))}); }, sqrt2Jacobian,
                    x);
    EXPECT_FALSE(s.converged);
    EXPECT_EQ(s.code, SolverReason::Diverged) << s.reason;
}

TEST(NewtonSolver, BadOptionsNameTheField) {
    const auto refused = [](NewtonOptions o, const std::string& field) {
        try {
            o.validate();
            ADD_FAILURE() << field << " accepted";
        } catch (const InputError& e) {
            EXPECT_EQ(e.field(), field) << e.what();
        }
    };
    NewtonOptions o;
    EXPECT_NO_THROW(o.validate());
    o.maxIterations = 0;
    refused(o, "max_iterations");
    o = {};
    o.residualTolerance = -1e-10;
    refused(o, "residual_tolerance");
    o = {};
    o.stepTolerance = 0;
    refused(o, "step_tolerance");
    o = {};
    o.relaxation = 1.5;
    refused(o, "relaxation");
    o = {};
    o.minRelaxation = 2 * o.relaxation;
    refused(o, "min_relaxation");
    o = {};
    o.maxStep = 0;
    refused(o, "max_step");
    Eigen::VectorXd x = vec({1.0});
    o.maxStep = -1;
    EXPECT_THROW(newtonSolve(sqrt2Residual, sqrt2Jacobian, x, o), InputError);
}
