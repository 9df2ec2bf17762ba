// Steady nonlinear deflection: linear limit, divergence growth, Jacobian, continuation.
#include "core/aeroelastic/SteadyDeflection.h"
#include "core/aeroelastic/StripAerodynamics.h"
#include "core/aeroelastic/UgFlutter.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/numerics/NewtonSolver.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>

using namespace flutter;
using namespace flutter::aeroelastic;
using namespace flutter::numerics;

namespace {
AeroelasticModel model(const char* code, AeroelasticConfig c = {}) {
    return AeroelasticModel(structure::bundledSpecimen(code), c);
}
}  // namespace

// Below stall and without drag the mean rows are linear: (K − ½ρU²A(0)) q = ½ρU² F(θ_R).
TEST(SteadyDeflection, SmallRootAngleEqualsLinearStaticSolution) {
    AeroelasticConfig c;
    c.drag = false;
    for (const char* code : {"P-0290", "W+1520"}) {
        const AeroelasticModel m = model(code, c);
        const double U = 14, th = units::degToRad(0.5);
        const SteadyPoint p = solveSteady(m, U, th);
        ASSERT_TRUE(p.status.converged) << p.status.reason;
        const Eigen::VectorXd ql = linearStaticSolution(m, U, th);
        // The strip forces carry C_L cos θ_R (2-72); A(0) is taken at θ_R = 0, so the two differ
        // by the relative 1 − cos θ_R (times the aeroelastic amplification, < 3 here).
        EXPECT_LT((p.q - ql).norm(), 3 * (1 - std::cos(th)) * ql.norm()) << code;
        // With the cos θ_R on the elastic part too, the linear system is exact.
        const double qd = 0.5 * m.rho() * U * U;
        const Eigen::MatrixXd A0 = linearOperator(m, 0.0).real();
        const Eigen::VectorXd qc =
            (m.structure().K - qd * std::cos(th) * A0).lu().solve(qd * rootAngleForce(m, th));
        EXPECT_LT((p.q - qc).norm(), 1e-9 * qc.norm()) << code;
        EXPECT_LT(p.stallStartXi, 0);
    }
    // With drag the difference is of order C_D sin θ_R / C_L cos θ_R ≈ C_D0/a0 (≈ 0.3%).
    const AeroelasticModel md = model("P-0290");
    const SteadyPoint p = solveSteady(md, 14, units::degToRad(0.5));
    const Eigen::VectorXd ql = linearStaticSolution(model("P-0290", c), 14, units::degToRad(0.5));
    EXPECT_LT((p.q - ql).norm(), 0.01 * ql.norm());
}

// Near the U-g divergence speed the linear-range solution grows like 1/(1 − U²/U_D²): the
// product tipTwist·(1 − U²/U_D²) tends to a constant (its change between 0.97 and 0.99 U_D is
// of the order of the non-divergent modes' share, ~(1 − U²/U_D²)).
TEST(SteadyDeflection, GrowsLikeTheDivergenceFactorNearUd) {
    const AeroelasticModel m = model("P-9002");
    const auto ud = divergenceVelocity(m);
    ASSERT_TRUE(ud);
    const double th = units::degToRad(0.002);  // stays far below the stall break
    std::vector<double> prod;
    for (double r : {0.97, 0.98, 0.99}) {
        const double U = r * *ud;
        const SteadyPoint p = solveSteady(m, U, th);
        ASSERT_TRUE(p.status.converged) << p.status.reason;
        prod.push_back(p.tipTwist * (1 - r * r));
    }
    EXPECT_NEAR(prod[1], prod[2], 0.03 * prod[2]);
    EXPECT_NEAR(prod[0], prod[2], 0.06 * prod[2]);
    // ... while at low speed the twist is small: the factor really is the amplification.
    EXPECT_GT(prod[2] / (1 - 0.99 * 0.99), 20 * solveSteady(m, 0.5 * *ud, th).tipTwist);
}

