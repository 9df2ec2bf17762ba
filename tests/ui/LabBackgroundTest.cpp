// The window's background work (analyses and Export ▸ Report), offscreen on a copy of the demo
// database: every view opens with its measured data and a "computing" badge and gets its
// prediction from the AnalysisRunner; the LCO plots of the demo's constant-root-angle series
// overlay the harmonic-balance cycles on the measured runs; File > Export > Report writes the
// demo W-0290 series as PDF and HTML from a background thread with its own connection.
#include "db/SeriesRepository.h"
#include "db/StaticTestRepository.h"
#include "db/VibrationRepository.h"
#include "ui/analysis/AnalysisRunner.h"
#include "ui/analysis/ReportExportJob.h"
#include "ui/data/DatabaseSession.h"
#include "ui/editors/EntityEditor.h"
#include "ui/plots/PlotView.h"
#include "ui/support/LabFixture.h"
#include "ui/views/ReportExportPanel.h"
#include "ui/views/SeriesView.h"

#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QProgressBar>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTreeView>
#include <cmath>

using namespace flutter;
using namespace flutter::ui;
using flutter::ui::test::fill;

namespace {

class Background : public test::LabFixture {
protected:
    db::Connection& conn() { return window().session().database().connection(); }
    lab::TestSeries demoSeries() {
        for (const auto& s : db::SeriesRepository(conn()).forSpecimen("W-0290"))
            if (s.kind == lab::SeriesKind::ConstantRootAngle) return s;
        ADD_FAILURE() << "the demo has no constant-root-angle series of W-0290";
        return {};
    }
};

bool computing(const PlotSpec& s) { return s.badges.join(" ").contains("computing"); }
int predictedNodeLines(const PlotView& v) {  // PlotKinds nodeLinePlot: "<mode> predicted (<Hz>)"
    int n = 0;
    for (const auto& c : v.spec().predictions) n += c.name.contains("predicted");
    return n;
}

}  // namespace

TEST_F(Background, EntityViewsShowComputingFirstThenThePrediction) {
    const std::string code = "P-0290";
    auto* st = window().openEditor(EditorKind::StaticTest, code);
    fill(*st, "points", "0, 0, 0, 0, 0\n50, 0.1, 0.01, 1.2, 0.1\n100, 0.2, 0.02, 2.4, 0.2");
    ASSERT_TRUE(st->save()) << st->generalError().toStdString();
    const auto id = db::StaticTestRepository(conn()).forSpecimen(code).at(0).id;
    auto* plot = qobject_cast<PlotView*>(window().openEntity(NodeKind::StaticTest, id));
    ASSERT_NE(plot, nullptr);
    // Back in the event loop with the measured points only: the model runs on the runner.
    EXPECT_TRUE(window().runner().isRunning());
    EXPECT_EQ(plot->spec().experiments.size(), 1u);
    EXPECT_TRUE(plot->spec().predictions.empty());
    EXPECT_TRUE(computing(plot->spec()));
    window().runner().waitForIdle();
    EXPECT_FALSE(plot->spec().predictions.empty());
    EXPECT_FALSE(computing(plot->spec()));

    auto* vib = window().openEditor(EditorKind::VibrationTest, code);
    fill(*vib, "modes", "1B, 7.9\n2B, 50\n1T, 60");
    ASSERT_TRUE(vib->save()) << vib->generalError().toStdString();
    QWidget* w = window().openEntity(NodeKind::VibrationTest,
                                     db::VibrationRepository(conn()).forSpecimen(code).at(0).id);
    ASSERT_NE(w, nullptr);
    auto* table = w->findChild<QTableWidget*>("FrequencyTable");
    ASSERT_NE(table, nullptr);
    ASSERT_EQ(table->rowCount(), 3);
    EXPECT_TRUE(window().runner().isRunning());
    EXPECT_TRUE(table->item(0, 2)->text().contains("computing"));
    // The plate outline is drawn as a line from the start; predicted node lines come later.
    EXPECT_EQ(predictedNodeLines(*window().currentPlot()), 0);
    EXPECT_TRUE(computing(window().currentPlot()->spec()));
    window().runner().waitForIdle();
    bool ok = false;
    EXPECT_GT(table->item(0, 2)->text().toDouble(&ok), 0.0);
    EXPECT_TRUE(ok) << table->item(0, 2)->text().toStdString();
    EXPECT_GT(predictedNodeLines(*window().currentPlot()), 0);
    EXPECT_FALSE(computing(window().currentPlot()->spec()));

    // Opened again: the cache answers at once, without a thread (the key is the specimen's
    // model, so the vibration test logged meanwhile does not invalidate it).
    const int hits = window().runner().cacheHits();
    plot = qobject_cast<PlotView*>(window().openEntity(NodeKind::StaticTest, id));
    ASSERT_NE(plot, nullptr);
    EXPECT_FALSE(window().runner().isRunning());
    EXPECT_EQ(window().runner().cacheHits(), hits + 1);
    EXPECT_FALSE(plot->spec().predictions.empty());
    EXPECT_FALSE(computing(plot->spec()));

    if (!window().projectModel().find(NodeKind::AirfoilFrame, 1).isValid())
        GTEST_SKIP() << "no frames in the demo";
    auto* frame = qobject_cast<PlotView*>(window().openEntity(NodeKind::AirfoilFrame, 1));
    ASSERT_NE(frame, nullptr);
    EXPECT_FALSE(frame->spec().experiments.empty());
    EXPECT_TRUE(frame->spec().predictions.empty());
    EXPECT_TRUE(computing(frame->spec()));
    window().runner().waitForIdle();
    EXPECT_FALSE(frame->spec().predictions.empty());
}

