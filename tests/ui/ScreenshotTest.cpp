// Screenshots (1280x800) of the main window and of every plot kind, written to
// $FLUTTERLAB_SCREENSHOT_DIR (build/screenshots from the ctest entry that wraps this test in
// xvfb-run). Skipped on the offscreen platform (no display) unless FLUTTERLAB_REQUIRE_DISPLAY is
// set, in which case a missing display is a failure. A plot whose canvas shows none of its
// series' colours counts as rendered empty and fails the test.
#include "core/common/Units.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/StaticTestRepository.h"
#include "db/VibrationRepository.h"
#include "ui/LabWindow.h"
#include "ui/MainWindow.h"
#include "ui/analysis/AnalysisRunner.h"
#include "ui/data/DatabaseSession.h"
#include "ui/editors/Editors.h"
#include "ui/editors/RunLogForm.h"
#include "ui/plots/PlotView.h"
#include "ui/support/LabFixture.h"
#include "ui/support/SamplePlots.h"
#include "ui/support/SampleSnapshot.h"
#include "ui/support/TestSupport.h"
#include "ui/views/ModelOptionsPanel.h"
#include "ui/views/OverlayView.h"
#include "ui/views/ReportExportPanel.h"
#include "ui/views/RunsGrid.h"
#include "ui/views/SeriesView.h"
#include <QCheckBox>
#include <QScrollBar>
#include <QSettings>
#include <QTabWidget>
#include <QTableView>

#include <QCursor>
#include <QDir>
#include <QGuiApplication>
#include <QTest>
#include <QTreeView>
#include <gtest/gtest.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>

using namespace flutter::ui;
namespace db = flutter::db;

namespace {

// Canvas pixels in the series' colours that a plot with data must have (a handful of symbols
// or a short line give well over this at 1280x800).
constexpr int kMinDataPixels = 150;

bool haveDisplay() {
    return QGuiApplication::platformName() != "offscreen" &&
           QGuiApplication::platformName() != "minimal";
}

class Screenshot : public ::testing::Test {
protected:
    void SetUp() override {
        if (!haveDisplay()) {
            if (!qEnvironmentVariableIsEmpty("FLUTTERLAB_REQUIRE_DISPLAY"))
                FAIL() << "no display (platform " << QGuiApplication::platformName().toStdString()
                       << ")";
            GTEST_SKIP() << "needs a display (run through the xvfb ctest entry)";
        }
        dir_ = qEnvironmentVariable("FLUTTERLAB_SCREENSHOT_DIR",
                                    QDir::current().filePath("screenshots"));
        ASSERT_TRUE(QDir().mkpath(dir_));
        QCursor::setPos(0, 0);  // keep the value picker's cross hair out of the pictures
    }
    QString path(const QString& stem) const { return QDir(dir_).filePath(stem + ".png"); }

    // Data pixels on the canvas of view's plot.
    static int dataPixels(PlotView& view) {
        const QImage canvas = view.plot().canvas()->grab().toImage();
        return test::pixelsNear(canvas, view.spec().seriesColors(), 30);
    }

    QString dir_;

