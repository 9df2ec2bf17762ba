// The Live panel end to end against libsigrok's demo device (offscreen, and under Xvfb for the
// screenshot): Start, Zero, Record 3 s, Stop -> the run is stored with its chunked history and
// reduced through the calibration in force. The expected values are the demo driver's
// documented patterns (tests/daq/DemoDevice.h): A1 a sine of 20 samples per period, 10 V
// amplitude, offset 0; samples generated on a 100 ms timer.
#include "ui/live/LivePanel.h"

#ifdef FLUTTERLAB_HAVE_DAQ

#include "core/common/Units.h"
#include "core/laminate/Material.h"
#include "core/structure/Specimen.h"
#include "db/Acquisition.h"
#include "db/CalibrationRepository.h"
#include "db/Database.h"
#include "db/MaterialRepository.h"
#include "db/RunRepository.h"
#include "db/SpecimenRepository.h"
#include "db/TimeHistoryRepository.h"
#include "ui/data/DatabaseSession.h"
#include "ui/support/TestSupport.h"

#include <QDir>
#include <QElapsedTimer>
#include <QGuiApplication>
#include <QLabel>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>

using namespace flutter;
using flutter::ui::DatabaseSession;
using flutter::ui::LivePanel;

namespace {

constexpr double kAmplitudeV = 10.0;  // the demo's default amplitude
constexpr double kRateHz = 2000;
constexpr double kTimerS = 0.1;  // the demo generates its samples every 100 ms
// Calibration lines chosen so that the demo's 10 V are a plausible wing motion: bending 200 V/m
// (10 V = 50 mm), torsion 100 V/rad (10 V = 0.1 rad = 5.7 deg).
constexpr double kBendingSlope = 200, kTorsionSlope = 100;

lab::Calibration line(lab::GaugeChannel ch, double slope) {
    lab::Calibration k;
    k.specimenCode = "W-0290";
    k.channel = ch;
    k.slope = slope;
    k.intercept = 0;
    k.rSquared = 1;
    k.n = 4;
    // (output, physical) pairs, as a static test stores them
    for (double x : {0.0, 0.01, 0.02, 0.03}) k.points.push_back({slope * x, x});
    k.operatorName = "live panel test";
    k.date = "2026-12-18";
    return k;
}

struct LiveDb {
    QTemporaryDir dir;
    QString path = dir.filePath("live.flab");
    DatabaseSession session;
    LiveDb() {
        EXPECT_TRUE(session.open(path, true));
        auto& c = session.database().connection();
        db::MaterialRepository mr(c);
        for (const auto& m : laminate::MaterialLibrary::bundled().plies) mr.insert(m);
        for (const auto& m : laminate::MaterialLibrary::bundled().isotropic) mr.insert(m);
        db::SpecimenRepository sr(c);
        for (const auto& s : structure::bundledSpecimens()) sr.insert(s);
        db::CalibrationRepository cr(c);
        cr.insert(line(lab::GaugeChannel::Bending, kBendingSlope));
        cr.insert(line(lab::GaugeChannel::Torsion, kTorsionSlope));
    }
};

void runFor(double seconds) {
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < seconds * 1000) QTest::qWait(20);
}

bool haveDisplay() {
    return QGuiApplication::platformName() != "offscreen" &&
           QGuiApplication::platformName() != "minimal";
}

}  // namespace

TEST(LivePanel, ZeroRecordThreeSecondsFromDemoStopStoresTheReducedRun) {
    LiveDb d;
    LivePanel panel(&d.session);
    panel.resize(1280, 800);
    panel.show();
    panel.setBench("live test bench");
    panel.setSource("demo", "bending=A0,torsion=A1", kRateHz);
    panel.refreshSpecimens();
    panel.setSpecimen("W-0290");
    panel.start();
    ASSERT_TRUE(panel.running()) << panel.statusText().toStdString();
    runFor(1.3);
    panel.zero();
    EXPECT_TRUE(panel.zeroed()) << panel.statusText().toStdString();
    QElapsedTimer recording;
    recording.start();
    panel.record();
    ASSERT_TRUE(panel.recording()) << panel.statusText().toStdString();
    runFor(3.0);
    const double seconds = recording.elapsed() / 1000.0;
    const QString readouts = panel.readoutText();
    QSignalSpy changed(&d.session, &DatabaseSession::changed);  // the window reloads on it
    QSignalSpy stored(&panel, &LivePanel::runStored);
    panel.stop();
    EXPECT_EQ(changed.count(), 1);  // the tree and the series plots show the run at once
    ASSERT_EQ(stored.count(), 1);
    EXPECT_EQ(stored.at(0).at(0).toLongLong(), panel.lastRunId());
    EXPECT_FALSE(panel.running());
    EXPECT_EQ(panel.droppedFrames(), 0u);
    // The readouts came from the reduction of the live record: the sine's 100 Hz.
    EXPECT_NE(readouts.indexOf("torsion: mean"), -1) << readouts.toStdString();
    EXPECT_NE(readouts.indexOf(", 100.00 Hz"), -1) << readouts.toStdString();
    // Repaints at most 30 a second.
    EXPECT_LE(panel.repaints(), int((1.3 + seconds + 1) * 30));
    EXPECT_GT(panel.repaints(), 10);

    auto& c = d.session.database().connection();
    const auto id = panel.lastRunId();
    ASSERT_GT(id, 0) << panel.statusText().toStdString();
    const auto run = db::RunRepository(c).find(id);
    ASSERT_TRUE(run);
    EXPECT_EQ(run->status, lab::RunStatus::Complete) << panel.statusText().toStdString();
    EXPECT_TRUE(run->simulated);
    ASSERT_TRUE(run->zeroTorsionBefore);
    EXPECT_NEAR(*run->zeroTorsionBefore, 0, 1e-5);  // a sine over whole periods
    // The history: recorded, in chunks, every frame between Record and Stop to within the
    // demo's packet timer at each end.
    const auto info = db::TimeHistoryRepository(c).info(id, "torsion");
    ASSERT_TRUE(info);
    EXPECT_EQ(info->origin, db::HistoryOrigin::Recorded);
    EXPECT_GE(info->chunks, 5);  // one per 0.5 s of data
    EXPECT_NEAR(double(info->samples), kRateHz * seconds, 2 * kTimerS * kRateHz + 0.2 * kRateHz);
    const auto h = db::loadRunHistory(c, id);
    EXPECT_EQ(h.frames(), std::size_t(info->samples));
    // Reduced through the calibration in force: twist amplitude = 10 V / 100 V/rad, frequency
    // the sine's (rate / 20); to the reduction's amplitude tolerance on float32 samples.
    ASSERT_TRUE(run->tipTwistAmplitude) << panel.statusText().toStdString();
    EXPECT_NEAR(*run->tipTwistAmplitude, kAmplitudeV / kTorsionSlope, 1e-5 / kTorsionSlope);
    EXPECT_TRUE(run->flutterObserved);  // 10 V oscillation above the 4 mV threshold
    ASSERT_TRUE(run->frequency);
    EXPECT_NEAR(*run->frequency, kRateHz / 20, 1e-6 * kRateHz);
    EXPECT_GT(run->bendingCalibrationId, 0);
    EXPECT_GT(run->torsionCalibrationId, 0);
}

