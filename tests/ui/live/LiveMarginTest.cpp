// The Live panel's flutter margin (ui/live/LiveMargin.h): m = (U_onset − U)/U_onset in its
// bands on both sides of 10 % and 20 %, the reading in words, and in the panel the onset of the
// series the run is logged to, the series analysis' own, computed off the GUI thread.
#include "ui/live/LiveMargin.h"
#include "ui/live/LivePanel.h"

#include "core/common/Error.h"
#include "db/Acquisition.h"
#include "db/Database.h"
#include "db/DemoDatabase.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "ui/analysis/ModelOptions.h"
#include "ui/data/DatabaseSession.h"
#include "ui/support/LabFixture.h"

#include <QElapsedTimer>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace flutter;
using flutter::ui::MarginBand;

// Onset 40 m/s: 20 % margin at 32 m/s, 10 % at 36 m/s (exact in binary: 8/40, 4/40).
TEST(LiveMargin, BandsOnBothSidesOfTheirBoundaries) {
    EXPECT_DOUBLE_EQ(ui::marginToOnset(40, 32), 0.2);
    EXPECT_DOUBLE_EQ(ui::marginToOnset(40, 36), 0.1);
    EXPECT_DOUBLE_EQ(ui::marginToOnset(40, 0), 1.0);
    EXPECT_DOUBLE_EQ(ui::marginToOnset(40, 44), -0.1);  // beyond the onset
    const auto band = [](double speed) { return ui::marginBand(ui::marginToOnset(40, speed)); };
    EXPECT_EQ(band(31.99), MarginBand::Normal);
    EXPECT_EQ(band(32.00), MarginBand::Normal);  // 20 % is normal
    EXPECT_EQ(band(32.01), MarginBand::Caution);
    EXPECT_EQ(band(35.99), MarginBand::Caution);
    EXPECT_EQ(band(36.00), MarginBand::Caution);  // 10 % is caution
    EXPECT_EQ(band(36.01), MarginBand::Warning);
    EXPECT_EQ(band(44.00), MarginBand::Warning);
    try {
        ui::marginToOnset(0, 30);
        ADD_FAILURE() << "an onset of 0 m/s was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("onset velocity [m/s]"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("must be positive"), std::string::npos);
    }
    EXPECT_THROW(ui::marginToOnset(40, -1), InputError);
    EXPECT_THROW(ui::marginToOnset(std::numeric_limits<double>::infinity(), 1), InputError);
}

// The reading: the onset with its interval, the margin in words as well as the band, the
// margin to the interval's lower end; without an onset the reason.
TEST(LiveMargin, ReadingSaysTheMarginsInWordsOrWhyThereAreNone) {
    ui::SeriesOnset s;
    s.seriesName = "S";
    correlation::OnsetPrediction p;
    p.quantity = "flutter margin F";
    p.velocity = 40;
    p.lowerVelocity = 37.5;
    p.upperVelocity = std::numeric_limits<double>::infinity();
    s.predicted = p;
    s.modelOnset = 41.25;
    auto r = ui::marginReading(s, 34);  // 15 % to the onset, 9.3 % to the lower end
    ASSERT_TRUE(r.band);
    EXPECT_EQ(*r.band, MarginBand::Caution);
    const std::string t = r.text.toStdString();
    EXPECT_NE(t.find("predicted onset 40.00 m/s (flutter margin F), interval 37.50 m/s to open "
                     "above"),
              std::string::npos)
        << t;
    EXPECT_NE(t.find("margin at 34.00 m/s: 15.0 % — CAUTION: within 20 %"), std::string::npos) << t;
    EXPECT_NE(t.find("margin to the interval's lower end: 9.3 %"), std::string::npos) << t;
    EXPECT_NE(t.find("model's first instability: 41.25 m/s"), std::string::npos) << t;
    r = ui::marginReading(s, 37);
    EXPECT_EQ(*r.band, MarginBand::Warning);
    EXPECT_NE(r.text.indexOf("7.5 % — WARNING: within 10 % of the predicted onset"), -1);
    r = ui::marginReading(s, 41);
    EXPECT_NE(r.text.indexOf("-2.5 % — WARNING: beyond the predicted onset"), -1);
    r = ui::marginReading(s, 30);
    EXPECT_EQ(*r.band, MarginBand::Normal);
    s.predicted.reset();
    s.noPrediction = "fewer than three identified runs (...)";
    r = ui::marginReading(s, 30);
    EXPECT_FALSE(r.band);
    EXPECT_NE(r.text.indexOf("no extrapolation yet: fewer than three identified runs"), -1);
}