    // ApplicationViews: the window its steps shoot (1280x800), and the data pixels each plot
    // in the picture must have. Node lines are thin dashed polylines: fewer coloured pixels
    // than symbols, still far more than the 0-5 stray pixels of an empty canvas.
    LabWindow* app_ = nullptr;
    int minPixels_ = kMinDataPixels / 2;
    db::Connection& conn() { return app_->session().database().connection(); }
    // The window at 1280x800 on a copy of the demo database in `tmp` (as on a first start).
    void openDemoWindow(LabWindow& w, QTemporaryDir& tmp) {
        qputenv("FLUTTERLAB_DEMO_DB", test::demoDatabaseCopy(tmp).toUtf8());
        QSettings().remove("lastDatabase");
        w.resize(1280, 800);
        w.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
        ASSERT_TRUE(w.openInitialDatabase());
        app_ = &w;
    }
    void shoot(const QString& stem, const std::vector<PlotView*>& views) {
        QTest::qWait(30);
        const QImage shot = app_->grab().toImage();
        EXPECT_EQ(shot.size(), QSize(1280, 800));
        EXPECT_TRUE(shot.save(path(stem)));
        for (auto* v : views) {
            SCOPED_TRACE(v->spec().title.toStdString());
            EXPECT_GT(dataPixels(*v), minPixels_) << "plot rendered empty";
        }
    }
    // A static test typed in its editor, then its load-deflection plot.
    void shootStaticTest(const std::string& code) {
        auto* st = app_->openEditor(EditorKind::StaticTest, code);
        st->setValue("points", "0, 0, 0, 0, 0\n100, 0.1, 0.01, 1.1, 0.12\n200, 0.2, 0.02, 2.3, "
                               "0.25\n300, 0.3, 0.03, 3.3, 0.36");
        ASSERT_TRUE(st->save()) << st->generalError().toStdString();
        shoot("app_editor_static_test", {});
        const auto tests = db::StaticTestRepository(conn()).forSpecimen(code);
        ASSERT_EQ(tests.size(), 1u);
        auto* ld = qobject_cast<PlotView*>(app_->openEntity(NodeKind::StaticTest, tests[0].id));
        ASSERT_NE(ld, nullptr);
        app_->runner().waitForIdle();
        shoot("app_static_load_deflection", {ld});
    }
    // A vibration test typed in its editor, then its node lines.
    void shootVibrationTest(const std::string& code) {
        auto* vib = app_->openEditor(EditorKind::VibrationTest, code);
        vib->setValue("modes", "1B, 7.6\n1T, 39\n2B, 48");
        ASSERT_TRUE(vib->save());
        ASSERT_NE(app_->openEntity(NodeKind::VibrationTest,
                                   db::VibrationRepository(conn()).forSpecimen(code)[0].id),
                  nullptr);
        app_->runner().waitForIdle();
        minPixels_ = 12;
        shoot("app_vibration_node_lines", {app_->currentPlot()});
        minPixels_ = kMinDataPixels / 2;
    }
    // The first 2-D frame's lift loop, when the demo has frames.
    void shootAirfoilLoop() {
        if (!app_->projectModel().find(NodeKind::AirfoilFrame, 1).isValid()) return;
        auto* loop = qobject_cast<PlotView*>(app_->openEntity(NodeKind::AirfoilFrame, 1));
        ASSERT_NE(loop, nullptr);
        app_->runner().waitForIdle();
        shoot("app_airfoil_loop", {loop});
    }
    // A new series with four logged runs: every plot of its view with the prediction.
    void shootNewSeries(const std::string& code) {
        auto* se = app_->openEditor(EditorKind::TestSeries, code);
        se->setValue("name", "P-0290 screenshot series");
        ASSERT_TRUE(se->save());
        SeriesView* view =
            app_->openSeries(db::SeriesRepository(conn()).find("P-0290 screenshot series")->id);
        ASSERT_NE(view, nullptr);
        // The boundary stays on: the screenshot shows the first instability and its branches.
        // The oscillating runs give both amplitudes: each of the four LCO plots has symbols.
        struct R {
            const char *u, *a, *d, *t, *amp, *damp;
            bool flutter;
        };
        for (const R& r :
             {R{"15", "2", "2.0", "0.3", "", "", false}, R{"15", "5", "4.8", "0.8", "", "", false},
              R{"15", "8", "7.0", "1.4", "2.5", "6", true},
              R{"20", "4", "6.5", "1.2", "3.0", "8", true}}) {
            auto& f = view->runForm();
            f.setValue("velocity", r.u);
            f.setValue("rootAngle", r.a);
            f.setValue("tipDeflection", r.d);
            f.setValue("tipTwist", r.t);
            f.setValue("twistAmplitude", r.amp);
            f.setValue("deflectionAmplitude", r.damp);
            f.setValue("frequency", r.flutter ? "9.5" : "");
            f.setValue("flutter", r.flutter ? "1" : "0");
            ASSERT_TRUE(f.saveRunning()) << f.generalError().toStdString();
            ASSERT_TRUE(f.complete());
        }
        app_->runner().waitForIdle();
        ASSERT_TRUE(view->hasPrediction());
        const QStringList stems = {"app_series_steady_deflection",
                                   "app_series_steady_twist",
                                   "app_series_ug",
                                   "app_series_uf",
                                   "app_series_flutter_boundary",
                                   "app_series_lco_mean_deflection",
                                   "app_series_lco_total_tip_angle",
                                   "app_series_lco_deflection_amplitude",
                                   "app_series_lco_twist_amplitude"};
        for (int i = 0; i < view->plotTabs().count(); ++i) {
            // Typed runs have no time history: the damping trend is one sentence, no plot.
            if (view->plotTabs().widget(i) == &view->dampingTrendTab()) continue;
            view->plotTabs().setCurrentIndex(i);
            shoot(stems.value(i, QString("app_series_%1").arg(i)), {view->plotViews()[i]});
        }
        // The runs grid scrolled across its columns: every title whole at 1280 px.
        QScrollBar* across = view->runsGrid().view().horizontalScrollBar();
        for (int k = 1; k <= 3; ++k) {
            across->setValue(across->maximum() * k / 3);
            shoot(QString("app_series_runs_grid_%1").arg(k), {});
        }
        across->setValue(0);
    }
    // The demo's constant-root-angle series: LCO with the harmonic-balance prediction, then
    // File > Export > Report: the panel docked beside the plots.
    void shootDemoLcoSeries(QTemporaryDir& tmp) {
        for (const auto& s : db::SeriesRepository(conn()).forSpecimen("W-0290")) {
            if (s.kind != flutter::lab::SeriesKind::ConstantRootAngle) continue;
            SeriesView* demo = app_->openSeries(s.id);
            ASSERT_NE(demo, nullptr);
            app_->runner().waitForIdle();
            demo->plotTabs().setCurrentIndex(8);  // LCO twist amplitude
            EXPECT_FALSE(demo->lcoPlot(3).spec().predictions.empty());
            shoot("app_series_lco_with_prediction", {&demo->lcoPlot(3)});
            demo->plotTabs().setCurrentIndex(5);
            shoot("app_series_lco_mean_deflection_with_prediction", {&demo->lcoPlot(0)});
            app_->projectTree().setCurrentIndex(
                app_->projectModel().find(NodeKind::TestSeries, s.id));
            emit app_->exportReportRequested();
            app_->reportPanel().setPath(tmp.filePath("report.pdf"));
            shoot("app_report_export_panel", {});
            break;
        }
    }
    // The demo's turbulence-driven series: the damping and frequency trends side by side.
    void shootDampingTrend() {
        const auto s =
            db::SeriesRepository(conn()).find("SIMULATED W-0290 turbulence root angle 2 deg");
        ASSERT_TRUE(s);
        SeriesView* view = app_->openSeries(s->id);
        ASSERT_NE(view, nullptr);
        view->plotTabs().setCurrentWidget(&view->dampingTrendTab());
        app_->runner().waitForIdle();
        ASSERT_TRUE(view->hasDampingTrend());
        shoot("app_series_damping_trend", {&view->dampingTrendPlot(), &view->frequencyTrendPlot()});
    }
};

}  // namespace

