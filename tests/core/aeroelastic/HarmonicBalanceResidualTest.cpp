// The harmonic-balance residual (2-73): it vanishes on the U-g flutter solution in the linear
// limit, its cubic terms are the harmonics of the cubed motion, its Jacobian by forward-mode
// automatic differentiation agrees with central finite differences, and Newton converges
// quadratically with it.
#include "core/aeroelastic/HarmonicBalanceResidual.h"
#include "core/aeroelastic/HarmonicBalanceSolver.h"
#include "core/aeroelastic/LcoContinuation.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/numerics/NewtonSolver.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace flutter;
using namespace flutter::aeroelastic;
using namespace flutter::numerics;

namespace {
AeroelasticModel model(const char* code, AeroelasticConfig c = {}) {
    return AeroelasticModel(structure::bundledSpecimen(code), c);
}

// Smallest distance [rad] of any station's swing extreme α0 ± α_v from a curve break (lift,
// moment, and the profile drag's |α| kink at 0): the residual is smooth only away from these.
double kinkDistance(const AeroelasticModel& m, const HarmonicState& s, int* stalled,
                    int* unstalled) {
    std::vector<StationLoads> st;
    modalForces(m, s.q, s.k, s.velocity, s.rootAngle, {}, &st);
    std::vector<double> breaks{0.0};
    for (const auto* c : {&m.curves().lift, &m.curves().moment})
        for (const auto& r : c->regions()) breaks.insert(breaks.end(), {r.start, -r.start});
    double d = 1e300;
    *stalled = *unstalled = 0;
    for (const auto& L : st) {
        const double av = std::hypot(L.alphaS, L.alphaC);
        for (double b : breaks)
            d = std::min({d, std::abs(L.alpha0 + av - b), std::abs(L.alpha0 - av - b)});
        ++*(L.stalled ? stalled : unstalled);
    }
    return d;
}

// Central differences with the step chosen from the curvature, column by column: the error of
// (R(x+h) − R(x−h))/2h is ≈ h²|R'''|/6 + ε|R|/h, smallest at h = (3ε|R|/|R'''|)^(1/3); R''' is
// estimated with the 5-point stencil at H = 1e-4 (1 + |x_j|) (its own error is O(H²), and it
// spans ±2H, far less than the kink distance the states keep).
Eigen::MatrixXd curvatureStepFd(const HarmonicBalanceProblem& pb, const Eigen::VectorXd& x) {
    const Eigen::VectorXd r0 = pb.residual(x);
    Eigen::MatrixXd J(r0.size(), x.size());
    const double eps = std::numeric_limits<double>::epsilon();
    for (int j = 0; j < x.size(); ++j) {
        auto at = [&](double d) {
            Eigen::VectorXd z = x;
            z[j] += d;
            return Eigen::VectorXd(pb.residual(z));
        };
        const double H = 1e-4 * (1 + std::abs(x[j]));
        const Eigen::VectorXd r3 =
            (at(2 * H) - 2 * at(H) + 2 * at(-H) - at(-2 * H)) / (2 * H * H * H);
        const double third = std::max(r3.lpNorm<Eigen::Infinity>(), 1e-300);
        const double h =
            std::clamp(std::cbrt(3 * eps * std::max(r0.lpNorm<Eigen::Infinity>(), 1.0) / third),
                       1e-9 * (1 + std::abs(x[j])), H);
        J.col(j) = (at(h) - at(-h)) / (2 * h);
    }
    return J;
}

HarmonicState randomState(const AeroelasticModel& m, std::mt19937& g, AmplitudeParameter par,
                          double amp) {
    std::uniform_real_distribution<double> u(0, 1);
    const int n = m.size(), t = m.torsionIndex();
    const Eigen::VectorXd ts = m.tipTwistShape(), ds = m.tipDeflectionShape();
    HarmonicState s;
    s.q = ModalHarmonics::zero(n);
    s.k = 0.1 + 0.3 * u(g);
    s.velocity = 15 + 15 * u(g);
    s.rootAngle = units::degToRad(3 + 5 * u(g));
    // Mean: tip twist 2°–8° on the torsion mode, 0–15 mm bending; root + tip puts the outer
    // span past the 10° break and leaves the root below it.
    s.q.mean[0] = 0.015 * u(g) / ds[0];
    s.q.mean[t] = units::degToRad(2 + 6 * u(g)) / ts[t];
    for (int i = 0; i < n; ++i) {
        const double scale = i == t ? units::degToRad(2) / ts[t] : 0.005 / ds[i];
        s.q.sin[i] = scale * (2 * u(g) - 1);
        s.q.cos[i] = scale * (2 * u(g) - 1);
    }
    const int p = par == AmplitudeParameter::TipTwist ? t : 0;
    s.q.sin[p] = amp / (par == AmplitudeParameter::TipTwist ? ts[p] : ds[p]);
    s.q.cos[p] = 0;
    return s;
}

void expectAdMatchesFd(const AeroelasticModel& m, const char* what) {
    std::mt19937 g(20261214);
    int checked = 0, draws = 0;
    for (AmplitudeParameter par : {AmplitudeParameter::TipTwist, AmplitudeParameter::TipDeflection})
        for (LcoLine line : {LcoLine::ConstantRootAngle, LcoLine::ConstantVelocity})
            for (int trial = 0; trial < 3;) {
                const double amp =
                    par == AmplitudeParameter::TipTwist ? units::degToRad(1.5) : 0.004;
                const HarmonicState s = randomState(m, g, par, amp);
                ASSERT_LT(++draws, 500)
                    << what << ": no state away from the kinks with stalled and unstalled stations";
                int ns = 0, nu = 0;
                // Redraw states too close to a kink, and states without both stalled and unstalled
                // stations.
                if (kinkDistance(m, s, &ns, &nu) < units::degToRad(0.05) || ns == 0 || nu == 0)
                    continue;
                ++trial;
                const double fixed = line == LcoLine::ConstantRootAngle ? s.rootAngle : s.velocity;
                const HarmonicBalanceProblem pb(m, par, amp, line, fixed, 20.0);
                const Eigen::VectorXd x = pb.pack(s);
                const Eigen::MatrixXd Jad = pb.jacobian(x, JacobianMethod::AutoDiff);
                const Eigen::MatrixXd Jfd = curvatureStepFd(pb, x);
                ASSERT_TRUE(Jad.allFinite());
                for (int j = 0; j < x.size(); ++j) {
                    const double scale = Jad.col(j).lpNorm<Eigen::Infinity>();
                    ASSERT_GT(scale, 0) << what << " column " << j;
                    EXPECT_LT((Jad.col(j) - Jfd.col(j)).lpNorm<Eigen::Infinity>(), 1e-6 * scale)
                        << what << " par " << int(par) << " line " << int(line) << " column " << j
                        << "\nAD\n"
                        << Jad << "\nFD\n"
                        << Jfd;
                }
                // The AD residual value is the double residual.
                EXPECT_LT((pb.residual(x) -
                           pb.residual<aero::AdScalar>(x.cast<aero::AdScalar>())
                               .unaryExpr([](const aero::AdScalar& a) { return a.value(); }))
                              .lpNorm<Eigen::Infinity>(),
                          1e-14 * std::max(1.0, pb.residual(x).lpNorm<Eigen::Infinity>()));
                ++checked;
            }
    EXPECT_EQ(checked, 12);
}
}  // namespace