// Two runs of a series: fewer than three identified runs, said so.
TEST(LiveMargin, TooFewRunsForAnExtrapolationSaySo) {
    QTemporaryDir dir;
    const auto path = ui::test::demoDatabaseCopy(dir).toStdString();
    std::int64_t seriesId = 0;
    {
        db::Database d(path);
        auto& c = d.connection();
        const auto series = *db::SeriesRepository(c).find(db::demoTurbulenceSeries().name);
        seriesId = series.id;
        db::RunRepository runs(c);
        auto all = runs.forSeries(series.id);
        for (std::size_t k = 2; k < all.size(); ++k) {  // leave two complete runs
            all[k].status = lab::RunStatus::Aborted;
            all[k].abortReason = "test";
            runs.update(all[k]);
        }
    }
    const auto s = ui::analyzeSeriesOnset(path, seriesId);
    EXPECT_TRUE(s.error.empty()) << s.error;
    EXPECT_FALSE(s.predicted);
    EXPECT_EQ(s.analysedRuns, 2);
    EXPECT_NE(s.noPrediction.find("fewer than three identified runs"), std::string::npos)
        << s.noPrediction;
    EXPECT_NE(s.noPrediction.find("of 2 analysed runs below flutter; 3 left out"),
              std::string::npos)
        << s.noPrediction;
    const auto bad = ui::analyzeSeriesOnset(path, 9999);
    EXPECT_NE(bad.error.find("series id"), std::string::npos) << bad.error;
}

#ifdef FLUTTERLAB_HAVE_DAQ

namespace {
// Runs the event loop until `done`, recording the longest gap between two 5 ms timer ticks.
struct TickWatch {
    int ticks = 0;
    double longestGapMs = 0, elapsedMs = 0;
    template <class Done> void until(Done done, int timeoutMs = 120000) {
        QElapsedTimer since, all;
        since.start();
        all.start();
        QTimer timer;
        QObject::connect(&timer, &QTimer::timeout, [&] {
            ++ticks;
            longestGapMs = std::max(longestGapMs, double(since.nsecsElapsed()) / 1e6);
            since.restart();
        });
        timer.start(5);
        while (!done() && all.elapsed() < timeoutMs) QTest::qWait(5);
        elapsedMs = double(all.nsecsElapsed()) / 1e6;
    }
};
}  // namespace