TEST_F(Screenshot, EveryPlotKind) {
    // One window, redrawn per kind (mapping a window per kind costs far more than drawing).
    const auto kinds = test::samplePlotKinds();
    PlotView view(kinds.front().second);
    view.resize(1280, 800);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    for (const auto& [stem, spec] : kinds) {
        SCOPED_TRACE(stem.toStdString());
        view.setSpec(spec);
        const QImage shot = view.grab().toImage();
        EXPECT_EQ(shot.size(), QSize(1280, 800));
        EXPECT_TRUE(shot.save(path(stem)));
        EXPECT_GT(dataPixels(view), kMinDataPixels) << "plot rendered empty";
    }
}

TEST_F(Screenshot, EmptyPlotIsDetectedAsEmpty) {
    // The emptiness check of EveryPlotKind can fail: a plot without points shows none.
    PlotSpec spec = test::sampleLoadDeflection();
    for (auto& e : spec.experiments) e.points.clear();
    spec.predictions.clear();
    PlotView view(spec);
    view.resize(1280, 800);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    view.grab().toImage().save(path("empty_plot"));
    EXPECT_LT(dataPixels(view), kMinDataPixels);
}

TEST_F(Screenshot, MainWindowWithAPlotTab) {
    MainWindow w;
    w.setSnapshot(test::sampleSnapshot());
    const auto kinds = test::samplePlotKinds();
    w.openPlot("Flutter boundary", kinds[8].second);
    PlotView* view = w.openPlot("Static load–deflection", test::sampleLoadDeflection());
    w.projectTree().setCurrentIndex(w.projectModel().find(NodeKind::Specimen, 10));
    w.resize(1280, 800);
    w.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
    QTest::qWait(50);
    const QImage shot = w.grab().toImage();
    EXPECT_EQ(shot.size(), QSize(1280, 800));
    EXPECT_TRUE(shot.save(path("main_window")));
    EXPECT_GT(dataPixels(*view), kMinDataPixels / 2) << "plot tab rendered empty";
}