// Random states on both lines and both amplitude parameters, stall and drag on (default
// configuration), the [0_2/90]s plate, 2 modes.
TEST(HarmonicBalanceResidual, AutoDiffMatchesCentralDifferencesPlate) {
    expectAdMatchesFd(model("P-0290"), "P-0290");
}

// The same with 3 modes and cubic stiffening (2-13) on the wash-in wing: K22^C chosen so the
// cubic term equals the linear torsion stiffness at a 5° tip twist.
TEST(HarmonicBalanceResidual, AutoDiffMatchesCentralDifferencesWingCubicThreeModes) {
    AeroelasticConfig c;
    c.modes = 3;
    const AeroelasticModel lin = model("W-1520", c);
    const int t = lin.torsionIndex();
    const double qt = units::degToRad(5) / lin.tipTwistShape()[t];
    c.cubicStiffening = true;
    c.cubicTorsion = lin.structure().K(t, t) / (qt * qt);
    const AeroelasticModel m = model("W-1520", c);
    ASSERT_GT(m.cubicTorsion(), 0);
    expectAdMatchesFd(m, "W-1520 cubic, 3 modes");
}

// Newton with the AD Jacobian converges quadratically near a root: from a converged P-0290
// cycle (θ_R = 6°, 2° tip twist, stalled outer span) perturbed by 1e-3 in every scaled unknown,
// full Newton steps give r_{i+1} ≤ C r_i² with one C while r_i is above the round-off floor
// (the ratio r_{i+1}/r_i² stays bounded as r_i falls by orders of magnitude: linear convergence
// would make it grow like 1/r_i).
TEST(HarmonicBalanceResidual, NewtonWithAutoDiffConvergesQuadratically) {
    const AeroelasticModel m = model("P-0290");
    const double th = units::degToRad(6);
    const LcoLineResult line =
        lcoLine(m, AmplitudeParameter::TipTwist, LcoLine::ConstantRootAngle, th,
                {units::degToRad(0.5), units::degToRad(1), units::degToRad(2)});
    ASSERT_TRUE(line.status.converged) << line.status.reason;
    const LcoPoint& sol = line.points.back();
    int ns = 0, nu = 0;
    ASSERT_GT(kinkDistance(m, sol.state, &ns, &nu), units::degToRad(0.2));
    ASSERT_GT(ns, 0);
    const HarmonicBalanceProblem pb(m, AmplitudeParameter::TipTwist, units::degToRad(2),
                                    LcoLine::ConstantRootAngle, th, sol.state.velocity);
    Eigen::VectorXd x = pb.pack(sol.state);
    x.array() += 1e-3;
    std::vector<double> r{pb.residual(x).norm()};
    for (int i = 0; i < 8 && r.back() > 1e-13; ++i) {
        x -= pb.jacobian(x).fullPivLu().solve(pb.residual(x));
        r.push_back(pb.residual(x).norm());
    }
    ASSERT_LT(r.back(), 1e-12);
    ASSERT_GE(r.size(), 4u);  // at least three steps above the floor to compare
    std::vector<double> ratio;
    for (std::size_t i = 0; i + 1 < r.size(); ++i)
        if (r[i + 1] > 1e-12) ratio.push_back(r[i + 1] / (r[i] * r[i]));
    ASSERT_GE(ratio.size(), 2u);
    for (double q : ratio)
        EXPECT_LT(q, 10 * ratio.front()) << "residuals " << ::testing::PrintToString(r);
    // And the order estimate log(r2/r1)/log(r1/r0) ≈ 2 on the first steps.
    const double order = std::log(r[2] / r[1]) / std::log(r[1] / r[0]);
    EXPECT_GT(order, 1.7) << ::testing::PrintToString(r);
}