// Recording into the demo turbulence series (the demo device, 34 m/s): the series is analysed
// in the background when recording starts — the onset shown is analyzeSeriesMargin's for the
// series, the margin and its band those of (U_onset − U)/U_onset — while the GUI thread keeps
// processing events; after the run is stored the series is analysed again with it (the demo's
// sines at 34 m/s, a run below flutter for the analysis: the reduction refuses their 172 deg).
TEST(LiveMargin, PanelShowsTheSeriesOnsetComputedInTheBackground) {
    QTemporaryDir dir;
    ui::DatabaseSession session;
    ASSERT_TRUE(session.open(ui::test::demoDatabaseCopy(dir), false));
    auto& c = session.database().connection();
    const auto series = *db::SeriesRepository(c).find(db::demoTurbulenceSeries().name);
    const auto config = ui::loadModelOptions(c, series.id).config();
    const auto want = db::analyzeSeriesMargin(c, series.id, config);
    ASSERT_TRUE(want.predicted());
    const double onset = want.predicted()->velocity;

    ui::LivePanel panel(&session);
    panel.setSource("demo", "bending=A2,torsion=A1", 1000);
    panel.setSpecimen(QString::fromStdString(series.specimenCode));
    panel.setRunConditions(QString::fromStdString(series.name), 34.0, 60, false);
    panel.start();
    ASSERT_TRUE(panel.running()) << panel.statusText().toStdString();
    QTest::qWait(300);
    panel.record();
    ASSERT_TRUE(panel.recording()) << panel.statusText().toStdString();
    EXPECT_TRUE(panel.seriesOnsetPending());
    EXPECT_NE(panel.marginText().indexOf("analysing the series"), -1);
    TickWatch w;
    w.until([&] { return !panel.seriesOnsetPending(); });
    ASSERT_FALSE(panel.seriesOnsetPending());
    EXPECT_GE(w.ticks, int(w.elapsedMs / 5 / 4)) << w.elapsedMs << " ms";
    EXPECT_LT(w.longestGapMs, 250) << "while the series was analysed for " << w.elapsedMs << " ms";

    ASSERT_TRUE(panel.seriesOnset());
    ASSERT_TRUE(panel.seriesOnset()->predicted) << panel.seriesOnset()->noPrediction;
    EXPECT_EQ(panel.seriesOnset()->predicted->velocity, onset);
    EXPECT_EQ(panel.seriesOnset()->predicted->lowerVelocity, want.predicted()->lowerVelocity);
    EXPECT_EQ(panel.seriesOnset()->predicted->quantity, want.predicted()->quantity);
    const double m = (onset - 34.0) / onset;
    ASSERT_TRUE(panel.currentMarginBand());
    EXPECT_EQ(*panel.currentMarginBand(), ui::marginBand(m));
    const QString text = panel.marginText();
    EXPECT_NE(text.indexOf(QString("predicted onset %1 m/s").arg(onset, 0, 'f', 2)), -1)
        << text.toStdString();
    EXPECT_NE(text.indexOf(QString("margin at 34.00 m/s: %1 %").arg(100 * m, 0, 'f', 1)), -1)
        << text.toStdString();
    EXPECT_NE(text.indexOf(ui::toText(ui::marginBand(m))), -1) << text.toStdString();
    // No model bands at the demo device's sines? They are: the specimen is stored; the
    // estimate is collecting.
    EXPECT_NE(panel.dampingText().indexOf("collecting ("), -1) << panel.dampingText().toStdString();

    QTest::qWait(1500);  // a record of at least 1.5 s
    panel.stop();
    ASSERT_GT(panel.lastRunId(), 0) << panel.statusText().toStdString();
    const auto run = db::RunRepository(c).find(panel.lastRunId());
    ASSERT_TRUE(run);
    ASSERT_EQ(run->status, lab::RunStatus::Complete) << panel.statusText().toStdString();
    EXPECT_TRUE(panel.seriesOnsetPending());  // again, with the stored run
    w.until([&] { return !panel.seriesOnsetPending(); });
    ASSERT_TRUE(panel.seriesOnset());
    const auto again = db::analyzeSeriesMargin(c, series.id, config);
    EXPECT_EQ(again.runs.size(), want.runs.size() + 1);  // the stored run below flutter
    EXPECT_EQ(panel.seriesOnset()->analysedRuns, int(again.runs.size()));
    EXPECT_EQ(panel.seriesOnset()->predicted.has_value(), again.predicted() != nullptr);
    if (again.predicted()) {
        EXPECT_EQ(panel.seriesOnset()->predicted->velocity, again.predicted()->velocity);
    } else {
        EXPECT_NE(panel.marginText().indexOf("no extrapolation yet: "), -1)
            << panel.marginText().toStdString();
    }
}

#endif

#ifdef FLUTTERLAB_HAVE_DAQ

#include "db/Acquisition.h"
#include "ui/live/LiveModalEstimate.h"
#include "ui/support/TestSupport.h"

