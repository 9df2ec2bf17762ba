// The Live panel's damping estimate (ui/live/LiveModalEstimate.h): on the demo's simulated
// turbulence-driven records it is the series analysis' identification of the same samples
// (identifyOutputOnly with the bands from the model's roots at the run's speed), it updates as
// chunks arrive, and its worker leaves the GUI thread free.
#include "ui/live/LiveModalEstimate.h"

#include "core/signal/Decimation.h"
#include "db/Acquisition.h"
#include "db/Database.h"
#include "db/DemoDatabase.h"
#include "db/MaterialRepository.h"
#include "db/SeriesMargin.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "ui/analysis/ModelOptions.h"
#include "ui/support/LabFixture.h"

#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <gtest/gtest.h>

#include <random>

using namespace flutter;
using flutter::ui::LiveModalEstimator;
using flutter::ui::LiveModalSetup;

namespace {

// The demo turbulence series, analysed as `flutterlab analyze margin` does.
struct TurbulenceSeries {
    QTemporaryDir dir;
    db::Database database{ui::test::demoDatabaseCopy(dir).toStdString()};
    db::Connection& c = database.connection();
    lab::TestSeries series = *db::SeriesRepository(c).find(db::demoTurbulenceSeries().name);
    aeroelastic::AeroelasticConfig config = ui::loadModelOptions(c, series.id).config();
    db::SeriesMargin margin = db::analyzeSeriesMargin(c, series.id, config);

    // The estimator of run `k` of the analysis, as the panel sets it up at Record.
    LiveModalSetup setup(const db::RunMargin& run, double segmentS) {
        LiveModalSetup s;
        s.sampleRateHz = db::loadRunHistory(c, run.runId).sampleRateHz;
        s.bendingIndex = 1;  // the chunks below carry torsion first
        s.torsionIndex = 0;
        s.velocity = run.velocity;
        s.rootAngleRad = margin.rootAngleRad;
        s.specimen = db::SpecimenRepository(c).find(series.specimenCode);
        s.materials = db::MaterialRepository(c).library();
        s.config = config;
        s.segmentS = segmentS;
        return s;
    }
};

// The record in chunks of random length (torsion, bending), as the acquisition hands them over.
std::vector<signal::SampleChunk> chunksOf(const signal::TimeHistory& h, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<std::size_t> length(1, 400);
    const auto& b = h.channels.at(0).name == "bending" ? h.channels[0] : h.channels[1];
    const auto& t = h.channels.at(0).name == "torsion" ? h.channels[0] : h.channels[1];
    std::vector<signal::SampleChunk> out;
    for (std::size_t k = 0; k < h.frames();) {
        const std::size_t n = std::min(length(rng), h.frames() - k);
        signal::SampleChunk c;
        c.firstFrame = k;
        c.channels.push_back({t.samples.begin() + long(k), t.samples.begin() + long(k + n)});
        c.channels.push_back({b.samples.begin() + long(k), b.samples.begin() + long(k + n)});
        out.push_back(std::move(c));
        k += n;
    }
    return out;
}

void waitIdle(const LiveModalEstimator& e) {
    QElapsedTimer t;
    t.start();
    while (!e.idle() && t.elapsed() < 60000) QTest::qWait(5);
    ASSERT_TRUE(e.idle());
}

}  // namespace

// Second method: the series analysis identifies each stored run with identifyOutputOnly in 8
// jackknife segments of its 20 s record (2.5 s each); the live estimate after those 20 s is
// the same identification, chunk boundaries notwithstanding, to rounding.
TEST(LiveDamping, EstimateOnATurbulenceRecordEqualsTheSeriesIdentification) {
    TurbulenceSeries d;
    ASSERT_GE(d.margin.runs.size(), 3u);
    for (const auto& run : {d.margin.runs.front(), d.margin.runs.back()}) {
        const auto h = db::loadRunHistory(d.c, run.runId);
        ASSERT_NEAR(h.durationS(), 20.0, 1e-9);  // the live estimate's 8 segments of 2.5 s
        LiveModalEstimator live(d.setup(run, 2.5));
        EXPECT_DOUBLE_EQ(live.enoughS(), 20.0);
        for (const auto& k : chunksOf(h, unsigned(run.sequence))) live.append(k);
        waitIdle(live);
        const auto s = live.snapshot();
        ASSERT_TRUE(s.setupError.empty()) << s.setupError;
        EXPECT_NEAR(s.receivedS, 20.0, 1e-9);
        ASSERT_EQ(s.identifications, 1);  // at the 8th segment's end, the record's last frame
        ASSERT_TRUE(s.latest);
        ASSERT_EQ(s.model.size(), run.model.size());
        EXPECT_NEAR(s.model[1].frequencyHz, run.model[1].frequencyHz, 1e-9);
        const auto& want = run.identification;
        ASSERT_EQ(s.latest->status.code, want.status.code) << s.latest->status.reason;
        EXPECT_EQ(s.latest->segments, want.segments);
        for (const char* label : {"1B", "1T"}) {
            const auto* a = s.latest->mode(label);
            const auto* b = want.mode(label);
            ASSERT_EQ(a != nullptr, b != nullptr) << label << " run " << run.sequence;
            if (!b) continue;
            EXPECT_NEAR(a->frequencyHz, b->frequencyHz, 1e-9 * b->frequencyHz) << label;
            EXPECT_NEAR(a->dampingRatio, b->dampingRatio, 1e-9) << label;
            EXPECT_NEAR(a->dampingSE, b->dampingSE, 1e-9) << label;
            EXPECT_NEAR(a->dampingHalfWidth, b->dampingHalfWidth, 1e-9) << label;
        }
        // In words: the torsion-like mode's frequency and damping ratio with their interval.
        const auto* t = want.mode("1T");
        ASSERT_TRUE(t);
        const QString text = ui::dampingText(s);
        EXPECT_NE(text.indexOf(QString("torsion-like (1T): %1 ± %2 Hz, damping ratio %3 ± %4 %")
                                   .arg(t->frequencyHz, 0, 'f', 2)
                                   .arg(t->frequencyHalfWidth, 0, 'f', 2)
                                   .arg(100 * t->dampingRatio, 0, 'f', 2)
                                   .arg(100 * t->dampingHalfWidth, 0, 'f', 2)),
                  -1)
            << text.toStdString();
    }
}

