// The lab's static and vibration tests of a specimen: their rules.
#include "core/lab/TestRecords.h"

#include "LabTestSupport.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace flutter::lab;
using flutter::labtest::expectRefused;

namespace {
StaticTest goodStaticTest() {
    StaticTest t;
    t.specimenCode = "P-0290";
    t.label = "bending 1";
    StaticTestPoint p;
    p.weights = 0.005;
    p.deflection = 0.002;
    p.twist = 0.01;
    t.points = {p, p};
    t.points[1].sequence = 1;
    return t;
}
}  // namespace

TEST(TestRecords, StaticTestRules) {
    StaticTest t;
    t.specimenCode = "P-0290";
    t.label = "bending";
    StaticTestPoint p;
    p.load = 1.0;
    t.points = {p, p};
    expectRefused([&] { t.validate(); }, "point 0 sequence", "unique");
    t.points[1].sequence = 1;
    t.points[1].twist = flutter::units::degToRad(-95);
    expectRefused([&] { t.validate(); }, "point 1 twist", "90 deg");
}

TEST(TestRecords, MoreStaticTestRules) {
    EXPECT_NO_THROW(goodStaticTest().validate());
    StaticTest t = goodStaticTest();
    for (double bad : {-0.01, 1.01, std::nan("")}) {
        t.loadChordPosition = bad;
        expectRefused([&] { t.validate(); },
                      "static test 'bending 1' of specimen P-0290 load chord", "[0, 1]");
    }
    for (double edge : {0.0, 1.0}) {  // at the leading and the trailing edge
        t.loadChordPosition = edge;
        EXPECT_NO_THROW(t.validate());
    }
    t = goodStaticTest();
    t.points[1].weights.reset();
    expectRefused([&] { t.validate(); }, "point 1 load", "load or weights");
    t = goodStaticTest();
    t.points[0].weights = -0.005;  // a mass hung is never negative (a signed load is)
    expectRefused([&] { t.validate(); }, "point 0 weights", ">= 0");
    t = goodStaticTest();
    t.points[0].load = -0.05;
    EXPECT_NO_THROW(t.validate());
    t.points[1].bendingOutput = INFINITY;
    expectRefused([&] { t.validate(); }, "point 1 bending output", "finite");
    t = goodStaticTest();
    t.points[0].pointerLeading = std::nan("");
    expectRefused([&] { t.validate(); }, "point 0 pointer leading", "finite");
    t = goodStaticTest();
    t.label = "";
    expectRefused([&] { t.validate(); }, "label", "empty");
}

TEST(TestRecords, VibrationTestRules) {
    VibrationTest v;
    v.specimenCode = "P-0290";
    v.modes = {{"1B", -3, std::nullopt, {}}};
    expectRefused([&] { v.validate(); }, "mode '1B' frequency", "positive");
}

TEST(TestRecords, MoreVibrationTestRules) {
    VibrationTest v;
    v.specimenCode = "P-0290";
    v.modes = {{"1T", 30.2, 0.999, {{0.1, 0.03}}, {{0.3, 0.0, -1.0}}}};
    EXPECT_NO_THROW(v.validate());
    v.modes[0].dampingRatio = 1.0;  // critical damping does not vibrate
    expectRefused([&] { v.validate(); }, "mode '1T' damping ratio", "[0, 1)");
    v.modes[0].dampingRatio = -0.01;
    expectRefused([&] { v.validate(); }, "damping ratio", "[0, 1)");
    v.modes[0].dampingRatio.reset();
    v.modes[0].nodeLine[0].chordwise = std::nan("");
    expectRefused([&] { v.validate(); }, "mode '1T' node-line chordwise", "finite");
    v.modes[0].nodeLine[0].chordwise = 0.03;
    v.modes[0].shapePoints[0].amplitude = INFINITY;
    expectRefused([&] { v.validate(); }, "shape point amplitude", "finite");
    v.modes[0].shapePoints[0].amplitude = 1;
    v.modes[0].label = "";
    expectRefused([&] { v.validate(); }, "mode label", "empty");
}
