// The acquisition workflow on a database (docs/calibration.md §7–9): calibration versions stored
// and superseded, runs reduced through the version in force and referring to it, the
// simulated rig's records marked simulated, and the demo database's simulated campaign
// (calibration -> reduction -> run, end to end).
#include "Backends.h"
#include "Fixtures.h"
#include "TestDb.h"

#include "core/calibration/SimulatedRig.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "db/Acquisition.h"
#include "db/CalibrationRepository.h"
#include "db/Database.h"
#include "db/DemoDatabase.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SimulatedCampaign.h"
#include "db/StaticTestRepository.h"
#include "db/TimeHistoryRepository.h"
#include "db/VibrationCsv.h"
#include "db/VibrationRepository.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::db;

namespace {
const std::string kCode = "W-0290";
}

namespace {
class Acquisition : public dbtest::BothBackends {};
INSTANTIATE_BOTH_BACKENDS(Acquisition);
}  // namespace

TEST_P(Acquisition, CalibrationIsStoredAsNewVersionsSupersedingTheOld) {
    const dbtest::Target f{target("acq_cal")};
    Database d(f.path);
    auto& c = d.connection();
    dbtest::fillBundled(c);
    const auto s1 = simulateStaticTests(c, kCode, 1, 1);
    const auto v1 =
        calibrateFromStaticTests(c, kCode, {s1.forceTestId, s1.momentTestId}, "op", "2026-01-02");
    EXPECT_EQ(v1.supersededBending, 0);
    EXPECT_EQ(v1.bending.staticTestId, s1.forceTestId);
    const auto s2 = simulateStaticTests(c, kCode, 9, 2);
    const auto v2 =
        calibrateFromStaticTests(c, kCode, {s2.forceTestId, s2.momentTestId}, "op", "2026-01-03");
    EXPECT_EQ(v2.supersededBending, v1.bending.id);
    EXPECT_EQ(v2.supersededTorsion, v1.torsion.id);
    CalibrationRepository repo(c);
    EXPECT_EQ(repo.find(v1.bending.id)->supersededBy, v2.bending.id);
    EXPECT_EQ(repo.find(v1.torsion.id)->supersededBy, v2.torsion.id);
    const auto inForce = calibrationInForce(c, kCode);
    ASSERT_TRUE(inForce);
    EXPECT_EQ(inForce->bending.id, v2.bending.id);
    // The fit rebuilt from the stored points is the fit that was stored.
    EXPECT_DOUBLE_EQ(inForce->fit.bending.line.slope, v2.fit.bending.line.slope);
    EXPECT_DOUBLE_EQ(inForce->fit.torsion.line.intercept, v2.fit.torsion.line.intercept);
    EXPECT_EQ(repo.forSpecimen(kCode).size(), 4u);
    // A test of another specimen, or an unknown id, is refused.
    EXPECT_THROW(calibrateFromStaticTests(c, "P-0290", {s1.forceTestId}), InputError);
    EXPECT_THROW(calibrateFromStaticTests(c, kCode, {}), InputError);
}

TEST_P(Acquisition, RunsAreReducedThroughTheVersionInForceAndKeepReferringToIt) {
    const dbtest::Target f{target("acq_run")};
    Database d(f.path);
    auto& c = d.connection();
    dbtest::fillBundled(c);
    const auto s1 = simulateStaticTests(c, kCode, 1, 1);
    const auto v1 = calibrateFromStaticTests(c, kCode, {s1.forceTestId, s1.momentTestId});
    // Known tip motion (no physics): 4 mm / 2 deg at 21.3 Hz about 10 mm / 3 deg.
    const double w0 = 0.010, th0 = units::degToRad(3), aw = 0.004, ath = units::degToRad(2),
                 fq = 21.3;
    SeriesRigOptions o;
    o.velocities = {30, 32};
    o.durationS = 1.5;
    o.sampleRateHz = 400;
    const auto series = simulateSeries(
        c, kCode, o, calibration::sinusoidalResponse(w0, th0, aw, ath, fq, units::degToRad(-30)));
    ASSERT_EQ(series.reduced.size(), 2u);
    EXPECT_NE(series.responseModel.find("synthetic sinusoid"), std::string::npos);
    RunRepository runs(c);
    for (auto id : series.runIds) {
        const auto r = runs.find(id);
        ASSERT_TRUE(r);
        EXPECT_TRUE(r->simulated);
        EXPECT_EQ(r->status, lab::RunStatus::Complete);
        EXPECT_EQ(r->bendingCalibrationId, v1.bending.id);
        EXPECT_EQ(r->torsionCalibrationId, v1.torsion.id);
        EXPECT_TRUE(r->flutterObserved);
        EXPECT_NEAR(*r->frequency, fq, 1e-3 * fq);
        const double relB = 2 * v1.fit.bending.line.slopeSE / v1.fit.bending.line.slope;
        const double relT = 2 * v1.fit.torsion.line.slopeSE / v1.fit.torsion.line.slope;
        EXPECT_NEAR(*r->tipDeflectionAmplitude / aw, 1, 0.01 + relB);
        EXPECT_NEAR(*r->tipTwistAmplitude / ath, 1, 0.01 + relT);
        EXPECT_NEAR(*r->tipDeflectionMean / w0, 1, 0.02 + relB);
        EXPECT_NEAR(*r->tipTwistMean / th0, 1, 0.02 + relT);
        // The stored record reduces to the same fields (BLOB round trip is exact).
        RunReductionSettings rs;
        rs.amplitudeThreshold = series.amplitudeThresholdV;
        const auto again = reduceStoredRun(c, id, rs);
        EXPECT_DOUBLE_EQ(*again.run.tipTwistAmplitude, *r->tipTwistAmplitude);
    }
    // A new calibration supersedes v1; the runs keep referring to v1 until reduced again.
    const auto s2 = simulateStaticTests(c, kCode, 5, 2);
    const auto v2 = calibrateFromStaticTests(c, kCode, {s2.forceTestId, s2.momentTestId});
    EXPECT_EQ(runs.find(series.runIds[0])->bendingCalibrationId, v1.bending.id);
    RunReductionSettings rs;
    rs.amplitudeThreshold = series.amplitudeThresholdV;
    EXPECT_EQ(reduceStoredRun(c, series.runIds[0], rs).run.torsionCalibrationId, v2.torsion.id);
}

