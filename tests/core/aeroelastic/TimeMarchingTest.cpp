// Time marching of the full aeroelastic system (TimeMarching.h): its equilibria and the growth
// or decay of a small disturbance on either side of flutter.
#include "core/aeroelastic/TimeMarching.h"
#include "core/aeroelastic/SteadyDeflection.h"
#include "core/aeroelastic/UgFlutter.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

using namespace flutter;
using namespace flutter::aeroelastic;

namespace {
const AeroelasticModel& plate() {
    static const AeroelasticModel m(structure::bundledSpecimen("P-0290"), {});
    return m;
}
}  // namespace

// The steady state is an equilibrium of the marched system: a march from the steady solution
// (below stall) stays there.
TEST(TimeMarching, SteadySolutionIsAnEquilibrium) {
    const double U = 15, th = units::degToRad(3);
    const SteadyPoint s = solveSteady(plate(), U, th);
    ASSERT_TRUE(s.status.converged);
    AeroelasticTimeSystem sys(plate(), U, th);
    const Eigen::VectorXd dx = sys.derivative(sys.steadyState(s.q));
    EXPECT_LT(dx.head(4).cwiseAbs().maxCoeff(), 1e-9 * s.q.norm() * U / plate().semiChord());
    EXPECT_LT(dx.tail(dx.size() - 4).cwiseAbs().maxCoeff(), 1e-10);
}

// Below and above the U-g flutter speed a small disturbance decays or grows ([+15_2/0]s: no
// divergence to get in the way).
TEST(TimeMarching, SmallDisturbanceDecaysBelowAndGrowsAboveFlutter) {
    const AeroelasticModel m(structure::bundledSpecimen("P+1520"), {});
    const UgResult ug = analyzeUg(m);
    const double uf = ug.flutter.front().velocity;
    for (double r : {0.9, 1.1}) {
        AeroelasticTimeSystem sys(m, r * uf, 0.0);
        Eigen::VectorXd x = Eigen::VectorXd::Zero(sys.size());
        x[1] = 1e-5;
        const TimeMarchResult h =
            timeMarch(sys, x, 0.15);  // ~4 cycles, before stall limits the growth
        ASSERT_TRUE(h.status.converged) << r << ": " << h.status.reason;
        const CycleMeasures early = measureTail(
            std::vector<double>(h.time.begin(), h.time.begin() + h.time.size() / 4),
            std::vector<double>(h.tipTwist.begin(), h.tipTwist.begin() + h.time.size() / 4), 0.035);
        const CycleMeasures late = measureTail(h.time, h.tipTwist, 0.035);
        if (r < 1)
            EXPECT_LT(late.amplitude, 0.5 * early.amplitude);
        else
            EXPECT_GT(late.amplitude, 2 * early.amplitude);
    }
}

// model.md §11: with λ_M = 0 (Appendix D) the moment lag is the algebraic C_Mγ = α_M (a0M α +
// σ_M θ') = σ_M θ', not a state: 5 ONERA states per station, the full state reconstructs it
// from the motion, and the linearisation about a steady state has no zero eigenvalue (a state
// would add one, neutral, with a free constant).
TEST(TimeMarching, MomentLagWithZeroLambdaIsAlgebraic) {
    const AeroelasticModel& m = plate();
    ASSERT_EQ(m.onera().moment.lambda, 0.0);
    const double U = 15, th = units::degToRad(3);
    const AeroelasticTimeSystem sys(m, U, th);
    const int n = m.size(), ns = int(m.stations().size());
    EXPECT_EQ(sys.stationStates(), 5);
    EXPECT_EQ(sys.size(), 2 * n + 5 * ns);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(sys.size());
    x.segment(0, n) << 1e-3, 2e-3;
    x.segment(n, n) << 0.02, -0.05;  // q' per unit τ
    const auto& st = m.stations()[3];
    const double thetaDot = m.angleFactor() * st.pitch.dot(x.segment(n, n));
    EXPECT_NEAR(sys.oneraState(x, 3)[aero::kCmGamma], -units::kPi / 4 * thetaDot,
                1e-15 * std::abs(thetaDot));  // σ_M = −π/4 (Appendix D), a0M = 0
    const SteadyPoint s = solveSteady(m, U, th);
    ASSERT_TRUE(s.status.converged);
    const Eigen::VectorXd x0 = sys.steadyState(s.q);
    const int N = sys.size();
    Eigen::MatrixXd J(N, N);
    for (int j = 0; j < N; ++j) {
        Eigen::VectorXd xp = x0, xm = x0;
        xp[j] += 1e-7;
        xm[j] -= 1e-7;
        J.col(j) = (sys.derivative(xp) - sys.derivative(xm)) / 2e-7;
    }
    const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(J, false).eigenvalues();
    EXPECT_GT(ev.cwiseAbs().minCoeff(), 1e-3);  // per unit τ; the lags are ≥ 0.15
}

