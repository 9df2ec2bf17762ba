// From the lab's static-test record to the calibration's loads and deflections (thesis §3.2,
// model.md §5), against the statics of the loading and the geometry of the pointers.
#include "core/lab/LabStaticTest.h"

#include "LabTestSupport.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::calibration;
using flutter::labtest::expectRefused;

namespace {
constexpr double kChord = 0.076;

lab::StaticTest test(lab::StaticLoadKind kind, double chordPosition) {
    lab::StaticTest t;
    t.specimenCode = "P-0290";
    t.label = "b1";
    t.loadKind = kind;
    t.loadChordPosition = chordPosition;
    t.outputUnit = lab::OutputUnit::Volt;
    return t;
}
lab::StaticTestPoint point(int sequence, double loadN, double w, double theta) {
    lab::StaticTestPoint p;
    p.sequence = sequence;
    p.load = loadN;
    p.deflection = w;
    p.twist = theta;
    p.bendingOutput = 10 * w;
    p.torsionOutput = 3 * theta;
    return p;
}
}  // namespace

// A force F at chord fraction p from the leading edge is, at the tip, the force F and the
// moment about mid-chord F (c/2 − p c) (nose-up positive, the leading edge at η = +1/2): zero
// at mid-chord, F c/2 at the leading edge, −F c/2 at the trailing edge. A mass m hung weighs
// m g. A couple ±F at the two edges has no net force and the moment F c.
TEST(LabStaticTest, LoadsAtTheTipFollowTheStaticsOfTheLoading) {
    for (double p : {0.0, 0.25, 0.5, 1.0}) {
        auto t = test(lab::StaticLoadKind::Force, p);
        t.points = {point(0, 0.49, 0.001, 0.0)};
        const StaticReadings r = toStaticReadings(t, kChord);
        ASSERT_EQ(r.points.size(), 1u);
        EXPECT_DOUBLE_EQ(r.points[0].tipForceN, 0.49);
        // lever arm from mid-chord, measured forward: c/2 − p c
        EXPECT_NEAR(r.points[0].tipMomentNm, 0.49 * (kChord / 2 - p * kChord), 1e-16) << p;
    }
    auto t = test(lab::StaticLoadKind::Force, 0.25);
    t.points = {point(0, 0.0, 0.001, 0.0)};
    t.points[0].load.reset();
    t.points[0].weights = 0.010;  // 10 g
    EXPECT_NEAR(toStaticReadings(t, kChord).points[0].tipForceN, 0.010 * 9.80665, 1e-15);
    auto c = test(lab::StaticLoadKind::Couple, 0.25);  // the chord position plays no part
    c.points = {point(0, 0.2, 0.0, 0.01)};
    const StaticReadings rc = toStaticReadings(c, kChord);
    EXPECT_EQ(rc.points[0].tipForceN, 0.0);
    EXPECT_NEAR(rc.points[0].tipMomentNm, 0.2 * kChord, 1e-16);
    EXPECT_EQ(rc.specimenCode, "P-0290");
    EXPECT_EQ(rc.outputUnit, "V");
    EXPECT_DOUBLE_EQ(rc.points[0].torsionOutput, 0.03);
}

// Pointers: rulers at the leading and trailing edges read where the chord line crosses them,
// p_L,T = w ± (c/2) tan θ for a tip that heaves w and twists θ nose-up; the record's
// w = (p_L + p_T)/2 and θ = atan((p_L − p_T)/c) recover the motion exactly. A stored derived
// value takes precedence over the pointers, each quantity on its own.
TEST(LabStaticTest, PointerReadingsGiveTheTipHeaveAndTwist) {
    const double w = 0.0123, theta = units::degToRad(7.5);
    auto t = test(lab::StaticLoadKind::Force, 0.5);
    lab::StaticTestPoint p = point(0, 0.3, 0, 0);
    p.deflection.reset();
    p.twist.reset();
    p.pointerLeading = w + kChord / 2 * std::tan(theta);
    p.pointerTrailing = w - kChord / 2 * std::tan(theta);
    t.points = {p};
    StaticReadings r = toStaticReadings(t, kChord);
    EXPECT_NEAR(r.points[0].tipDeflectionM, w, 1e-16);
    EXPECT_NEAR(r.points[0].tipTwistRad, theta, 1e-15);
    t.points[0].deflection = 0.02;  // stored: used; the twist still from the pointers
    r = toStaticReadings(t, kChord);
    EXPECT_EQ(r.points[0].tipDeflectionM, 0.02);
    EXPECT_NEAR(r.points[0].tipTwistRad, theta, 1e-15);
    t.points[0].twist = 0.1;  // both stored: the pointers are not used at all
    t.points[0].pointerLeading = std::nan("");
    r = toStaticReadings(t, kChord);
    EXPECT_EQ(r.points[0].tipTwistRad, 0.1);
}

// Several tests of one specimen pool their points in order; a test of another specimen or
// output unit is refused, and so are points without a load or without a deflection.
TEST(LabStaticTest, PoolingAndBadRecordsAreRefusedNamingThePoint) {
    auto a = test(lab::StaticLoadKind::Force, 0.5), b = test(lab::StaticLoadKind::Couple, 0.5);
    a.points = {point(0, 0.1, 0.001, 0), point(1, 0.2, 0.002, 0)};
    b.label = "t1";
    b.points = {point(0, 0.3, 0, 0.01)};
    const StaticReadings pooled = toStaticReadings({a, b}, kChord);
    ASSERT_EQ(pooled.points.size(), 3u);
    EXPECT_DOUBLE_EQ(pooled.points[1].tipForceN, 0.2);
    EXPECT_EQ(pooled.points[2].tipForceN, 0.0);
    EXPECT_NEAR(pooled.points[2].tipMomentNm, 0.3 * kChord, 1e-16);
    b.outputUnit = lab::OutputUnit::MilliVoltPerVolt;
    expectRefused(
        [&] {
            toStaticReadings({a, b}, kChord);
        },
        "static test 't1'", "same specimen and output unit");
    b = a;
    b.specimenCode = "P+1520";
    expectRefused([&] { toStaticReadings({a, b}, kChord); }, "static test 'b1'", "same specimen");
    expectRefused([&] { toStaticReadings(std::vector<lab::StaticTest>{}, kChord); }, "static tests",
                  "at least one");
    a.points[1].load.reset();
    expectRefused([&] { toStaticReadings(a, kChord); }, "static test 'b1' point 1 load",
                  "load or weights");
    a.points[1].load = 0.2;
    a.points[1].twist.reset();
    a.points[1].pointerLeading = 0.003;  // one pointer is not enough for a twist
    expectRefused([&] { toStaticReadings(a, kChord); }, "point 1 deflection", "both pointer");
    expectRefused([&] { toStaticReadings(b, 0.0); }, "chord", "positive");
}