TEST_P(Acquisition, ReductionNeedsACalibrationInForce) {
    const dbtest::Target f{target("acq_nocal")};
    Database d(f.path);
    auto& c = d.connection();
    dbtest::fillBundled(c);
    SeriesRigOptions o;
    o.velocities = {25};
    const auto s =
        simulateSeries(c, kCode, o, calibration::sinusoidalResponse(0.01, 0.02, 0, 0, 10, 0));
    EXPECT_TRUE(s.reduced.empty());  // stored unreduced
    RunReductionSettings rs;
    rs.amplitudeThreshold = 0.004;
    EXPECT_THROW(reduceStoredRun(c, s.runIds[0], rs), InputError);
    EXPECT_TRUE(RunRepository(c).find(s.runIds[0])->simulated);
}

TEST_P(Acquisition, VibrationCsvImportsAllOrNothing) {
    const dbtest::Target f{target("acq_vib")};
    Database d(f.path);
    auto& c = d.connection();
    dbtest::fillBundled(c);
    const std::string ok = "specimen,date,method,mode,frequency_hz,damping_ratio,notes\n"
                           "W-0290,2026-02-01,sweep,1B,10.4,0.012,\nW-0290,2026-02-01,sweep,1T,47."
                           "9,,\nP-0290,2026-02-02,pluck,1B,11,,\n";
    EXPECT_EQ(importVibrationCsv(c, ok).size(), 2u);
    ASSERT_EQ(VibrationRepository(c).forSpecimen("W-0290").size(), 1u);
    EXPECT_EQ(VibrationRepository(c).forSpecimen("W-0290")[0].modes.size(), 2u);
    const std::string bad = "specimen,date,method,mode,frequency_hz\nW-0290,2026-02-03,sweep,1B,"
                            "10\nW-0290,2026-02-03,sweep,1T,abc\n";
    EXPECT_THROW(importVibrationCsv(c, bad), InputError);
    EXPECT_EQ(VibrationRepository(c).forSpecimen("W-0290").size(), 1u);
}

