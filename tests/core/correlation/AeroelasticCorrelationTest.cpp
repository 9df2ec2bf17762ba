#include "core/correlation/AeroelasticCorrelation.h"
#include "core/common/Units.h"
#include "core/structure/Specimen.h"

#include <gtest/gtest.h>

using namespace flutter;

namespace {
lab::WindTunnelRun run(int seq, double u, double thetaDeg, bool flutter, double f = 0,
                       lab::RunStatus status = lab::RunStatus::Complete) {
    lab::WindTunnelRun r;
    r.sequence = seq;
    r.velocity = u;
    r.rootAngle = units::degToRad(thetaDeg);
    r.flutterObserved = flutter;
    if (f > 0) r.frequency = f;
    r.status = status;
    return r;
}
const aeroelastic::AeroelasticModel& model() {
    static const aeroelastic::AeroelasticModel m(structure::bundledSpecimen("P-0290"));
    return m;
}
}  // namespace

TEST(AeroelasticCorrelation, MeasuredOnsetIsTheLowestFlutteringRunPerRootAngle) {
    const std::vector<lab::WindTunnelRun> runs{
        run(1, 20, 2, false),        run(2, 26, 2, true, 30),
        run(3, 24, 2.004, true, 28), run(4, 22, 2, false),
        run(5, 15, 5, false),        run(6, 18, 5, true, 31, lab::RunStatus::Aborted),
        run(7, 30, -1, true, 25)};
    const auto rows = correlation::measuredFlutterOnsets(runs, units::degToRad(0.01));
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_NEAR(units::radToDeg(rows[0].rootAngle), -1, 1e-12);
    EXPECT_EQ(rows[1].measuredRun, 3);
    EXPECT_DOUBLE_EQ(*rows[1].measuredVelocity, 24);
    EXPECT_DOUBLE_EQ(*rows[1].measuredFrequency, 28);
    EXPECT_DOUBLE_EQ(rows[1].highestSteadyVelocity, 22);
    EXPECT_FALSE(rows[2].measuredVelocity);  // the aborted run does not count
    EXPECT_DOUBLE_EQ(rows[2].highestSteadyVelocity, 15);
}

TEST(AeroelasticCorrelation, BoundaryAtZeroRootAngleAgreesWithUg) {
    // Two methods: the HB boundary at a small amplitude and the U-g flutter point (model.md §9:
    // vanishing amplitude = linear flutter).
    const auto c = correlation::correlateAeroelastic(model(), {run(1, 27, 0, true, 22)});
    ASSERT_EQ(c.flutter.size(), 1u);
    ASSERT_TRUE(c.flutter[0].predictedVelocity && c.ugFlutterVelocity);
    EXPECT_NEAR(*c.flutter[0].predictedVelocity, *c.ugFlutterVelocity, 5e-3 * *c.ugFlutterVelocity);
    EXPECT_NEAR(*c.flutter[0].predictedFrequency, *c.ugFlutterFrequency,
                5e-3 * *c.ugFlutterFrequency);
    EXPECT_TRUE(c.predictedDivergence);
    EXPECT_TRUE(c.notConverged.empty());
}

TEST(AeroelasticCorrelation, NonConvergedBoundaryLeavesThePredictionAbsentWithTheReason) {
    correlation::AeroelasticCorrelationOptions o;
    o.boundary.newton.maxIterations = 1;
    const auto c = correlation::correlateAeroelastic(model(), {run(1, 24, 2, true, 27)}, o);
    ASSERT_EQ(c.flutter.size(), 1u);
    EXPECT_FALSE(c.flutter[0].predictedVelocity);
    EXPECT_FALSE(c.flutter[0].predictedFrequency);
    EXPECT_EQ(c.flutter[0].missingReason.rfind("not converged", 0), 0u)
        << c.flutter[0].missingReason;
    ASSERT_FALSE(c.notConverged.empty());
    EXPECT_NE(c.notConverged[0].find("stability boundary"), std::string::npos) << c.notConverged[0];
}

TEST(AeroelasticCorrelation, LcoAmplitudeAtAComputedCycleIsThatCyclesAmplitude) {
    // Measured run placed exactly at a predicted cycle: the interpolated amplitude is the cycle's.
    auto probe = run(1, 20, 6, true, 31);
    probe.tipTwistAmplitude = units::degToRad(2);
    auto c = correlation::correlateAeroelastic(model(), {probe});
    ASSERT_EQ(c.lcoCurves.size(), 1u);
    const auto& pts = c.lcoCurves[0].points;
    ASSERT_GE(pts.size(), 4u);
    const auto& mid = pts[pts.size() / 2];
    probe.velocity = mid.state.velocity;
    c = correlation::correlateAeroelastic(model(), {probe});
    ASSERT_EQ(c.lco.size(), 1u);
    ASSERT_TRUE(c.lco[0].predictedTwistAmplitude) << c.lco[0].missingReason;
    // Where U(A) is monotone near the cycle, the first bracket is the one containing it.
    EXPECT_NEAR(*c.lco[0].predictedTwistAmplitude, mid.tipTwist.amplitude(), 1e-9);
    EXPECT_NEAR(*c.lco[0].predictedDeflectionAmplitude, mid.tipDeflection.amplitude(), 1e-9);
}

TEST(AeroelasticCorrelation, LcoOutsideThePredictedBranchIsAbsent) {
    auto probe = run(1, 500, 6, true, 31);
    probe.tipTwistAmplitude = units::degToRad(2);
    const auto c = correlation::correlateAeroelastic(model(), {probe});
    ASSERT_EQ(c.lco.size(), 1u);
    EXPECT_FALSE(c.lco[0].predictedTwistAmplitude);
    EXPECT_EQ(c.lco[0].missingReason, "no predicted cycle at this velocity");
}

TEST(AeroelasticCorrelation, MeasuredDivergenceIsTheLowestDivergedRunWithItsBracket) {
    std::vector<lab::WindTunnelRun> runs;
    int seq = 0;
    for (double u : {30.0, 36.0, 34.0, 38.0, 37.0}) {
        lab::WindTunnelRun r;
        r.sequence = ++seq;
        r.velocity = u;
        r.status = u >= 37 ? lab::RunStatus::Aborted : lab::RunStatus::Complete;
        r.divergenceObserved = u >= 37;
        runs.push_back(r);
    }
    auto d = correlation::measuredDivergence(runs);
    ASSERT_TRUE(d.velocity);
    EXPECT_EQ(*d.velocity, 37.0);
    EXPECT_EQ(d.run, 5);
    EXPECT_EQ(d.lastSteadyVelocity, 36.0);
    runs[1].status = lab::RunStatus::Running;  // a running run does not count
    EXPECT_EQ(correlation::measuredDivergence(runs).lastSteadyVelocity, 34.0);
    for (auto& r : runs) r.divergenceObserved = false;
    EXPECT_FALSE(correlation::measuredDivergence(runs).velocity);
}