TEST(LivePanel, SourceAndMapAreRememberedPerBench) {
    LiveDb d;
    {
        LivePanel a(&d.session);
        a.setBench("bench west");
        a.setSource("demo", "bending=A2,torsion=A1", 5000);
        a.start();
        ASSERT_TRUE(a.running()) << a.statusText().toStdString();
        a.stop();
        a.setBench("bench east");
        a.setSource("demo", "bending=A3,torsion=A4", 1000);
        a.start();
        a.stop();
    }
    LivePanel b(&d.session);
    b.setBench("bench west");
    b.start();
    ASSERT_TRUE(b.running());
    EXPECT_NE(b.statusText().indexOf("bending=A2, torsion=A1 at 5 kHz"), -1)
        << b.statusText().toStdString();
    b.stop();
    b.setBench("bench east");
    b.start();
    EXPECT_NE(b.statusText().indexOf("bending=A3, torsion=A4 at 1 kHz"), -1)
        << b.statusText().toStdString();
    b.stop();
}

TEST(LivePanel, ASourceThatCannotStartSaysWhyAndRecordsNothing) {
    LiveDb d;
    LivePanel panel(&d.session);
    panel.setSource("sigrok:nosuch", "bending=A0,torsion=A1", 1000);
    panel.start();
    EXPECT_FALSE(panel.running());
    EXPECT_NE(panel.statusText().indexOf("libsigrok has no such driver"), -1)
        << panel.statusText().toStdString();
    panel.setSource("demo", "bending=A0,torsion=A9", 1000);
    panel.start();
    EXPECT_FALSE(panel.running());
    EXPECT_NE(panel.statusText().indexOf("has no such channel"), -1);
    panel.record();  // not running: nothing happens
    EXPECT_FALSE(panel.recording());
    EXPECT_EQ(db::RunRepository(d.session.database().connection())
                  .runningOwnedBy(db::processOwner())
                  .size(),
              0u);
}

// 1280x800 under Xvfb (the screenshot ctest entry): the scope while recording the demo.
TEST(LivePanel, ScreenshotWhileRecording) {
    if (!haveDisplay()) GTEST_SKIP() << "needs a display (run through the xvfb ctest entry)";
    LiveDb d;
    LivePanel panel(&d.session);
    panel.resize(1280, 800);
    panel.show();
    panel.setSource("demo", "bending=A2,torsion=A1", 1000);
    panel.refreshSpecimens();
    panel.setSpecimen("W-0290");
    panel.start();
    ASSERT_TRUE(panel.running());
    runFor(1.2);
    panel.zero();
    panel.record();
    runFor(2.5);
    const QString dir =
        qEnvironmentVariable("FLUTTERLAB_SCREENSHOT_DIR", QDir::current().filePath("screenshots"));
    QDir().mkpath(dir);
    const QImage shot = panel.grab().toImage();
    EXPECT_EQ(shot.size(), QSize(1280, 800));
    EXPECT_TRUE(shot.save(QDir(dir).filePath("live_panel.png")));
    for (const char* name : {"liveOutputScope", "livePhysicalScope"}) {
        auto* plot = panel.findChild<QwtPlot*>(name);
        ASSERT_TRUE(plot);
        const QImage canvas = plot->canvas()->grab().toImage();
        EXPECT_GT(ui::test::pixelsNear(canvas, {QColor(31, 119, 180), QColor(214, 39, 40)}, 30),
                  150)
            << name;
    }
    panel.stop();
    EXPECT_GT(panel.lastRunId(), 0);
}

#endif