// The real views of the application on the demo database: static test, frequencies and node
// lines, a 2-D loop, and every plot of a series with logged runs and its predictions.
TEST_F(Screenshot, ApplicationViews) {
    QTemporaryDir tmp;
    LabWindow w;
    ASSERT_NO_FATAL_FAILURE(openDemoWindow(w, tmp));
    shoot("app_main_window", {});
    ASSERT_NO_FATAL_FAILURE(shootStaticTest("P-0290"));
    ASSERT_NO_FATAL_FAILURE(shootVibrationTest("P-0290"));
    ASSERT_NO_FATAL_FAILURE(shootAirfoilLoop());
    ASSERT_NO_FATAL_FAILURE(shootNewSeries("P-0290"));
    ASSERT_NO_FATAL_FAILURE(shootDampingTrend());
    ASSERT_NO_FATAL_FAILURE(shootDemoLcoSeries(tmp));
}

namespace {
// A series typed for the overlay picture (simulated, never data): (U m/s, root angle deg,
// flutter) per run.
std::int64_t typedOverlaySeries(db::Connection& c, const std::string& code,
                                const std::vector<std::tuple<double, double, bool>>& runs) {
    flutter::lab::TestSeries s;
    s.name = code + " screenshot";
    s.specimenCode = code;
    s.simulated = true;
    const std::int64_t id = db::SeriesRepository(c).insert(s);
    int k = 0;
    for (const auto& [u, deg, onset] : runs) {
        flutter::lab::WindTunnelRun r;
        r.seriesId = id;
        r.sequence = ++k;
        r.startedAt = QString("2026-12-18T10:%1:00").arg(k, 2, 10, QChar('0')).toStdString();
        r.endedAt = QString("2026-12-18T10:%1:30").arg(k, 2, 10, QChar('0')).toStdString();
        r.status = flutter::lab::RunStatus::Complete;
        r.velocity = u;
        r.rootAngle = flutter::units::degToRad(deg);
        r.flutterObserved = onset;
        r.simulated = true;
        db::RunRepository(c).insert(r);
    }
    return id;
}
}  // namespace

// View > Overlay series: the demo's two W-0290 series (one specimen and root angle, two
// "days") and two specimens' flutter boundaries (P-0290 and P+1520), each with its prediction.
TEST_F(Screenshot, OverlayOfSeries) {
    QTemporaryDir tmp;
    LabWindow w;
    ASSERT_NO_FATAL_FAILURE(openDemoWindow(w, tmp));
    std::vector<qint64> demo;
    for (const auto& s : db::SeriesRepository(conn()).forSpecimen("W-0290")) demo.push_back(s.id);
    ASSERT_EQ(demo.size(), 2u);
    OverlayChooser* chooser = w.openOverlayChooser();
    ASSERT_NE(chooser, nullptr);
    chooser->setChecked(demo);
    shoot("app_overlay_chooser", {});
    ASSERT_TRUE(chooser->requestOverlay());
    auto* view = qobject_cast<OverlayView*>(w.tabs().currentWidget());
    ASSERT_NE(view, nullptr);
    w.runner().waitForIdle();
    ASSERT_TRUE(view->hasPredictions()) << view->message().toStdString();
    view->plotTabs().setCurrentIndex(2);
    shoot("app_overlay_two_days_ug", {view->plotViews()[2]});
    view->plotTabs().setCurrentIndex(0);
    shoot("app_overlay_two_days_steady_deflection", {view->plotViews()[0]});
    const std::int64_t a = typedOverlaySeries(
        conn(), "P-0290", {{20, 0, false}, {27, 0, true}, {20, 4, false}, {21, 4, true}});
    const std::int64_t b = typedOverlaySeries(
        conn(), "P+1520", {{25, 0, false}, {31, 0, true}, {25, 4, false}, {31, 4, true}});
    w.session().notifyChanged();
    OverlayView* specimens = w.openOverlay({a, b});
    ASSERT_NE(specimens, nullptr);
    w.runner().waitForIdle();
    ASSERT_TRUE(specimens->hasPredictions()) << specimens->message().toStdString();
    specimens->plotTabs().setCurrentIndex(4);
    shoot("app_overlay_two_specimens_boundary", {&specimens->boundaryPlot()});
}
