#include "core/lab/LabRecords.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace flutter::lab;
using flutter::InputError;

namespace {
// Expects an InputError whose message names the record field and the rule.
template <class F> void expectRefused(F f, const std::string& field, const std::string& rule) {
    try {
        f();
        ADD_FAILURE() << "accepted; expected " << field << " / " << rule;
    } catch (const InputError& e) {
        EXPECT_NE(e.field().find(field), std::string::npos) << e.what();
        EXPECT_NE(e.rule().find(rule), std::string::npos) << e.what();
    }
}
WindTunnelRun goodRun() {
    WindTunnelRun r;
    r.sequence = 1;
    r.startedAt = "2026-03-01T10:00:00Z";
    r.endedAt = "2026-03-01T10:01:30.5Z";
    r.status = RunStatus::Complete;
    r.velocity = 20;
    r.rootAngle = flutter::units::degToRad(5);
    return r;
}
}  // namespace

TEST(LabRecords, IsoTimesParseToEpochSeconds) {
    // 2000-03-01 is 11017 days after 1970-01-01 (30 years incl. 7 leap days + Jan + Feb 2000 leap).
    EXPECT_DOUBLE_EQ(isoTimeToSeconds("2000-03-01", "t"), 11017 * 86400.0);
    EXPECT_DOUBLE_EQ(isoTimeToSeconds("1970-01-01T00:00:01.25Z", "t"), 1.25);
    for (const char* bad :
         {"2026-13-01", "2026-1-01", "yesterday", "2026-01-01T25:00:00", "2026-01-01T10:00:00+02"})
        EXPECT_THROW(isoTimeToSeconds(bad, "t"), InputError) << bad;
    EXPECT_NO_THROW(isoTimeToSeconds(nowIso(), "now"));
}

TEST(LabRecords, GaugeRulesNameFieldValueAndRule) {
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

TEST(LabRecords, RunRulesAnglesTimesAndFiniteness) {
    EXPECT_NO_THROW(goodRun().validate());
    auto r = goodRun();
    r.rootAngle = flutter::units::degToRad(90);
    expectRefused([&] { r.validate(); }, "run 1 root angle", "below 90 deg");
    r = goodRun();
    r.endedAt = "2026-03-01T09:59:59Z";
    expectRefused([&] { r.validate(); }, "ended at", "precede");
    r = goodRun();
    r.velocity = std::nan("");
    expectRefused([&] { r.validate(); }, "velocity", "finite");
    r = goodRun();
    r.status = RunStatus::Aborted;
    expectRefused([&] { r.validate(); }, "abort reason", "reason");
    r = goodRun();
    r.tipTwistAmplitude = -0.1;
    expectRefused([&] { r.validate(); }, "tip twist amplitude", ">= 0");

    auto a = goodRun(), b = goodRun();
    b.sequence = 2;
    b.startedAt = "2026-03-01T09:00:00Z";  // earlier than run 1
    b.endedAt = "2026-03-01T09:01:00Z";
    expectRefused([&] { validateRunSequence({b, a}); }, "run 2 started at", "monotone");
    b.sequence = 1;
    expectRefused([&] { validateRunSequence({a, b}); }, "sequence", "unique");
}

TEST(LabRecords, StaticCalibrationVibrationSeriesTimeHistoryRules) {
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

    Calibration c;
    c.specimenCode = "P-0290";
    c.slope = 1, c.n = 3, c.rSquared = 1.2;
    expectRefused([&] { c.validate(); }, "R^2", "[0, 1]");
    c.rSquared = 0.99;
    c.points = {{0, 0}, {1, 1}};
    expectRefused([&] { c.validate(); }, "points", "n = 3");

    VibrationTest v;
    v.specimenCode = "P-0290";
    v.modes = {{"1B", -3, std::nullopt, {}}};
    expectRefused([&] { v.validate(); }, "mode '1B' frequency", "positive");

    TestSeries s;
    s.name = "V sweep";
    expectRefused([&] { s.validate(); }, "series 'V sweep' specimen", "empty");
    s.specimenCode = "P-0290";
    s.modelOptionsJson = "[1]";
    expectRefused([&] { s.validate(); }, "model options", "object");

    TimeHistory h;
    h.channel = "bending";
    h.sampleRate = 1000;
    h.samples = {0.0, INFINITY};
    expectRefused([&] { h.validate(); }, "sample 1", "finite");
}
