// The desktop application driven as a user would: the demo database opens
// on first start, a specimen and a series are created in the editors, three runs are logged,
// the series plot gains curves, undo and redo take them away and back (and the database
// agrees), and every editor rejects an invalid value with a message and writes nothing.
#include "core/io/TimeHistoryCsv.h"
#include "db/GaugeRepository.h"
#include "db/MaterialRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"
#include "db/VibrationRepository.h"
#include "ui/analysis/AnalysisRunner.h"
#include "ui/data/DatabaseSession.h"
#include "ui/editors/Editors.h"
#include "ui/editors/RunLogForm.h"
#include "ui/plots/PlotBuilder.h"
#include "ui/plots/PlotExporter.h"
#include "ui/plots/PlotView.h"
#include "ui/support/LabFixture.h"
#include "ui/views/ModelOptionsPanel.h"
#include "ui/views/SeriesView.h"

#include "core/common/Units.h"

#include <QAction>
#include <QCheckBox>
#include <QFile>
#include <QTabWidget>
#include <QTreeView>
#include <QUndoStack>
#include <cmath>
#include <qwt_plot.h>

using namespace flutter;
using namespace flutter::ui;
using flutter::ui::test::fill;

namespace {

class Lab : public test::LabFixture {
protected:
    db::Connection& conn() { return window().session().database().connection(); }

    // A specimen and a constant-velocity series on it, made through the editors.
    std::int64_t makeSpecimenAndSeries() {
        auto* sp = window().openEditor(EditorKind::Specimen);
        EXPECT_NE(sp, nullptr);
        fill(*sp, "code", "T-0290");
        fill(*sp, "layup", "[0_2/90]s");
        fill(*sp, "freeLength", "305");
        fill(*sp, "chord", "76");
        EXPECT_TRUE(sp->save()) << sp->generalError().toStdString();
        auto* se = window().openEditor(EditorKind::TestSeries, "T-0290");
        EXPECT_NE(se, nullptr);
        fill(*se, "name", "T-0290 constant U");
        EXPECT_TRUE(se->save()) << se->generalError().toStdString();
        const auto s = db::SeriesRepository(conn()).find("T-0290 constant U");
        EXPECT_TRUE(s.has_value());
        return s ? s->id : 0;
    }
};

}  // namespace

TEST_F(Lab, OpensTheDemoDatabaseOnFirstStart) {
    EXPECT_TRUE(window().session().isOpen());
    const QModelIndex specimens = window().projectModel().index(1, 0);
    EXPECT_EQ(specimens.data().toString(), "Specimens (10)");
    EXPECT_TRUE(window().saveCopyAction()->isEnabled());
    // The assumed fairing material is flagged in the tree.
    const auto hits = window().projectModel().match(window().projectModel().index(0, 0),
                                                    Qt::DisplayRole, "Styrofoam HD-300 [assumed]",
                                                    1, Qt::MatchExactly | Qt::MatchRecursive);
    EXPECT_EQ(hits.size(), 1);
}