TEST_F(Background, LcoPlotsOverlayTheHarmonicBalancePredictionOnTheDemoSeries) {
    const auto series = demoSeries();
    SeriesView* view = window().openSeries(series.id);
    ASSERT_NE(view, nullptr);
    for (int k = 0; k < 4; ++k) EXPECT_TRUE(view->lcoPlot(k).spec().predictions.empty());
    window().runner().waitForIdle();
    ASSERT_TRUE(view->hasPrediction());
    for (int k = 0; k < 4; ++k) {
        const PlotSpec& s = view->lcoPlot(k).spec();
        SCOPED_TRACE(s.title.toStdString());
        ASSERT_FALSE(s.experiments.empty()) << "measured runs";
        bool filled = false;  // the oscillating runs (35-36 m/s) are filled symbols
        for (const auto& set : s.experiments)
            for (const auto& p : set.points) filled = filled || p.unsteady;
        if (k >= 2) {
            EXPECT_TRUE(filled);
        }
        ASSERT_FALSE(s.predictions.empty()) << s.badges.join("; ").toStdString();
        for (const auto& c : s.predictions) {
            EXPECT_EQ(c.style, LineStyle::Dotted);
            ASSERT_EQ(c.parts.size(), 1u);
            ASSERT_GE(c.parts[0].size(), 2u);
            for (const auto& p : c.parts[0])
                EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && p.x > 0);
        }
    }
    // Amplitude continuation from 0.25° of tip twist: the first cycle sits near the
    // small-amplitude (0.05°) flutter boundary at the series' root angle, a second route
    // to the onset (flutterBoundary continued in root angle).
    const auto& twist = view->lcoPlot(3).spec().predictions.front().parts.at(0);
    const auto& fb = view->plotViews()[4]->spec().predictions;
    ASSERT_FALSE(fb.empty());
    double onset = 0, best = 1e9;
    for (const auto& p : fb.front().parts.at(0))
        if (std::abs(p.x - 2.0) < best)
            best = std::abs(p.x - 2.0), onset = p.y;  // x [deg], y [m/s]
    ASSERT_LT(best, 0.6);
    // Tolerance from the branch itself: the boundary is the cycle of a_fb = 0.05° (Boundary
    // options' amplitude), the first plotted one has a0 = 0.25°, the next a1. Along a branch
    // U - U_f ~ c·a^p the step a_fb → a0 is (a0^p - a_fb^p)/(a1^p - a0^p) times the step
    // a0 → a1: 0.32 for p = 2 (smooth Hopf), 0.8 for p = 1, 1.33 for p = 0.5; the factor
    // 2·(a0 - a_fb)/(a1 - a0) = 1.6 covers p >= 0.35, plus 0.01 m/s for the convergence of the
    // two solvers. Measured on the demo: 31.43 vs 31.41 m/s, bound 0.09 m/s.
    ASSERT_GE(twist.size(), 2u);
    const double aFb = 0.05, a0 = twist[0].y, a1 = twist[1].y;
    const double bound = 2 * (a0 - aFb) / (a1 - a0) * std::abs(twist[1].x - twist[0].x) + 0.01;
    EXPECT_NEAR(twist.front().x, onset, bound);
    // The cycles come in amplitude order from the smallest asked for (0.25° of tip twist, in
    // steps of 0.25°; a step that does not converge is left out).
    EXPECT_GE(twist.front().y, 0.25 - 0.01);
    for (std::size_t i = 1; i < twist.size(); ++i) EXPECT_GT(twist[i].y, twist[i - 1].y);
}