// In the linear limit (θ_R = 0: no drag; 1e-4° of tip twist: no station reaches the stall
// break) the residual is (K − ω²M) X − ½ρU² A(k) X on the phasors: zero on the U-g flutter
// eigenvector at its k and U, where [M + ρb²A/(2k²)] X = K X/ω² (model.md §8). The U-g point is
// located by bisection in k to ~1e-10 in g, so the residual is that small relative to the
// structural term alone.
TEST(HarmonicBalanceResidual, VanishesOnTheUgFlutterEigenvectorInTheLinearLimit) {
    for (const char* code : {"P-0290", "W+1520"}) {
        const AeroelasticModel m = model(code);
        const UgResult ug = analyzeUg(m);
        ASSERT_FALSE(ug.flutter.empty()) << code;
        const FlutterPoint& f = ug.flutter.front();
        const double amp = units::degToRad(1e-4);
        const HarmonicBalanceProblem pb(m, AmplitudeParameter::TipTwist, amp,
                                        LcoLine::ConstantRootAngle, 0.0, f.velocity);
        const HarmonicState s = guessFromUg(m, f, AmplitudeParameter::TipTwist, amp, 0.0);
        const Eigen::VectorXd r = pb.stateResidual(s);
        const double w2 = std::pow(f.k * f.velocity / m.semiChord(), 2);
        const double scale = 0.5 * m.rho() * f.velocity * f.velocity * m.chord() * m.length();
        const double structural = (m.structure().K * s.q.sin).norm() / scale +
                                  w2 * (m.structure().M * s.q.sin).norm() / scale;
        EXPECT_LT(r.lpNorm<Eigen::Infinity>(), 1e-6 * structural) << code << "\n" << r;
        EXPECT_LT(r.head(m.size()).lpNorm<Eigen::Infinity>(), 1e-12 * structural) << code;
    }
}