TEST_F(Lab, CreateSpecimenLogThreeRunsUndoRedo) {
    const std::int64_t seriesId = makeSpecimenAndSeries();
    ASSERT_GT(seriesId, 0);
    EXPECT_TRUE(window().projectModel().find(NodeKind::TestSeries, seriesId).isValid());
    SeriesView* view = window().openSeries(seriesId);
    ASSERT_NE(view, nullptr);
    // Steady lines and U-g only (the boundary continuation is the slow part).
    view->optionsPanel().findChild<QCheckBox*>("flutterBoundary")->setChecked(false);
    window().runner().waitForIdle();
    ASSERT_TRUE(view->hasPrediction());
    const int before = curveCount(view->steadyPlot().plot());

    RunLogForm& form = view->runForm();
    std::vector<int> counts;
    const char* angles[] = {"2", "4", "6"};
    const char* deflections[] = {"1.5", "3.1", "4.4"};
    for (int i = 0; i < 3; ++i) {
        fill(form, "velocity", "15");
        fill(form, "rootAngle", angles[i]);
        fill(form, "tipDeflection", deflections[i]);
        fill(form, "tipTwist", "0.4");
        ASSERT_TRUE(form.saveRunning()) << form.generalError().toStdString();
        ASSERT_TRUE(form.complete()) << form.generalError().toStdString();
        window().runner().waitForIdle();
        counts.push_back(curveCount(view->steadyPlot().plot()));
    }
    EXPECT_GT(counts[0], before);  // the measured set appears with the first run
    EXPECT_EQ(view->steadyPlot().spec().experiments.size(), 1u);
    EXPECT_EQ(view->steadyPlot().spec().experiments[0].points.size(), 3u);
    auto runs = db::RunRepository(conn()).forSeries(seriesId);
    ASSERT_EQ(runs.size(), 3u);
    for (const auto& r : runs) EXPECT_EQ(r.status, lab::RunStatus::Complete);
    EXPECT_NEAR(*runs[1].tipDeflectionMean, 3.1e-3, 1e-12);  // mm -> m
    EXPECT_NEAR(runs[2].rootAngle, units::degToRad(6.0), 1e-12);

    // Undo the completion of run 3, then its logging: the run leaves the plot and the tree.
    QUndoStack& undo = window().undoStack();
    undo.undo();
    EXPECT_EQ(db::RunRepository(conn()).find(runs[2].id)->status, lab::RunStatus::Running);
    undo.undo();
    window().runner().waitForIdle();
    EXPECT_EQ(view->steadyPlot().spec().experiments[0].points.size(), 2u);
    EXPECT_FALSE(window().projectModel().find(NodeKind::Run, runs[2].id).isValid());
    EXPECT_FALSE(db::RunRepository(conn()).find(runs[2].id).has_value()) << "undo removes the run";
    // Undo all three runs: the measured curve goes, the count drops back.
    for (int i = 0; i < 4; ++i) undo.undo();
    window().runner().waitForIdle();
    EXPECT_EQ(curveCount(view->steadyPlot().plot()), before);
    // Redo everything: back to three complete runs.
    for (int i = 0; i < 6; ++i) undo.redo();
    window().runner().waitForIdle();
    EXPECT_EQ(curveCount(view->steadyPlot().plot()), counts[2]);
    EXPECT_EQ(view->steadyPlot().spec().experiments[0].points.size(), 3u);
    EXPECT_EQ(db::RunRepository(conn()).find(runs[2].id)->status, lab::RunStatus::Complete);
    EXPECT_TRUE(window().projectModel().find(NodeKind::Run, runs[2].id).isValid());
    // The same inputs again come from the cache.
    const int hits = window().runner().cacheHits();
    view->requestPrediction();
    EXPECT_EQ(window().runner().cacheHits(), hits + 1);
}

TEST_F(Lab, ManometerReadingGivesTheVelocity) {
    const std::int64_t seriesId = makeSpecimenAndSeries();
    SeriesView* view = window().openSeries(seriesId);
    ASSERT_NE(view, nullptr);
    RunLogForm& form = view->runForm();
    fill(form, "manometer", "1.0");  // 1 in of alcohol (SG 0.8) at 20 °C, 101.325 kPa
    fill(form, "rootAngle", "3");
    ASSERT_TRUE(form.saveRunning()) << form.generalError().toStdString();
    const auto r = db::RunRepository(conn()).find(form.currentRunId());
    ASSERT_TRUE(r.has_value());
    // Independent: q = 0.8·1000·9.80665·0.0254 Pa, rho = 101325/(287.05·293.15), U = sqrt(2q/rho).
    const double qd = 0.8 * 1000 * 9.80665 * 0.0254, rho = 101325.0 / (287.05 * 293.15);
    EXPECT_NEAR(r->velocity, std::sqrt(2 * qd / rho), 1e-9);
    EXPECT_EQ(r->status, lab::RunStatus::Running);
    ASSERT_TRUE(form.abort("gust"));
    EXPECT_EQ(db::RunRepository(conn()).find(form.currentRunId())->status, lab::RunStatus::Aborted);
    window().runner().waitForIdle();
}