namespace {

// The demo campaign's runs: every one simulated at the velocities of demoCampaignSeries(),
// reduced through the calibration versions in force (the rig's output noise sets the
// amplitude threshold), steady below the flutter onset and oscillating above it, at most the
// last one aborted (diverged), and each one reduced again from its stored time histories.
void checkDemoRuns(Connection& c, const std::vector<lab::WindTunnelRun>& runs,
                   std::int64_t bendingCalibrationId, std::int64_t torsionCalibrationId,
                   double outputNoiseV) {
    const auto expected = demoCampaignSeries();
    int steady = 0, unsteady = 0, aborted = 0;
    bool sawUnsteady = false;
    RunReductionSettings rs;
    rs.amplitudeThreshold = 20 * outputNoiseV;
    for (size_t i = 0; i < runs.size(); ++i) {
        const auto& r = runs[i];
        EXPECT_TRUE(r.simulated);
        EXPECT_DOUBLE_EQ(r.velocity, expected.velocities[i]);
        EXPECT_NE(r.notes.find("aeroelastic time marching"), std::string::npos) << r.notes;
        if (r.status == lab::RunStatus::Aborted) {
            // A diverged simulation stops the series: it can only be the last run.
            ++aborted;
            EXPECT_EQ(i + 1, runs.size());
            EXPECT_NE(r.abortReason.find("simulated"), std::string::npos);
            EXPECT_EQ(r.divergenceObserved, r.abortReason.find("diverged") != std::string::npos);
            continue;
        }
        EXPECT_EQ(r.status, lab::RunStatus::Complete);
        EXPECT_FALSE(r.divergenceObserved);
        EXPECT_EQ(r.bendingCalibrationId, bendingCalibrationId);
        EXPECT_EQ(r.torsionCalibrationId, torsionCalibrationId);
        ASSERT_TRUE(r.tipTwistMean && r.tipTwistAmplitude);
        // Steady below, unsteady above: once a run oscillates, the faster ones do too.
        if (r.flutterObserved) {
            ++unsteady;
            sawUnsteady = true;
            ASSERT_TRUE(r.frequency);
            // Between the in-vacuo bending and torsion frequencies' range of a flutter mode.
            EXPECT_GT(*r.frequency, 10.0);
            EXPECT_LT(*r.frequency, 60.0);
        } else {
            ++steady;
            EXPECT_FALSE(sawUnsteady)
                << "steady run at " << r.velocity << " m/s after an unsteady one";
            EXPECT_LT(*r.tipTwistAmplitude, units::degToRad(0.1));
        }
        // The steady mean twist grows with speed (aeroelastic amplification) on the steady runs.
        if (i > 0 && !r.flutterObserved) {
            EXPECT_GT(*r.tipTwistMean, *runs[i - 1].tipTwistMean);
        }
        // End to end from the stored time histories through the version in force.
        const auto again = reduceStoredRun(c, r.id, rs);
        EXPECT_NEAR(*again.run.tipTwistMean, *r.tipTwistMean, 1e-12);
        EXPECT_EQ(again.run.flutterObserved, r.flutterObserved);
    }
    EXPECT_LE(aborted, 1);
    EXPECT_GT(steady, 0);
    EXPECT_GT(unsteady, 0);
}

}  // namespace

TEST(AcquisitionFile, DemoDatabaseHoldsTheSimulatedCampaignEndToEnd) {
    dbtest::TempFile f("acq_demo");
    std::vector<std::string> notes;
    buildDemoDatabase(f.path, "/nonexistent/frames", &notes);
    Database d(f.path);
    auto& c = d.connection();
    // Static tests and calibration.
    const auto tests = StaticTestRepository(c).forSpecimen(kCode);
    ASSERT_EQ(tests.size(), 1u + kDemoCoupleTests);  // a force test and the couple tests
    for (const auto& t : tests) {
        EXPECT_NE(t.label.find("SIMULATED"), std::string::npos);
        EXPECT_TRUE(t.simulated);
    }
    const auto cal = calibrationInForce(c, kCode);
    ASSERT_TRUE(cal);
    EXPECT_TRUE(cal->bending.simulated);
    EXPECT_TRUE(cal->torsion.simulated);
    EXPECT_EQ(cal->bending.staticTestId, tests[0].id);
    // The calibration finds the rig's instrument (exactly linear half/full bridges).
    const auto rig = rigSetup(c, kCode);
    const auto& bb = rig.instrument.bendingBridge;
    const double bTrue =
        bb.amplifierGain * bb.excitationV * bb.gaugeFactor / 2 * rig.instrument.bendingStrainPerM;
    EXPECT_NEAR(cal->fit.bending.line.slope / bTrue, 1,
                0.01 + 4 * cal->fit.bending.line.slopeSE / bTrue);
    // Vibration test.
    const auto vib = VibrationRepository(c).forSpecimen(kCode);
    ASSERT_EQ(vib.size(), 1u);
    EXPECT_TRUE(vib[0].simulated);
    for (const auto& m : vib[0].modes) EXPECT_EQ(m.shapePoints.size(), 15u);
    // The series through flutter (the first; the second is the turbulence-driven one below it,
    // SeriesMarginTest): every run simulated, reduced through the calibration in force.
    const auto series = SeriesRepository(c).forSpecimen(kCode);
    ASSERT_EQ(series.size(), 2u);
    EXPECT_EQ(series[1].name, demoTurbulenceSeries().name);
    EXPECT_EQ(series[0].kind, lab::SeriesKind::ConstantRootAngle);
    EXPECT_NE(series[0].name.find("SIMULATED"), std::string::npos);
    EXPECT_TRUE(series[0].simulated);
    const auto runs = RunRepository(c).forSeries(series[0].id);
    const auto expected = demoCampaignSeries();
    ASSERT_GE(runs.size(), 3u);
    ASSERT_LE(runs.size(), expected.velocities.size());
    ASSERT_NO_FATAL_FAILURE(
        checkDemoRuns(c, runs, cal->bending.id, cal->torsion.id, rig.instrument.outputNoiseV));
    bool noted = false;
    for (const auto& n : notes) noted |= n.find("SIMULATED campaign") != std::string::npos;
    EXPECT_TRUE(noted);
}