// The stall equation C_L2'' = −a C_L2' − r C_L2 − r [ΔC_L + e ΔC_L'(α) α'] at a station past the
// break, with the law of Appendix D at the instantaneous ΔC_L (a = 0.25 + 0.4 ΔC², √r = 0.2 +
// 0.23 ΔC², e = −2.7 ΔC², Re ≤ 340 000) and α' = θ' − h̄'' built from the q'' the system
// returns: the plunge and pitch accelerations enter the stall equation (its own apparent-mass
// terms), and leaving h̄'' out would change the result.
TEST(TimeMarching, StallEquationUsesTheInstantaneousLawAndTheAccelerations) {
    const AeroelasticModel& m = plate();
    const double U = 16, th = units::degToRad(12);
    ASSERT_LT(m.reynolds(U), 340000);
    const AeroelasticTimeSystem sys(m, U, th);
    const int n = m.size(), k = sys.stationStates();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(sys.size());
    x.segment(0, n) << 1e-3, 1.5e-3;
    x.segment(n, n) << 0.03, -0.02;
    for (int i = 2 * n; i < x.size(); ++i) x[i] = 0.01 * std::sin(0.7 * i);
    const Eigen::VectorXd dx = sys.derivative(x);
    const Eigen::VectorXd qdd = dx.segment(n, n);
    const double b = m.semiChord(), f = m.angleFactor();
    const int s = int(m.stations().size()) - 2;  // an outer station, past 10°
    const auto& st = m.stations()[s];
    const double alpha = f * (th + st.pitch.dot(x.head(n))) - f * st.heave.dot(x.segment(n, n)) / b;
    ASSERT_GT(alpha, units::degToRad(10));
    const double alphaDot = f * st.pitch.dot(x.segment(n, n)) - f * st.heave.dot(qdd) / b;
    const auto& lift = m.curves().lift;
    const double dC = lift.stallDeviation(alpha), d2 = dC * dC;
    const double a = 0.25 + 0.4 * d2, sr = 0.2 + 0.23 * d2, r = sr * sr, e = -2.7 * d2;
    const aero::OneraState full = sys.oneraState(x, s);
    const double expected = -a * full[aero::kCl2Dot] - r * full[aero::kCl2] -
                            r * (dC + e * lift.stallDeviationDerivative(alpha) * alphaDot);
    ASSERT_EQ(k, 5);
    const int o = 2 * n + k * s + 2;  // C_L2' in the block (C_Lγ, C_L2, C_L2', C_M2, C_M2')
    EXPECT_NEAR(dx[o], expected, 1e-12 * std::abs(expected));
    const double withoutPlunge =
        -a * full[aero::kCl2Dot] - r * full[aero::kCl2] -
        r * (dC + e * lift.stallDeviationDerivative(alpha) * f * st.pitch.dot(x.segment(n, n)));
    EXPECT_GT(std::abs(withoutPlunge - expected), 1e-6 * std::abs(expected));
}

// Drag has no lag (model.md §11): the static polar at the instantaneous angle, never from the
// unsteady ONERA lift. So a change of a station's lift lag state C_Lγ moves q'' through the lift
// alone — the same with drag on and off — and a stalled steady state with drag is an
// equilibrium of the marched system (the steady solve uses the same polar).
TEST(TimeMarching, DragIsTheStaticPolarNotTheUnsteadyLift) {
    const double U = 16, th = units::degToRad(12);
    AeroelasticConfig off;
    off.drag = false;
    const AeroelasticModel noDrag(structure::bundledSpecimen("P-0290"), off);
    const AeroelasticTimeSystem a(plate(), U, th), b(noDrag, U, th);
    const SteadyPoint s = solveSteady(plate(), U, th);
    ASSERT_TRUE(s.status.converged);
    EXPECT_GT(s.stalledFraction, 0);
    const Eigen::VectorXd x0 = a.steadyState(s.q);
    const Eigen::VectorXd dx = a.derivative(x0);
    EXPECT_LT(dx.head(4).cwiseAbs().maxCoeff(), 1e-9 * s.q.norm() * U / plate().semiChord());
    EXPECT_LT(dx.tail(dx.size() - 4).cwiseAbs().maxCoeff(), 1e-10);
    const int n = plate().size(), j = 2 * n + a.stationStates() * 5 + aero::kClGamma;
    Eigen::VectorXd xp = x0;
    xp[j] += 1e-3;
    const Eigen::VectorXd withDrag = (a.derivative(xp) - a.derivative(x0)).segment(n, n);
    const Eigen::VectorXd y0 = b.steadyState(s.q);
    Eigen::VectorXd yp = y0;
    yp[j] += 1e-3;
    const Eigen::VectorXd without = (b.derivative(yp) - b.derivative(y0)).segment(n, n);
    EXPECT_LT((withDrag - without).norm(), 1e-9 * without.norm());
}

TEST(TimeMarching, RejectsBadInput) {
    EXPECT_THROW(AeroelasticTimeSystem(plate(), -1, 0), InputError);
    EXPECT_THROW(AeroelasticTimeSystem(plate(), 10, units::degToRad(90)), InputError);
    AeroelasticTimeSystem sys(plate(), 10, 0);
    EXPECT_THROW(timeMarch(sys, Eigen::VectorXd::Zero(3), 1.0), InputError);
    EXPECT_THROW(timeMarch(sys, Eigen::VectorXd::Zero(sys.size()), -1.0), InputError);
}