// With 1 s segments the first estimate comes after 8 s, then one at the end of every segment:
// each on the record received so far (its jackknife on one more segment), and before the first
// "collecting (x s of 8.0 s)".
TEST(LiveDamping, EstimateUpdatesAsChunksArrive) {
    TurbulenceSeries d;
    const auto& run = d.margin.runs.back();
    const auto h = db::loadRunHistory(d.c, run.runId);
    LiveModalEstimator live(d.setup(run, 1.0));
    const auto chunks = chunksOf(h, 5);
    std::size_t fed = 0, k = 0;
    int before = 0;
    for (double upTo : {5.0, 8.0, 12.5, 20.0}) {
        for (; k < chunks.size() && double(fed) / h.sampleRateHz < upTo - 1e-9; ++k) {
            fed += chunks[k].frames();
            live.append(chunks[k]);
        }
        waitIdle(live);
        const auto s = live.snapshot();
        EXPECT_NEAR(s.receivedS, double(fed) / h.sampleRateHz, 1e-9);
        // One identification at 8 s and one at each further 1 s boundary passed.
        const int expected = s.receivedS < 8 ? 0 : 1 + int(s.receivedS - 8 + 1e-9);
        EXPECT_EQ(s.identifications, expected) << upTo;
        if (expected == 0) {
            EXPECT_FALSE(s.latest);
            EXPECT_NE(ui::dampingText(s).indexOf(
                          QString("collecting (%1 s of 8.0 s)").arg(s.receivedS, 0, 'f', 1)),
                      -1)
                << ui::dampingText(s).toStdString();
            continue;
        }
        ASSERT_TRUE(s.latest);
        EXPECT_GT(s.identifications, before);
        before = s.identifications;
        const double at = 8 + (expected - 1);
        EXPECT_NEAR(s.identifiedAtS, at, 1e-9);
        EXPECT_EQ(s.latest->segments, int(std::lround(at)));
        // Each estimate is identifyOutputOnly on the frames up to its segment's end.
        signal::TimeHistory part = h;
        for (auto& ch : part.channels)
            ch.samples.resize(std::size_t(std::lround(at * h.sampleRateHz)));
        auto o = db::identificationOptions(run.model);
        o.segments = s.latest->segments;
        const auto want = signal::identifyOutputOnly(part, o);
        const auto* a = s.latest->mode("1T");
        const auto* b = want.mode("1T");
        ASSERT_TRUE(a && b) << want.status.reason;
        EXPECT_NEAR(a->dampingRatio, b->dampingRatio, 1e-9);
        EXPECT_NEAR(a->frequencyHz, b->frequencyHz, 1e-9 * b->frequencyHz);
    }
}

// The worker, not the GUI thread, identifies: appending returns at once and a 5 ms timer keeps
// firing while the frames are processed and identified.
TEST(LiveDamping, TheGuiThreadKeepsProcessingEventsWhileIdentifying) {
    TurbulenceSeries d;
    const auto& run = d.margin.runs.back();
    const auto h = db::loadRunHistory(d.c, run.runId);
    auto setup = d.setup(run, 0.2);  // from 8 s an identification every 0.2 s: 61 of them
    setup.segments = 40;
    LiveModalEstimator live(setup);
    waitIdle(live);  // the bands are set up
    QElapsedTimer gui;
    gui.start();
    for (const auto& k : chunksOf(h, 9)) live.append(k);
    const double appendMs = double(gui.nsecsElapsed()) / 1e6;
    int ticks = 0;
    double longestGapMs = 0;
    QElapsedTimer sinceTick, busy;
    sinceTick.start();
    busy.start();
    QTimer timer;
    QObject::connect(&timer, &QTimer::timeout, [&] {
        ++ticks;
        longestGapMs = std::max(longestGapMs, double(sinceTick.nsecsElapsed()) / 1e6);
        sinceTick.restart();
    });
    timer.start(5);
    waitIdle(live);
    const double busyMs = double(busy.nsecsElapsed()) / 1e6;
    timer.stop();
    EXPECT_EQ(live.snapshot().identifications, 61);
    EXPECT_LT(appendMs, 0.2 * busyMs);  // the GUI thread only queued the chunks
    EXPECT_GE(ticks, int(busyMs / 5 / 4)) << busyMs << " ms";
    EXPECT_LT(longestGapMs, 200) << "over " << busyMs << " ms of identification";
}
