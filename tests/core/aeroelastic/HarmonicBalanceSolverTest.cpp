// The harmonic-balance limit-cycle solver: the linear limit against U-g, the result object
// (why it did not converge, as a code), the guesses it starts from and the far-branch check.
#include "core/aeroelastic/HarmonicBalanceSolver.h"
#include "core/aeroelastic/SteadyDeflection.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/numerics/NewtonSolver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

using namespace flutter;
using namespace flutter::aeroelastic;
using namespace flutter::numerics;

namespace {
AeroelasticModel model(const char* code, AeroelasticConfig c = {}) {
    return AeroelasticModel(structure::bundledSpecimen(code), c);
}
}  // namespace

// At vanishing amplitude and zero root angle the HB (stall and drag on) lands on the U-g
// flutter point, from a guess 10–15% off in k and U with the in-vacuo torsion mode as shape.
TEST(HarmonicBalanceSolver, VanishingAmplitudeReproducesUgFlutter) {
    for (const char* code : {"P-0290", "P+1520", "W-9002", "W-1520"}) {
        const AeroelasticModel m = model(code);
        const UgResult ug = analyzeUg(m);
        ASSERT_FALSE(ug.flutter.empty()) << code;
        const FlutterPoint& f = ug.flutter.front();
        const double amp = units::degToRad(0.05);
        HarmonicBalanceProblem pb(m, AmplitudeParameter::TipTwist, amp, LcoLine::ConstantRootAngle,
                                  0.0, f.velocity);
        HarmonicState g;
        g.q = ModalHarmonics::zero(2);
        g.q.sin[1] = amp / m.tipTwistShape()[1];
        g.k = 1.15 * f.k;
        g.velocity = 0.9 * f.velocity;
        const LcoPoint p = solveLco(pb, g);
        ASSERT_TRUE(p.status.converged) << code << ": " << p.status.reason;
        EXPECT_EQ(p.status.code, SolverReason::Converged);
        EXPECT_NEAR(p.state.velocity, f.velocity, 0.005 * f.velocity) << code;
        EXPECT_NEAR(p.frequencyHz, f.frequencyHz, 0.005 * f.frequencyHz) << code;
        EXPECT_LT(p.status.residualNorm, 1e-10);
        EXPECT_NEAR(p.tipTwist.sin, amp, 1e-15);
        EXPECT_EQ(p.tipTwist.cos, 0.0);
        EXPECT_FALSE(p.farBranch);
    }
}

// The result says why it did not converge: two iterations from a poor guess are not enough.
TEST(HarmonicBalanceSolver, ReportsNonConvergence) {
    const AeroelasticModel m = model("P-0290");
    HarmonicBalanceProblem pb(m, AmplitudeParameter::TipTwist, 0.01, LcoLine::ConstantRootAngle,
                              0.0, 20.0);
    HarmonicState g;
    g.q = ModalHarmonics::zero(2);
    g.k = 0.6;
    g.velocity = 8;
    NewtonOptions o;
    o.maxIterations = 2;
    const LcoPoint p = solveLco(pb, g, o);
    EXPECT_FALSE(p.status.converged);
    EXPECT_NE(p.status.code, SolverReason::Converged);
    EXPECT_NE(p.status.code, SolverReason::NotRun);
    EXPECT_FALSE(p.status.reason.empty());
}

// Both Jacobians (automatic differentiation and central differences) land on the same root
// (the vanishing-amplitude flutter point of P-0290).
TEST(HarmonicBalanceSolver, AutoDiffAndCentralDifferenceSolvesAgree) {
    const AeroelasticModel m = model("P-0290");
    const UgResult ug = analyzeUg(m);
    ASSERT_FALSE(ug.flutter.empty());
    const FlutterPoint& f = ug.flutter.front();
    const double amp = units::degToRad(0.05);
    const HarmonicBalanceProblem pb(m, AmplitudeParameter::TipTwist, amp,
                                    LcoLine::ConstantRootAngle, 0.0, f.velocity);
    const HarmonicState g = guessFromUg(m, f, AmplitudeParameter::TipTwist, amp, 0.0);
    NewtonOptions ad, fd;
    fd.jacobian = JacobianMethod::CentralDifference;
    const LcoPoint a = solveLco(pb, g, ad), b = solveLco(pb, g, fd);
    ASSERT_TRUE(a.status.converged) << a.status.reason;
    ASSERT_TRUE(b.status.converged) << b.status.reason;
    EXPECT_NEAR(a.state.velocity, b.state.velocity, 1e-8 * f.velocity);
    EXPECT_NEAR(a.state.k, b.state.k, 1e-9);
}

// A guess from a modal phasor shape: the fixed mode's sine is the amplitude and its cosine 0
// (the phase is fixed), the other modes keep their complex ratio to it, the mean is the
// steady deflection at (U, θ_R), and the tip outputs and frequency follow from the state.
TEST(HarmonicBalanceSolver, GuessFromShapeFixesThePhaseAndKeepsTheShape) {
    const AeroelasticModel m = model("W-0290");
    Eigen::VectorXcd shape(2);
    shape << std::complex<double>(0.3, -0.7), std::complex<double>(-1.2, 0.4);
    const double k = 0.2, U = 20, th = units::degToRad(3), amp = units::degToRad(0.5);
    const HarmonicState s = guessFromShape(m, shape, k, U, AmplitudeParameter::TipTwist, amp, th);
    const int t = m.torsionIndex();
    EXPECT_NEAR(m.tipTwistShape().dot(s.q.sin), amp, 1e-15);
    EXPECT_EQ(s.q.cos[t], 0.0);
    const std::complex<double> X0(s.q.cos[0], -s.q.sin[0]), Xt(s.q.cos[t], -s.q.sin[t]);
    EXPECT_LT(std::abs(X0 / Xt - shape[0] / shape[t]), 1e-14);
    EXPECT_EQ(s.k, k);
    EXPECT_EQ(s.velocity, U);
    EXPECT_EQ(s.rootAngle, th);
    const SteadyPoint sp = solveSteady(m, U, th);
    ASSERT_TRUE(sp.status.converged);
    EXPECT_LT((s.q.mean - sp.q).norm(), 1e-14 * sp.q.norm());
    LcoPoint p;
    p.state = s;
    fillTipOutputs(m, p);
    EXPECT_NEAR(p.frequencyHz, units::radPerSToHz(k * U / m.semiChord()), 1e-12);
    EXPECT_NEAR(p.tipTwist.amplitude(), amp, 1e-15);
    EXPECT_NEAR(p.tipDeflection.mean, sp.tipDeflection, 1e-15);
}

// The far-branch check compares with the U-g flutter points.
TEST(HarmonicBalanceSolver, FlagsTheFarHighSpeedLowFrequencyBranch) {
    UgResult ug;
    ug.flutter.push_back({20.0, 25.0, 0.2, 1, "1st torsion"});
    LcoPoint far, near;
    far.state.k = 0.05;
    far.state.velocity = 60;
    near.state.k = 0.22;
    near.state.velocity = 18;
    flagFarBranch(far, ug);
    flagFarBranch(near, ug);
    EXPECT_TRUE(far.farBranch);
    EXPECT_NE(far.note.find("far high-speed"), std::string::npos);
    EXPECT_FALSE(near.farBranch);
    EXPECT_TRUE(near.note.empty());
}
