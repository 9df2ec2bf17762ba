// Harmonic-balance limit cycles: the linear limit against U-g, the stall harmonics against the
// static curve's slope, the result object and the far-branch check.
#include "core/aeroelastic/HarmonicBalanceSolver.h"
#include "core/aeroelastic/LcoContinuation.h"
#include "core/aeroelastic/SteadyDeflection.h"
#include "core/aeroelastic/SteadyStability.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/numerics/NewtonSolver.h"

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

// At vanishing amplitude and zero root angle the HB (stall and drag on) lands on the U-g
// flutter point, from a guess 10–15% off in k and U with the in-vacuo torsion mode as shape.
TEST(HarmonicBalance, VanishingAmplitudeReproducesUgFlutter) {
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
        EXPECT_NEAR(p.state.velocity, f.velocity, 0.005 * f.velocity) << code;
        EXPECT_NEAR(p.frequencyHz, f.frequencyHz, 0.005 * f.frequencyHz) << code;
        EXPECT_LT(p.status.residualNorm, 1e-10);
        EXPECT_NEAR(p.tipTwist.sin, amp, 1e-15);
        EXPECT_EQ(p.tipTwist.cos, 0.0);
        EXPECT_FALSE(p.farBranch);
    }
}

// Quasi-static limit (k → 0) of the nonlinear modal forces: a small oscillation about a
// stalled mean has the first harmonic J·q_s, J the steady Jacobian built from the static
// curves' slopes — an independent check of the Fourier stall harmonics inside the strip sum
// (the ONERA transfers tend to C(0) = 1, H(0) = −1). Errors: O(k) from the lags, O(a) from the
// curvature of ΔC (here zero: the Appendix C pieces are linear between breaks).
TEST(HarmonicBalance, QuasiStaticFirstHarmonicEqualsSteadySlope) {
    AeroelasticConfig c;
    c.drag = false;
    const AeroelasticModel m = model("W-0290", c);
    const double U = 16, th = units::degToRad(13);
    ModalHarmonics q = ModalHarmonics::zero(2);
    q.mean << 0.002, 0.0015;
    q.sin << 1e-7, 2e-7;
    const ModalHarmonics Q = modalForces(m, q, 1e-7, U, th);
    const double s = 0.5 * m.rho() * U * U * m.chord() * m.length();
    const Eigen::VectorXd lin = -(steadyJacobian(m, q.mean, U, th) * s - m.structure().K) * q.sin;
    EXPECT_LT((Q.sin - lin).norm(), 1e-4 * lin.norm())
        << Q.sin.transpose() << " vs " << lin.transpose();
    EXPECT_LT(Q.cos.norm(), 1e-4 * lin.norm());
}

// The result says why it did not converge.
TEST(HarmonicBalance, ReportsNonConvergence) {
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
    EXPECT_FALSE(p.status.reason.empty());
    EXPECT_NE(p.status.reason, "converged");
}

TEST(HarmonicBalance, RejectsBadInput) {
    const AeroelasticModel m = model("P-0290");
    EXPECT_THROW(HarmonicBalanceProblem(m, AmplitudeParameter::TipTwist, 0.0,
                                        LcoLine::ConstantRootAngle, 0.0, 20.0),
                 InputError);
    EXPECT_THROW(HarmonicBalanceProblem(m, AmplitudeParameter::TipDeflection, 0.01,
                                        LcoLine::ConstantVelocity, -5.0, 20.0),
                 InputError);
    AeroelasticConfig c;
    c.modes = 1;
    const AeroelasticModel m1 = model("P-0290", c);
    EXPECT_THROW(HarmonicBalanceProblem(m1, AmplitudeParameter::TipTwist, 0.01,
                                        LcoLine::ConstantRootAngle, 0.0, 20.0),
                 InputError);
    EXPECT_THROW(flutterBoundary(m, {units::degToRad(91)}), InputError);
    EXPECT_THROW(lcoLine(m, AmplitudeParameter::TipTwist, LcoLine::ConstantRootAngle, 0.0, {0.0}),
                 InputError);
}

// The far-branch check compares with the U-g flutter points.
TEST(HarmonicBalance, FlagsTheFarHighSpeedLowFrequencyBranch) {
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
}

// Amplitude continuation on a constant-root-angle line: every point converges, each is a root
// of the full residual, and the fixed sine is the requested amplitude.
TEST(HarmonicBalance, AmplitudeContinuationGivesRootsOfTheFullResidual) {
    const AeroelasticModel m = model("P-0290");
    std::vector<double> amps;
    for (double d : {0.05, 0.5, 1.0, 2.0, 3.0}) amps.push_back(units::degToRad(d));
    const LcoLineResult r = lcoLine(m, AmplitudeParameter::TipTwist, LcoLine::ConstantRootAngle,
                                    units::degToRad(2), amps);
    ASSERT_TRUE(r.status.converged) << r.status.reason;
    ASSERT_EQ(r.points.size(), amps.size());
    for (size_t i = 0; i < amps.size(); ++i) {
        const LcoPoint& p = r.points[i];
        HarmonicBalanceProblem pb(m, AmplitudeParameter::TipTwist, amps[i],
                                  LcoLine::ConstantRootAngle, p.state.rootAngle, p.state.velocity);
        EXPECT_LT(pb.stateResidual(p.state).lpNorm<Eigen::Infinity>(), 1e-9);
        EXPECT_NEAR(p.tipTwist.sin, amps[i], 1e-14);
        EXPECT_NEAR(p.state.rootAngle, units::degToRad(2), 1e-15);
    }
}

// Second method for the flutter boundary: the HB at small amplitude and root angle θ_R must sit
// where the time-marching system linearised about the steady deflection loses stability
// (eigenvalues of its Jacobian — no harmonic balance involved). [0_2/90]s plate, 2° and 5°.
TEST(HarmonicBalance, FlutterBoundaryEqualsOnsetOfSteadyInstability) {
    const AeroelasticModel m = model("P-0290");
    const auto fb = flutterBoundary(m, {units::degToRad(2), units::degToRad(5)});
    ASSERT_TRUE(fb.status.converged) << fb.status.reason;
    for (const auto& b : fb.points) {
        std::vector<double> vs;
        for (double r = 0.9; r <= 1.1 + 1e-9; r += 0.005) vs.push_back(r * b.velocity);
        const SteadyOnset o = steadyInstabilityOnset(m, b.rootAngle, vs);
        ASSERT_TRUE(o.found);
        EXPECT_NEAR(o.velocity, b.velocity, 0.005 * b.velocity) << units::radToDeg(b.rootAngle);
        EXPECT_NEAR(o.frequencyHz, b.frequencyHz, 0.015 * b.frequencyHz)
            << units::radToDeg(b.rootAngle);
    }
}