TEST_F(Lab, EveryEditorRejectsAnInvalidValueAndWritesNothing) {
    auto& c = conn();
    const auto materials = db::MaterialRepository(c).library();
    const std::size_t nMaterials = materials.plies.size() + materials.isotropic.size();
    const std::size_t nSpecimens = db::SpecimenRepository(c).all().size();

    auto* m = window().openEditor(EditorKind::Material);
    fill(*m, "name", "bad ply");
    for (auto [k, v] : {std::pair{"E_L", "140"},
                        {"E_T", "-10"},
                        {"nu_LT", "0.3"},
                        {"G_LT", "6"},
                        {"plyThickness", "0.13"},
                        {"density", "1600"}})
        fill(*m, k, v);
    EXPECT_FALSE(m->save());
    EXPECT_FALSE(m->errorText("E_T").isEmpty());

    auto* s = window().openEditor(EditorKind::Specimen);
    fill(*s, "code", "BAD-1");
    fill(*s, "freeLength", "-305");
    EXPECT_FALSE(s->save());
    EXPECT_FALSE(s->errorText("freeLength").isEmpty()) << s->generalError().toStdString();
    fill(*s, "freeLength", "abc");
    EXPECT_FALSE(s->save());
    EXPECT_TRUE(s->errorText("freeLength").contains("must be a number"));

    const std::string code = "P-0290";
    auto* g = window().openEditor(EditorKind::StrainGauge, code);
    fill(*g, "serial", "G1");
    fill(*g, "gaugeFactor", "0");
    EXPECT_FALSE(g->save());
    EXPECT_FALSE(g->errorText("gaugeFactor").isEmpty()) << g->generalError().toStdString();

    auto* st = window().openEditor(EditorKind::StaticTest, code);
    fill(*st, "points", "100, 0.1, 0.01\nfifty, 0.2, 0.02");
    EXPECT_FALSE(st->save());
    EXPECT_FALSE(st->errorText("points").isEmpty());
    fill(*st, "points", "100, 0.1, 0.01");
    fill(*st, "date", "last Tuesday");
    EXPECT_FALSE(st->save());
    EXPECT_FALSE(st->errorText("date").isEmpty()) << st->generalError().toStdString();

    auto* v = window().openEditor(EditorKind::VibrationTest, code);
    fill(*v, "modes", "1B, -8");
    EXPECT_FALSE(v->save());
    EXPECT_FALSE(v->errorText("modes").isEmpty()) << v->generalError().toStdString();

    auto* se = window().openEditor(EditorKind::TestSeries, code);
    fill(*se, "name", "");
    EXPECT_FALSE(se->save());
    EXPECT_FALSE(se->errorText("name").isEmpty()) << se->generalError().toStdString();

    // Nothing was written.
    const auto after = db::MaterialRepository(c).library();
    EXPECT_EQ(after.plies.size() + after.isotropic.size(), nMaterials);
    EXPECT_EQ(db::SpecimenRepository(c).all().size(), nSpecimens);
    EXPECT_TRUE(db::GaugeRepository(c).forSpecimen(code).empty());
    EXPECT_TRUE(db::StaticTestRepository(c).forSpecimen(code).empty());
    EXPECT_TRUE(db::VibrationRepository(c).forSpecimen(code).empty());
    EXPECT_TRUE(db::SeriesRepository(c).forSpecimen(code).empty());
    EXPECT_EQ(window().undoStack().count(), 0);
}

TEST_F(Lab, RunFormRejectsAnInvalidValueAndWritesNothing) {
    const std::int64_t seriesId = makeSpecimenAndSeries();
    SeriesView* view = window().openSeries(seriesId);
    RunLogForm& form = view->runForm();
    fill(form, "manometer", "-2");
    fill(form, "rootAngle", "3");
    EXPECT_FALSE(form.saveRunning());
    EXPECT_FALSE(form.errorText("manometer").isEmpty()) << form.generalError().toStdString();
    fill(form, "manometer", "");
    fill(form, "velocity", "-5");
    EXPECT_FALSE(form.saveRunning());
    EXPECT_FALSE(form.errorText("velocity").isEmpty()) << form.generalError().toStdString();
    fill(form, "velocity", "12");
    fill(form, "rootAngle", "");
    EXPECT_FALSE(form.saveRunning());
    EXPECT_FALSE(form.errorText("rootAngle").isEmpty());
    EXPECT_TRUE(db::RunRepository(conn()).forSeries(seriesId).empty());
    window().runner().waitForIdle();
}