#include <QDir>
#include <QGuiApplication>
#include <QLabel>
#include <QPushButton>

// Start on the simulated rig synthesises the whole run (here the demo turbulence series' gust,
// 24 s at 250 Hz, marched in time: a second or more) on a worker thread: a QTimer on the GUI
// thread keeps firing while it computes (asked every 5 ms; no gap of 250 ms, a quarter of the
// ticks at least), saying so, with Start, Zero, Record and Stop off meanwhile; then it acquires.
TEST(LivePanel, TheGuiThreadKeepsProcessingEventsWhileTheRigSynthesisesItsRun) {
    QTemporaryDir dir;
    ui::DatabaseSession session;
    ASSERT_TRUE(session.open(ui::test::demoDatabaseCopy(dir), false));
    auto& c = session.database().connection();
    const auto series = *db::SeriesRepository(c).find(db::demoTurbulenceSeries().name);
    ui::LivePanel panel(&session);
    panel.resize(1280, 800);
    panel.show();
    panel.setSource("simulated", "", 250);
    panel.refreshSpecimens();
    panel.setSpecimen(QString::fromStdString(series.specimenCode));
    panel.setRunConditions(QString::fromStdString(series.name), 34.0, 24, true);
    std::vector<QPushButton*> buttons;
    for (const char* name : {"liveStart", "liveZero", "liveRecord", "liveStop"}) {
        buttons.push_back(panel.findChild<QPushButton*>(name));
        ASSERT_NE(buttons.back(), nullptr) << name;
    }
    int ticks = 0, enabled = 0, saying = 0;
    double longestGapMs = 0;
    QElapsedTimer since, all;
    QTimer timer;
    QObject::connect(&timer, &QTimer::timeout, [&] {
        ++ticks;
        for (auto* b : buttons) enabled += b->isEnabled();
        saying += panel.statusText().startsWith("synthesising the simulated rig's run (24 s)");
        if (ticks == 20 && QGuiApplication::platformName() == "xcb") {  // the panel meanwhile
            const QString shots = qEnvironmentVariable("FLUTTERLAB_SCREENSHOT_DIR",
                                                       QDir::current().filePath("screenshots"));
            QDir().mkpath(shots);
            panel.grab().save(QDir(shots).filePath("live_panel_synthesising.png"));
        }
        longestGapMs = std::max(longestGapMs, double(since.nsecsElapsed()) / 1e6);
        since.restart();
    });
    timer.start(5);
    since.start();
    all.start();
    panel.start();
    const double elapsedMs = double(all.nsecsElapsed()) / 1e6;
    longestGapMs = std::max(longestGapMs, double(since.nsecsElapsed()) / 1e6);  // to the end
    timer.stop();
    ASSERT_TRUE(panel.running()) << panel.statusText().toStdString();
    ASSERT_GT(elapsedMs, 200) << "a synthesis this quick shows nothing about the GUI thread";
    EXPECT_LT(longestGapMs, 250) << "while the rig synthesised for " << elapsedMs << " ms";
    EXPECT_GE(ticks, int(elapsedMs / 5 / 4)) << elapsedMs << " ms";
    EXPECT_EQ(enabled, 0);  // no Start, Zero, Record or Stop while the source is made
    EXPECT_EQ(saying, ticks) << panel.statusText().toStdString();
    panel.stop();
}

