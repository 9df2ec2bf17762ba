// Limit-cycle lines (LcoContinuation.h): amplitude continuation gives roots of the full
// residual, and a constant-velocity line starts where the flutter boundary passes its speed.
#include "core/aeroelastic/LcoContinuation.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace flutter;
using namespace flutter::aeroelastic;

namespace {
const AeroelasticModel& plate() {
    static const AeroelasticModel m(structure::bundledSpecimen("P-0290"), {});
    return m;
}
}  // namespace

// Amplitude continuation on a constant-root-angle line: every point converges, each is a root
// of the full residual, and the fixed sine is the requested amplitude.
TEST(LcoContinuation, AmplitudeContinuationGivesRootsOfTheFullResidual) {
    const AeroelasticModel& m = plate();
    std::vector<double> amps;
    for (double d : {0.05, 0.5, 1.0, 2.0, 3.0}) amps.push_back(units::degToRad(d));
    const LcoLineResult r = lcoLine(m, AmplitudeParameter::TipTwist, LcoLine::ConstantRootAngle,
                                    units::degToRad(2), amps);
    ASSERT_TRUE(r.status.converged) << r.status.reason;
    EXPECT_EQ(r.status.code, SolverReason::Converged);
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

// A constant-velocity line at 19 m/s: its first point (0.05° tip twist) is a root of the full
// residual at U = 19 m/s, and the boundary continued independently to that point's root angle
// (constant-root-angle problem, unknown U) gives 19 m/s back to the Newton tolerance. (At 18
// and 20–25 m/s the 0.05° start, interpolated between boundary points 1° apart, stops with "no
// descent" at the kinked small-amplitude residual described in LcoOnsetStart.h; 0.5° starts
// converge. docs/validation-aeroelastic.md, known limitations.)
TEST(LcoContinuation, ConstantVelocityLineStartsWhereTheBoundaryPassesItsSpeed) {
    const AeroelasticModel& m = plate();
    const double amp = units::degToRad(0.05);
    const LcoLineResult r = lcoLine(m, AmplitudeParameter::TipTwist, LcoLine::ConstantVelocity,
                                    19.0, {amp, units::degToRad(0.2)});
    ASSERT_EQ(r.points.size(), 2u);
    ASSERT_TRUE(r.status.converged) << r.status.reason << ": " << r.points[0].status.reason << " / "
                                    << r.points[1].status.reason;
    const LcoPoint& p = r.points.front();
    EXPECT_EQ(p.state.velocity, 19.0);
    HarmonicBalanceProblem pb(m, AmplitudeParameter::TipTwist, amp, LcoLine::ConstantVelocity, 19.0,
                              19.0);
    EXPECT_LT(pb.stateResidual(p.state).lpNorm<Eigen::Infinity>(), 1e-9);
    const FlutterBoundaryResult fb = flutterBoundary(m, {p.state.rootAngle});
    ASSERT_TRUE(fb.status.converged) << fb.status.reason;
    EXPECT_NEAR(fb.points.back().velocity, 19.0, 1e-6 * 19.0);
    EXPECT_NEAR(fb.points.back().frequencyHz, p.frequencyHz, 1e-6 * p.frequencyHz);
}

TEST(LcoContinuation, RejectsBadInput) {
    const AeroelasticModel& m = plate();
    EXPECT_THROW(lcoLine(m, AmplitudeParameter::TipTwist, LcoLine::ConstantRootAngle, 0.0, {0.0}),
                 InputError);
    EXPECT_THROW(lcoLine(m, AmplitudeParameter::TipTwist, LcoLine::ConstantRootAngle, 0.0, {}),
                 InputError);
    EXPECT_THROW(lcoLine(m, AmplitudeParameter::TipTwist, LcoLine::ConstantRootAngle,
                         units::degToRad(95), {0.01}),
                 InputError);
    EXPECT_THROW(lcoLine(m, AmplitudeParameter::TipTwist, LcoLine::ConstantVelocity, -3.0, {0.01}),
                 InputError);
    EXPECT_THROW(lcoOverAmplitude(m, AmplitudeParameter::TipTwist, LcoLine::ConstantRootAngle, 0.0,
                                  {}, HarmonicState{}),
                 InputError);
}