TEST_F(Background, ExportReportWritesTheDemoSeriesAsPdfAndHtmlInTheBackground) {
    const auto series = demoSeries();
    window().projectTree().setCurrentIndex(
        window().projectModel().find(NodeKind::TestSeries, series.id));
    const auto sel = window().selectedReportSelection();
    ASSERT_TRUE(sel.has_value());
    EXPECT_EQ(sel->scope, ReportScope::Series);
    EXPECT_EQ(sel->name.toStdString(), series.name);
    emit window().exportReportRequested();  // File > Export > Report: the panel, no dialog
    EXPECT_FALSE(window().reportDock().isHidden());
    ASSERT_TRUE(window().reportPanel().selection().has_value());
    EXPECT_EQ(window().reportPanel().selection()->name, sel->name);

    bool lastOk = false;
    QStringList lastFiles;
    QObject::connect(
        &window().reportJob(), &ReportExportJob::finished,
        [&](bool ok, const QStringList& files, const QString&) { lastOk = ok, lastFiles = files; });
    // Cancelled at once: nothing is written.
    const QString cancelled = dir_.filePath("cancelled.pdf");
    ASSERT_TRUE(window().exportReport(*sel, ReportFormat::Pdf, cancelled));
    window().reportJob().cancel();
    window().reportJob().waitForIdle();
    EXPECT_FALSE(lastOk);
    EXPECT_FALSE(QFileInfo::exists(cancelled));

    const QString pdf = dir_.filePath("w0290.pdf"), html = dir_.filePath("w0290.html");
    ASSERT_TRUE(window().exportReport(*sel, ReportFormat::Pdf, pdf));
    EXPECT_TRUE(window().reportJob().isRunning());
    EXPECT_FALSE(window().reportProgressBar().isHidden());
    EXPECT_FALSE(window().exportReport(*sel, ReportFormat::Html, html)) << "one export at a time";
    window().reportJob().waitForIdle();
    EXPECT_TRUE(lastOk);
    EXPECT_TRUE(window().reportProgressBar().isHidden());
    ASSERT_TRUE(QFileInfo(pdf).size() > 0);
    EXPECT_TRUE(lastFiles.contains(pdf));
    EXPECT_EQ(window().reportPanel().written(), pdf);  // the panel's Open opens it
    if (!QStandardPaths::findExecutable("pdftotext").isEmpty()) {
        QProcess p;
        p.start("pdftotext", {"-raw", pdf, "-"});
        ASSERT_TRUE(p.waitForFinished(20000));
        EXPECT_TRUE(QString::fromUtf8(p.readAllStandardOutput())
                        .contains(QString::fromStdString(series.name)));
    }
    ASSERT_TRUE(window().exportReport(*sel, ReportFormat::Html, html));
    window().reportJob().waitForIdle();
    EXPECT_TRUE(lastOk);
    QFile f(html);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_TRUE(QString::fromUtf8(f.readAll()).contains(QString::fromStdString(series.name)));
}