// The simulated rig shaken by the demo turbulence series' gust at 34 m/s, recorded into that
// series at 250 Hz: "collecting" until 20 s have arrived, then the torsion-like mode's estimate,
// identifyOutputOnly of the first 20 s of the stored record with the series analysis' bands;
// beside it the series' onset and the margin in its band. Under Xvfb: the screenshot.
TEST(LivePanel, TurbulenceRigRunShowsItsDampingEstimateAndMargin) {
    QTemporaryDir dir;
    ui::DatabaseSession session;
    ASSERT_TRUE(session.open(ui::test::demoDatabaseCopy(dir), false));
    auto& c = session.database().connection();
    const auto series = *db::SeriesRepository(c).find(db::demoTurbulenceSeries().name);
    ui::LivePanel panel(&session);
    panel.resize(1280, 800);
    panel.show();
    panel.setSource("simulated", "", 250);
    panel.refreshSpecimens();
    panel.setSpecimen(QString::fromStdString(series.specimenCode));
    panel.setRunConditions(QString::fromStdString(series.name), 34.0, 24, true);
    EXPECT_NEAR(panel.rootAngleDegrees(), 2.0, 1e-9);  // the series' runs'
    panel.start();
    ASSERT_TRUE(panel.running()) << panel.statusText().toStdString();
    panel.record();
    ASSERT_TRUE(panel.recording()) << panel.statusText().toStdString();
    ASSERT_TRUE(panel.estimator());
    TickWatch w;
    w.until([&] { return panel.estimator()->snapshot().receivedS >= 5; }, 30000);
    EXPECT_NE(
        panel.dampingText().indexOf(QRegularExpression(R"(collecting \([0-9.]+ s of 20.0 s\))")),
        -1)
        << panel.dampingText().toStdString();
    w.until([&] { return panel.estimator()->snapshot().identifications > 0; }, 40000);
    ASSERT_GT(panel.estimator()->snapshot().identifications, 0);
    QTest::qWait(1100);  // the readouts' once a second
    EXPECT_NE(panel.dampingText().indexOf("torsion-like (1T): "), -1)
        << panel.dampingText().toStdString();
    ASSERT_TRUE(panel.seriesOnset());
    EXPECT_NE(panel.marginText().indexOf("margin at 34.00 m/s: "), -1)
        << panel.marginText().toStdString();
    EXPECT_LT(w.longestGapMs, 250);
    if (QGuiApplication::platformName() == "xcb") {
        const QString shots = qEnvironmentVariable("FLUTTERLAB_SCREENSHOT_DIR",
                                                   QDir::current().filePath("screenshots"));
        QDir().mkpath(shots);
        const QImage shot = panel.grab().toImage();
        EXPECT_EQ(shot.size(), QSize(1280, 800));
        EXPECT_TRUE(shot.save(QDir(shots).filePath("live_panel_damping.png")));
    }
    const auto s = panel.estimator()->snapshot();
    panel.stop();
    const auto id = panel.lastRunId();
    ASSERT_GT(id, 0) << panel.statusText().toStdString();
    // Second method: the stored record's first 20 s, identified as the series analysis does.
    auto h = db::loadRunHistory(c, id);
    ASSERT_GE(h.durationS(), 20.0);
    for (auto& ch : h.channels) ch.samples.resize(5000);
    const auto margin =
        db::analyzeSeriesMargin(c, series.id, ui::loadModelOptions(c, series.id).config());
    const db::RunMargin* run = nullptr;
    for (const auto& r : margin.runs)
        if (r.runId == id) run = &r;
    ASSERT_TRUE(run) << "the stored run is analysed with the series";
    const auto want = signal::identifyOutputOnly(h, db::identificationOptions(run->model));
    ASSERT_TRUE(s.latest);
    EXPECT_NEAR(s.identifiedAtS, 20.0, 1e-9);
    const auto* a = s.latest->mode("1T");
    const auto* b = want.mode("1T");
    ASSERT_TRUE(a && b) << want.status.reason;
    EXPECT_NEAR(a->frequencyHz, b->frequencyHz, 1e-9 * b->frequencyHz);
    EXPECT_NEAR(a->dampingRatio, b->dampingRatio, 1e-9);
    // And the physics: the rig's torsion-like damping is the model's linearised root's there
    // (the rig marches that model) within the estimate's stated 95 % interval.
    ASSERT_EQ(s.model.size(), 2u);
    ASSERT_GT(a->dof, 0) << a->reason;
    EXPECT_NEAR(a->dampingRatio, s.model[1].dampingRatio, a->dampingHalfWidth);
    EXPECT_NEAR(a->frequencyHz, s.model[1].frequencyHz, a->frequencyHalfWidth);
}