TEST_F(Lab, EntityViewsShowExperimentAndTheory) {
    const std::string code = "P-0290";
    auto* st = window().openEditor(EditorKind::StaticTest, code);
    fill(*st, "points", "0, 0, 0, 0, 0\n50, 0.1, 0.01, 1.2, 0.1\n100, 0.2, 0.02, 2.4, 0.2");
    ASSERT_TRUE(st->save()) << st->generalError().toStdString();
    const auto tests = db::StaticTestRepository(conn()).forSpecimen(code);
    ASSERT_EQ(tests.size(), 1u);
    auto* plot = qobject_cast<PlotView*>(window().openEntity(NodeKind::StaticTest, tests[0].id));
    ASSERT_NE(plot, nullptr);
    window().runner().waitForIdle();  // the model curves come from the runner
    EXPECT_EQ(plot->spec().experiments.size(), 1u);
    EXPECT_GE(plot->spec().predictions.size(), 1u);  // linear (no K22^C: badge instead of cubic)
    EXPECT_TRUE(plot->spec().badges.join(" ").contains("K22^C"));

    auto* vib = window().openEditor(EditorKind::VibrationTest, code);
    fill(*vib, "modes", "1B, 7.9\n2B, 50\n1T, 60");
    ASSERT_TRUE(vib->save()) << vib->generalError().toStdString();
    const auto vts = db::VibrationRepository(conn()).forSpecimen(code);
    ASSERT_EQ(vts.size(), 1u);
    QWidget* w = window().openEntity(NodeKind::VibrationTest, vts[0].id);
    ASSERT_NE(w, nullptr);
    window().runner().waitForIdle();
    ASSERT_NE(window().currentPlot(), nullptr);
    EXPECT_FALSE(window().currentPlot()->spec().predictions.empty());
    // Undo of the vibration test removes it from the tree; the database keeps the row.
    const QModelIndex node = window().projectModel().find(NodeKind::VibrationTest, vts[0].id);
    EXPECT_TRUE(node.isValid());
    window().undoStack().undo();
    EXPECT_FALSE(window().projectModel().find(NodeKind::VibrationTest, vts[0].id).isValid());

    if (!window().projectModel().find(NodeKind::AirfoilFrame, 1).isValid())
        GTEST_SKIP() << "no frames in the demo";
    auto* frame = qobject_cast<PlotView*>(window().openEntity(NodeKind::AirfoilFrame, 1));
    ASSERT_NE(frame, nullptr);
    window().runner().waitForIdle();
    EXPECT_FALSE(frame->spec().experiments.empty());
    EXPECT_FALSE(frame->spec().predictions.empty());
}

TEST_F(Lab, SeriesPlotExportsAreTheReportDrawingAndLogAxesToggle) {
    const std::int64_t seriesId = makeSpecimenAndSeries();
    SeriesView* view = window().openSeries(seriesId);
    ASSERT_NE(view, nullptr);
    view->optionsPanel().findChild<QCheckBox*>("flutterBoundary")->setChecked(false);
    window().runner().waitForIdle();
    view->plotTabs().setCurrentIndex(3);  // U-f
    ASSERT_EQ(window().currentPlot(), view->plotViews()[3]);
    const QString svg = dir_.filePath("uf.svg");
    QString error;
    ASSERT_TRUE(window().exportCurrentPlot(svg, &error)) << error.toStdString();
    QFile f(svg);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    // The report path renders the spec with PlotBuilder afresh: the same bytes.
    EXPECT_EQ(f.readAll(),
              renderPlot(*PlotBuilder::build(view->plotViews()[3]->spec()), PlotFormat::Svg));
    EXPECT_FALSE(window().currentPlot()->spec().y.logarithmic);
    window().toggleLogAxis(false);
    EXPECT_TRUE(window().currentPlot()->spec().y.logarithmic);
}

