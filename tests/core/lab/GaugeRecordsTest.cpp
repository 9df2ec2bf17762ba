// Strain gauges and the calibration versions fitted to them: their rules.
#include "core/lab/GaugeRecords.h"

#include "LabTestSupport.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace flutter::lab;
using flutter::InputError;
using flutter::labtest::expectRefused;

namespace {
Calibration goodCalibration() {
    Calibration c;
    c.specimenCode = "P-0290";
    c.channel = GaugeChannel::Torsion;
    c.slope = 0.2, c.intercept = -0.01, c.slopeStdError = 1e-4, c.interceptStdError = 1e-5;
    c.rSquared = 0.999, c.residualStdError = 1e-4, c.n = 3;
    c.points = {{0, -0.01}, {0.5, 0.09}, {1, 0.19}};
    c.date = "2026-02-27";
    return c;
}
}  // namespace

TEST(GaugeRecords, GaugeRulesNameFieldValueAndRule) {
    StrainGauge g;
    g.specimenCode = "P-0290";
    g.serial = "SG-1";
    EXPECT_NO_THROW(g.validate());
    g.gaugeFactor = 10.0;
    EXPECT_NO_THROW(g.validate());  // the closed end of (0, 10]
    g.gaugeFactor = 10.5;
    expectRefused([&] { g.validate(); }, "SG-1' of specimen P-0290 gauge factor", "(0, 10]");
    g.gaugeFactor = 0;
    expectRefused([&] { g.validate(); }, "gauge factor", "(0, 10]");
    g.gaugeFactor = 2.1;
    g.excitation = -5;
    expectRefused([&] { g.validate(); }, "excitation", "positive");
    EXPECT_THROW(bridgeTypeFromString("eighth"), InputError);
    EXPECT_EQ(bridgeTypeFromString(toString(BridgeType::Half)), BridgeType::Half);
}

TEST(GaugeRecords, MoreGaugeRules) {
    StrainGauge g;
    g.specimenCode = "P-0290";
    g.serial = "SG-2";
    g.amplifierGain = 0;
    expectRefused([&] { g.validate(); }, "SG-2' of specimen P-0290 amplifier gain", "positive");
    g.amplifierGain = 100;
    g.spanwisePosition = -0.01;  // inside the clamp is not on the specimen
    expectRefused([&] { g.validate(); }, "spanwise position", "negative");
    g.spanwisePosition = 0;
    EXPECT_NO_THROW(g.validate());  // at the clamp
    g.calibrationDue = "next spring";
    expectRefused([&] { g.validate(); }, "calibration due", "ISO 8601");
    g.calibrationDue = "";
    g.serial = "";
    expectRefused([&] { g.validate(); }, "serial", "empty");
}

TEST(GaugeRecords, CalibrationRules) {
    Calibration c;
    c.specimenCode = "P-0290";
    c.slope = 1, c.n = 3, c.rSquared = 1.2;
    expectRefused([&] { c.validate(); }, "R^2", "[0, 1]");
    c.rSquared = 0.99;
    c.points = {{0, 0}, {1, 1}};
    expectRefused([&] { c.validate(); }, "points", "n = 3");
}

TEST(GaugeRecords, MoreCalibrationRules) {
    EXPECT_NO_THROW(goodCalibration().validate());
    Calibration c = goodCalibration();
    c.slope = 0;  // a zero slope cannot convert an output to a deflection
    expectRefused([&] { c.validate(); }, "calibration of specimen P-0290 torsion slope", "zero");
    c = goodCalibration();
    c.interceptStdError = -1e-6;
    expectRefused([&] { c.validate(); }, "std errors", "negative");
    c = goodCalibration();
    c.slopeStdError = std::nan("");
    expectRefused([&] { c.validate(); }, "slope std error", "finite");
    c = goodCalibration();
    c.n = 1;
    c.points.clear();
    expectRefused([&] { c.validate(); }, "torsion n", "at least 2");
    c = goodCalibration();
    c.points[2].second = INFINITY;
    expectRefused([&] { c.validate(); }, "point y", "finite");
    c = goodCalibration();
    c.points.clear();  // a version without stored points is allowed
    EXPECT_NO_THROW(c.validate());
    c.date = "27/02/2026";
    expectRefused([&] { c.validate(); }, "torsion date", "ISO 8601");
}