#endif

#ifdef FLUTTERLAB_HAVE_DAQ
// The panel's tap reaches the simulated rig: W-0290 at 20 m/s and 0° (below flutter), no gust,
// a 0.002 N s tap 2.5 s into a 4 s record at 500 Hz, recorded from the start. The wing rests on
// its steady deflection until the tap (no initial perturbation with an input: the stored torsion
// output is flat to the instrument's noise), then rings and decays — its 1T damping of a few per
// cent empties the ring within half a second. A tap after the record's end is refused, naming
// the rule, and nothing starts.
TEST(LivePanel, TapAtTheTipGivesTheSimulatedRigAFreeDecay) {
    QTemporaryDir dir;
    ui::DatabaseSession session;
    ASSERT_TRUE(session.open(ui::test::demoDatabaseCopy(dir), false));
    auto& c = session.database().connection();
    ui::LivePanel panel(&session);
    panel.resize(1280, 800);
    panel.show();
    panel.setSource("simulated", "", 500);
    panel.refreshSpecimens();
    panel.setSpecimen("W-0290");
    panel.setRunConditions("tap test", 20.0, 4, false);
    panel.setRootAngle(0);

    panel.setTap(0.002, 4.5);  // after the record's end
    panel.start();
    EXPECT_FALSE(panel.running());
    EXPECT_NE(panel.statusText().indexOf("tap time [s] = 4.5: must lie before the end of the "
                                         "rig's record (rig length 4 s)"),
              -1)
        << panel.statusText().toStdString();

    panel.setTap(0.002, 2.5);
    panel.start();
    ASSERT_TRUE(panel.running()) << panel.statusText().toStdString();
    panel.record();
    ASSERT_TRUE(panel.recording()) << panel.statusText().toStdString();
    TickWatch w;
    // the rig's record ends after 4 s; the panel's next tick stops and stores the run
    w.until([&] { return panel.lastRunId() > 0; }, 20000);
    const auto id = panel.lastRunId();
    ASSERT_GT(id, 0) << panel.statusText().toStdString();
    const auto h = db::loadRunHistory(c, id);
    int torsion = -1;
    for (std::size_t i = 0; i < h.channels.size(); ++i)
        if (h.channels[i].name == "torsion") torsion = int(i);
    ASSERT_GE(torsion, 0);
    const auto& x = h.channels[std::size_t(torsion)].samples;
    ASSERT_GT(x.size(), 1000u);
    // the peak after the tap, and the record before it and well after it
    std::size_t peak = 0;
    double mean = 0;
    const std::size_t quiet = x.size() / 4;
    for (std::size_t i = 0; i < quiet; ++i) mean += x[i] / double(quiet);
    for (std::size_t i = 0; i < x.size(); ++i)
        if (std::abs(x[i] - mean) > std::abs(x[peak] - mean)) peak = i;
    auto rms = [&](std::size_t a, std::size_t b) {
        double s = 0;
        for (std::size_t i = a; i < b; ++i) s += (x[i] - mean) * (x[i] - mean);
        return std::sqrt(s / double(b - a));
    };
    const double before = rms(0, quiet), ring = rms(peak, std::min(x.size(), peak + 25)),
                 later = rms(std::min(x.size() - 50, peak + 250), x.size());
    EXPECT_GT(peak, x.size() / 2) << "the tap falls 2.5 s into the 4 s record";
    EXPECT_GT(ring, 20 * before) << before << " V before the tap, " << ring << " after it";
    EXPECT_LT(later, 0.2 * ring) << "0.5 s after the tap the ring has decayed";
    const auto run = db::RunRepository(c).find(id);
    ASSERT_TRUE(run);
    EXPECT_LT(later, 2 * before) << "back at the instrument's noise";
    EXPECT_FALSE(run->flutterObserved) << "a decaying ring is not a limit cycle";
}
#endif