// The analytic Jacobian of the mean rows against central differences (relative 1e-6), in
// stall and with drag (a state with no station on a curve break).
TEST(SteadyDeflection, AnalyticJacobianMatchesCentralDifferences) {
    const AeroelasticModel m = model("W-0290");
    Eigen::VectorXd q(2);
    q << 0.004, 0.0035;  // tip twist ≈ 2.6°, with θ_R = 12° most of the span is stalled
    const double U = 18, th = units::degToRad(12);
    const Eigen::MatrixXd J = steadyJacobian(m, q, U, th);
    Eigen::VectorXd h = Eigen::VectorXd::Constant(2, 1e-7);
    const Eigen::MatrixXd Jfd = centralDifferenceJacobian(
        [&](const Eigen::VectorXd& x) { return steadyResidual(m, x, U, th); }, q, h);
    EXPECT_LT((J - Jfd).norm(), 1e-6 * J.norm()) << J << "\n\n" << Jfd;
}

// Cubic stiffening (2-13) stiffens the torsion: less twist at the same load.
TEST(SteadyDeflection, CubicStiffeningReducesTheTwist) {
    AeroelasticConfig c;
    c.cubicStiffening = true;
    c.cubicTorsion = 5e6;  // N/m³: K22^C q² ≈ K22 at q ≈ 3.4 mm (tip twist ≈ 2.6°)
    const AeroelasticModel mc = model("P-0290", c);
    const AeroelasticModel ml = model("P-0290");
    const SteadyPoint pc = solveSteady(mc, 20, units::degToRad(4));
    const SteadyPoint pl = solveSteady(ml, 20, units::degToRad(4));
    ASSERT_TRUE(pc.status.converged && pl.status.converged);
    EXPECT_LT(pc.tipTwist, 0.9 * pl.tipTwist);
    SteadyOptions off;
    off.cubicStiffening = false;
    const SteadyPoint po = solveSteady(mc, 20, units::degToRad(4), {}, off);
    EXPECT_NEAR(po.tipTwist, pl.tipTwist, 1e-9 * std::abs(pl.tipTwist));
}

// A line of constant velocity over root angle: every point converges and the stall, which
// starts at the tip (largest twist), spreads inboard as the root angle grows (Figure 18).
TEST(SteadyDeflection, StallSpreadsInboardAlongAConstantVelocityLine) {
    const AeroelasticModel m = model("P-0290");
    std::vector<double> a;
    for (int i = 0; i <= 20; ++i) a.push_back(units::degToRad(i));
    const auto pts = steadyOverRootAngle(m, 15, a);
    double last = 2;
    bool sawStall = false;
    for (const auto& p : pts) {
        ASSERT_TRUE(p.status.converged) << units::radToDeg(p.rootAngle) << ": " << p.status.reason;
        if (p.stallStartXi >= 0) {
            sawStall = true;
            EXPECT_LE(p.stallStartXi, last + 1e-12);
            last = p.stallStartXi;
        }
    }
    EXPECT_TRUE(sawStall);
    EXPECT_LT(last, 0.3);  // at 20° most of the span is stalled
    const auto vl = steadyOverVelocity(m, units::degToRad(2), {5, 10, 15, 20});
    for (size_t i = 1; i < vl.size(); ++i) EXPECT_GT(vl[i].tipTwist, vl[i - 1].tipTwist);
}

TEST(SteadyDeflection, RejectsBadFlightConditions) {
    const AeroelasticModel m = model("P-0290");
    EXPECT_THROW(solveSteady(m, -3, 0.1), InputError);
    EXPECT_THROW(solveSteady(m, 10, units::degToRad(90)), InputError);
    EXPECT_THROW(solveSteady(m, 10, units::degToRad(-95)), InputError);
    EXPECT_THROW(solveSteady(m, NAN, 0.1), InputError);
}
