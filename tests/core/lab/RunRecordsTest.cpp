// Test series, wind-tunnel runs and their time histories: their rules.
#include "core/lab/RunRecords.h"

#include "LabTestSupport.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace flutter::lab;
using flutter::labtest::expectRefused;
using flutter::labtest::goodRun;

TEST(RunRecords, RunRulesAnglesTimesAndFiniteness) {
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

TEST(RunRecords, MoreRunRules) {
    auto r = goodRun();
    r.endedAt = "";
    expectRefused([&] { r.validate(); }, "run 1 ended at", "complete run needs an end time");
    r.status = RunStatus::Running;  // a run still going has no end yet
    EXPECT_NO_THROW(r.validate());
    r = goodRun();
    r.sequence = -1;
    expectRefused([&] { r.validate(); }, "run -1 sequence", "negative");
    r = goodRun();
    r.velocity = -3;  // the tunnel does not blow backwards
    expectRefused([&] { r.validate(); }, "run 1 velocity", "negative");
    r = goodRun();
    r.airDensity = 0.0;
    expectRefused([&] { r.validate(); }, "air density", "positive");
    r = goodRun();
    r.manometerReading = INFINITY;
    expectRefused([&] { r.validate(); }, "manometer reading", "finite");
    r = goodRun();
    r.tipTwistMean = flutter::units::degToRad(-91);
    expectRefused([&] { r.validate(); }, "tip twist mean", "below 90 deg");
    r = goodRun();
    r.frequency = 0.0;
    expectRefused([&] { r.validate(); }, "frequency", "positive");
    r = goodRun();
    r.startedAt = "";
    expectRefused([&] { r.validate(); }, "started at", "empty");
    // Runs may be given in any order: the sequence decides, and equal start times are monotone.
    auto a = goodRun(), b = goodRun(), c = goodRun();
    b.sequence = 2;
    c.sequence = 3;
    c.startedAt = "2026-03-01T10:05:00Z";
    c.endedAt = "2026-03-01T10:06:00Z";
    EXPECT_NO_THROW(validateRunSequence({c, a, b}));
    b.velocity = -1;  // each run's own rules are checked too
    expectRefused([&] { validateRunSequence({c, a, b}); }, "run 2 velocity", "negative");
}

TEST(RunRecords, SeriesRules) {
    TestSeries s;
    s.name = "V sweep";
    expectRefused([&] { s.validate(); }, "series 'V sweep' specimen", "empty");
    s.specimenCode = "P-0290";
    s.modelOptionsJson = "[1]";
    expectRefused([&] { s.validate(); }, "model options", "object");
}

TEST(RunRecords, MoreSeriesRules) {
    TestSeries s;
    s.name = "NACA 0012 frames";
    s.kind = SeriesKind::AirfoilFrames;  // 2-D airfoil data: no specimen
    EXPECT_NO_THROW(s.validate());
    s.modelOptionsJson = "{\"modes\": 5,";
    expectRefused([&] { s.validate(); }, "series 'NACA 0012 frames' model options", "must be JSON");
    s.modelOptionsJson = "{\"modes\": 5}";
    s.date = "March";
    expectRefused([&] { s.validate(); }, "date", "ISO 8601");
    s.date = "";
    s.name = "";
    expectRefused([&] { s.validate(); }, "series name", "empty");
}

TEST(RunRecords, TimeHistoryRules) {
    TimeHistory h;
    h.channel = "bending";
    h.sampleRate = 1000;
    h.samples = {0.0, INFINITY};
    expectRefused([&] { h.validate(); }, "sample 1", "finite");
}

TEST(RunRecords, MoreTimeHistoryRules) {
    TimeHistory h;
    h.runId = 12;
    h.channel = "torsion";
    h.sampleRate = 0;
    expectRefused([&] { h.validate(); }, "time history 'torsion' of run id 12 sample rate",
                  "positive");
    h.sampleRate = 500;
    EXPECT_NO_THROW(h.validate());  // no samples yet is a valid (empty) history
    h.channel = "";
    expectRefused([&] { h.validate(); }, "time history channel", "empty");
}