TEST_F(Lab, AttachedTimeHistoryIsReducedOnTheSpotAndSimulatedRunsAreFlagged) {
    const std::int64_t seriesId = makeSpecimenAndSeries();
    SeriesView* view = window().openSeries(seriesId);
    ASSERT_NE(view, nullptr);
    view->optionsPanel().findChild<QCheckBox*>("flutterBoundary")->setChecked(false);
    // A simulated record: bending 0.2 + 0.05 sin(2π 9 t), torsion 0.01 sin(2π 9 t + 0.5), 2 kHz, 4
    // s.
    signal::TimeHistory h;
    h.sampleRateHz = 2000;
    h.simulated = true;
    h.channels = {{"bending", "mV/V", {}}, {"torsion", "mV/V", {}}};
    for (int i = 0; i < 8000; ++i) {
        const double t = i / h.sampleRateHz, w = units::hzToRadPerS(9.0);
        h.channels[0].samples.push_back(0.2 + 0.05 * std::sin(w * t));
        h.channels[1].samples.push_back(0.01 * std::sin(w * t + 0.5));
    }
    const QString csv = dir_.filePath("run.csv");
    {
        QFile f(csv);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(QByteArray::fromStdString(signal::formatTimeHistoryCsv(h)));
    }
    RunLogForm& form = view->runForm();
    fill(form, "velocity", "18");
    fill(form, "rootAngle", "5");
    fill(form, "tipDeflection", "3");
    fill(form, "timeHistory", csv);
    fill(form, "flutter", "1");
    ASSERT_TRUE(form.saveRunning()) << form.generalError().toStdString();
    const auto r = db::RunRepository(conn()).find(form.currentRunId());
    ASSERT_TRUE(r.has_value());
    // An integer number of cycles of a noiseless sine: the fit recovers it to rounding level.
    EXPECT_NEAR(*r->meanBending, 0.2, 1e-6);
    EXPECT_NEAR(*r->oscBending, 0.05, 1e-6);
    EXPECT_NEAR(*r->oscTorsion, 0.01, 1e-6);
    ASSERT_TRUE(r->frequency.has_value());
    EXPECT_NEAR(*r->frequency, 9.0, 1e-6);
    EXPECT_TRUE(r->simulated);
    // Flagged in the tree and on the plot.
    EXPECT_TRUE(window()
                    .projectModel()
                    .find(NodeKind::Run, r->id)
                    .data()
                    .toString()
                    .endsWith("[simulated]"));
    EXPECT_TRUE(view->steadyPlot().spec().hasSimulatedPoints());
    EXPECT_TRUE(view->steadyPlot().spec().effectiveBadges().join(" ").contains("simulated"));
    window().runner().waitForIdle();
}

TEST_F(Lab, OpeningAnotherDatabaseClosesTheViewsOfThePreviousOne) {
    const std::int64_t seriesId = makeSpecimenAndSeries();
    ASSERT_NE(window().openSeries(seriesId), nullptr);
    window().runner().cancel();
    window().runner().waitForIdle();
    EXPECT_GT(window().tabs().count(), 0);
    EXPECT_GT(window().undoStack().count(), 0);
    QString error;
    ASSERT_TRUE(window().openDatabase(dir_.filePath("fresh.flab"), true, &error))
        << error.toStdString();
    EXPECT_EQ(window().tabs().count(), 0);
    EXPECT_EQ(window().undoStack().count(), 0);
    EXPECT_EQ(window().projectModel().index(1, 0).data().toString(), "Specimens (0)");
    EXPECT_TRUE(window().recentDatabases().contains(dir_.filePath("fresh.flab")));
    // A file that is not a database is refused, the open one stays, no dialog.
    QFile junk(dir_.filePath("junk.flab"));
    ASSERT_TRUE(junk.open(QIODevice::WriteOnly));
    junk.write("not a database at all, just text");
    junk.close();
    EXPECT_FALSE(window().openDatabase(junk.fileName(), false, &error));
    EXPECT_FALSE(error.isEmpty());
    EXPECT_EQ(window().session().path(), dir_.filePath("fresh.flab"));
}