// The cubic torsion terms (2-13) of the residual against the harmonics of K22^C q_t(τ)³ by the
// rectangle rule over one period (exact for trigonometric polynomials of degree < 64): mean
// K22^C (q_o² + 1.5 (q_s² + q_c²)) q_o, first harmonic K22^C (3 q_o² + 0.75 (q_s² + q_c²)) q_{s,c}.
TEST(HarmonicBalanceResidual, CubicTermsAreTheHarmonicsOfTheCubedMotion) {
    AeroelasticConfig c;
    const AeroelasticModel lin = model("W-0290", c);
    c.cubicStiffening = true;
    c.cubicTorsion = 3e6;
    const AeroelasticModel cub = model("W-0290", c);
    HarmonicState s;
    s.q = ModalHarmonics::zero(2);
    s.q.mean << 1e-3, 2.5e-3;
    s.q.sin << 4e-4, 1.5e-3;
    s.q.cos << -2e-4, -7e-4;
    s.k = 0.2;
    s.velocity = 18;
    s.rootAngle = units::degToRad(4);
    const int t = cub.torsionIndex();
    const auto residualOf = [&](const AeroelasticModel& m) {
        return HarmonicBalanceProblem(m, AmplitudeParameter::TipTwist, 0.01,
                                      LcoLine::ConstantRootAngle, s.rootAngle, 18.0)
            .stateResidual(s);
    };
    const double scale = 0.5 * lin.rho() * 18 * 18 * lin.chord() * lin.length();
    const Eigen::VectorXd d = (residualOf(cub) - residualOf(lin)) * scale;
    double mean = 0, sn = 0, cs = 0;
    const int N = 64;
    for (int i = 0; i < N; ++i) {
        const double p = 2 * units::kPi * i / N;
        const double q = s.q.mean[t] + s.q.sin[t] * std::sin(p) + s.q.cos[t] * std::cos(p);
        const double f = 3e6 * q * q * q;
        mean += f / N;
        sn += 2 * f * std::sin(p) / N;
        cs += 2 * f * std::cos(p) / N;
    }
    EXPECT_NEAR(d[t], mean, 1e-9 * std::abs(mean));
    EXPECT_NEAR(d[2 + t], sn, 1e-9 * std::abs(sn));
    EXPECT_NEAR(d[4 + t], cs, 1e-9 * std::abs(cs));
    for (int i = 0; i < 6; ++i) {
        if (i % 2 != t) {
            EXPECT_EQ(d[i], 0.0) << i;  // only the torsion rows
        }
    }
}

TEST(HarmonicBalanceResidual, RejectsBadInput) {
    const AeroelasticModel m = model("P-0290");
    EXPECT_THROW(HarmonicBalanceProblem(m, AmplitudeParameter::TipTwist, 0.0,
                                        LcoLine::ConstantRootAngle, 0.0, 20.0),
                 InputError);
    EXPECT_THROW(HarmonicBalanceProblem(m, AmplitudeParameter::TipDeflection, 0.01,
                                        LcoLine::ConstantVelocity, -5.0, 20.0),
                 InputError);
    EXPECT_THROW(HarmonicBalanceProblem(m, AmplitudeParameter::TipTwist, 0.01,
                                        LcoLine::ConstantRootAngle, 0.0, 0.0),
                 InputError);
    AeroelasticConfig c;
    c.modes = 1;
    const AeroelasticModel m1 = model("P-0290", c);
    EXPECT_THROW(HarmonicBalanceProblem(m1, AmplitudeParameter::TipTwist, 0.01,
                                        LcoLine::ConstantRootAngle, 0.0, 20.0),
                 InputError);
    HarmonicBalanceProblem pb(m, AmplitudeParameter::TipTwist, 0.01, LcoLine::ConstantRootAngle,
                              0.0, 20.0);
    EXPECT_THROW(pb.setAmplitude(0.0), InputError);
    EXPECT_THROW(pb.setAmplitude(NAN), InputError);
}
