// The runs grid of a series (ui/views/RunsGrid.h): the copied text is the lab's (units,
// precision, header row), a paste of spreadsheet rows stores all of them in one undo command
// or none with the refusal named, an edit goes through the repository and the undo stack,
// sorting is by number, and the selection API for the plots neither loops nor stays silent.
#include "ui/views/RunsGrid.h"
#include "core/common/Units.h"
#include "core/lab/FieldRules.h"
#include "core/lab/LabVocabulary.h"
#include "db/CalibrationRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "ui/data/DatabaseSession.h"
#include "ui/editors/RunLogForm.h"
#include "ui/plots/PlotView.h"
#include "ui/support/LabFixture.h"
#include "ui/views/RunsGridModel.h"
#include "ui/views/SeriesView.h"

#include <QApplication>
#include <QClipboard>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QTest>
#include <QUndoStack>

using namespace flutter;
using namespace flutter::ui;

namespace {

// The grid's titles in order: what a copy writes first and a paste can read.
const char* kHeader =
    "Run\tStatus\tData\tStarted\tEnded\tVelocity [m/s]\tManometer\tManometer unit\t"
    "Air temperature [°C]\tAir pressure [kPa]\tAir density [kg/m³]\tRoot angle [deg]\t"
    "Output unit\tZero bending before\tZero torsion before\tZero bending after\t"
    "Zero torsion after\tMean bending\tMean torsion\tOscillatory bending\tOscillatory torsion\t"
    "Tip deflection mean [mm]\tTip deflection amplitude [mm]\tTip twist mean [deg]\t"
    "Tip twist amplitude [deg]\tFlutter\tDivergence\tFrequency [Hz]\tBending calibration\t"
    "Torsion calibration\tAbort reason\tNotes";

class RunsGridTest : public test::LabFixture {
protected:
    void SetUp() override {
        LabFixture::SetUp();
        auto& c = conn();
        lab::TestSeries s;
        s.name = "Grid test";
        s.specimenCode = "W-0290";
        s.kind = lab::SeriesKind::ConstantRootAngle;
        seriesId_ = db::SeriesRepository(c).insert(s);
        // Three runs in SI, typed so that their lab-unit text is known by hand.
        const double velocities[] = {12.5, 9.5, 10.0};
        for (int i = 0; i < 3; ++i) {
            lab::WindTunnelRun r;
            r.seriesId = seriesId_;
            r.sequence = i + 1;
            r.startedAt = "2026-12-18T10:0" + std::to_string(i) + ":00Z";
            r.endedAt = "2026-12-18T10:0" + std::to_string(i) + ":30Z";
            r.status = lab::RunStatus::Complete;
            r.velocity = velocities[i];
            r.rootAngle = units::degToRad(2.0);
            r.tipDeflectionMean = 0.0123;  // 12.30 mm
            r.tipTwistMean = units::degToRad(-0.5);
            r.airTemperature = 293.15;  // 20.0 °C
            r.frequency = 8.1;          // 8.10 Hz (two decimals)
            r.notes = i == 0 ? "first" : "";
            ids_.push_back(db::RunRepository(c).insert(r));
        }
        view_ = window().openSeries(seriesId_);
        ASSERT_NE(view_, nullptr);
    }
    db::Connection& conn() { return window().session().database().connection(); }
    RunsGrid& grid() { return view_->runsGrid(); }
    std::size_t stored() { return db::RunRepository(conn()).forSeries(seriesId_).size(); }
    static int column(const QString& header) {
        const auto& cols = runColumns();
        for (int i = 0; i < static_cast<int>(cols.size()); ++i)
            if (cols[i].header == header) return i;
        ADD_FAILURE() << "no column " << header.toStdString();
        return 0;
    }
    std::int64_t seriesId_ = 0;
    std::vector<std::int64_t> ids_;
    SeriesView* view_ = nullptr;
};

TEST_F(RunsGridTest, CopyWritesTheSelectedRowsAsTabSeparatedTextWithAHeaderRow) {
    grid().selectRun(ids_[0]);
    const QString want = QString(kHeader) + "\n" +
                         "1\tcomplete\tmeasured\t2026-12-18T10:00:00Z\t2026-12-18T10:00:30Z\t"
                         "12.50\t\t\t20.0\t\t\t2.00\tmV/V\t\t\t\t\t\t\t\t\t12.30\t\t-0.50\t\tno\t"
                         "no\t8.10\t\t\t\tfirst\n";
    EXPECT_EQ(grid().copySelection().toStdString(), want.toStdString());
    // Ctrl+C in the table puts the same text on the clipboard.
    window().show();
    grid().view().setFocus();
    QTest::keyClick(&grid().view(), Qt::Key_C, Qt::ControlModifier);
    EXPECT_EQ(QApplication::clipboard()->text().toStdString(), want.toStdString());
}

TEST_F(RunsGridTest, PastingThreeRowsStoresThemAndOneUndoRemovesAllThree) {
    const QString rows = "Velocity [m/s]\tRoot angle [deg]\tTip deflection mean [mm]\tNotes\n"
                         "14\t2\t15.5\tpasted a\n"
                         "15,5\t2\t17\tpasted b\n"  // a decimal comma, as some locales copy
                         "17\t2\t19.25\tpasted c\n";
    const int commands = window().undoStack().count();
    // Ctrl+V in the table, from the clipboard as a spreadsheet leaves it.
    QApplication::clipboard()->setText(rows);
    window().show();
    grid().view().setFocus();
    QTest::keyClick(&grid().view(), Qt::Key_V, Qt::ControlModifier);
    EXPECT_TRUE(grid().message().contains("3 run(s) pasted")) << grid().message().toStdString();
    const auto runs = db::RunRepository(conn()).forSeries(seriesId_);
    ASSERT_EQ(runs.size(), 6u);
    EXPECT_EQ(runs[3].sequence, 4);
    EXPECT_DOUBLE_EQ(runs[3].velocity, 14.0);
    EXPECT_DOUBLE_EQ(runs[4].velocity, 15.5);
    EXPECT_NEAR(*runs[5].tipDeflectionMean, 0.01925, 1e-15);  // mm -> m
    EXPECT_NEAR(runs[5].rootAngle, units::degToRad(2.0), 1e-15);
    EXPECT_EQ(runs[5].notes, "pasted c");
    EXPECT_EQ(runs[5].status, lab::RunStatus::Complete);
    EXPECT_FALSE(runs[5].simulated) << "typed rows are measured";
    EXPECT_EQ(grid().model().rowCount(), 6);
    ASSERT_EQ(window().undoStack().count(), commands + 1) << "one command";
    EXPECT_EQ(window().undoStack().undoText(), "paste 3 run(s)");
    window().undoStack().undo();
    EXPECT_EQ(stored(), 3u);
    EXPECT_EQ(grid().model().rowCount(), 3);
    window().undoStack().redo();
    EXPECT_EQ(stored(), 6u);
}

TEST_F(RunsGridTest, PasteWithOneBadRowStoresNothingAndNamesRowColumnValueAndRule) {
    const QString rows = "Velocity [m/s]\tRoot angle [deg]\n"
                         "14\t2\n"
                         "15\t95\n"  // beyond a right angle
                         "16\t2\n";
    const int commands = window().undoStack().count();
    EXPECT_FALSE(grid().paste(rows));
    EXPECT_EQ(stored(), 3u) << "nothing stored";
    EXPECT_EQ(window().undoStack().count(), commands);
    std::string rule;  // the run's own rule for the angle
    try {
        lab::requireAngle("x", units::degToRad(95));
    } catch (const InputError& e) {
        rule = e.rule();
    }
    ASSERT_FALSE(rule.empty());
    const QString m = grid().message();
    EXPECT_TRUE(m.contains("row 2")) << m.toStdString();
    EXPECT_TRUE(m.contains("Root angle [deg]")) << m.toStdString();
    EXPECT_TRUE(m.contains("value 95")) << m.toStdString();
    EXPECT_TRUE(m.contains(QString::fromStdString(rule))) << m.toStdString();
    // A cell that is no number, without a header row (columns in the grid's order).
    EXPECT_FALSE(grid().paste("\tcomplete\tmeasured\t\t\tfast\n"));
    EXPECT_TRUE(grid().message().contains("Velocity [m/s]")) << grid().message().toStdString();
    EXPECT_TRUE(grid().message().contains("value fast")) << grid().message().toStdString();
    EXPECT_EQ(stored(), 3u);
}

TEST_F(RunsGridTest, AnEditGoesThroughTheRepositoryAndIsUndoable) {
    const int velocity = column("Velocity [m/s]");
    grid().view().sortByColumn(0, Qt::AscendingOrder);  // by run number: row 0 is run 1
    ASSERT_TRUE(grid().edit(0, velocity, "13.25")) << grid().message().toStdString();
    EXPECT_DOUBLE_EQ(db::RunRepository(conn()).find(ids_[0])->velocity, 13.25);
    EXPECT_EQ(window().undoStack().undoText(), "edit run 1: Velocity [m/s]");
    window().undoStack().undo();
    EXPECT_DOUBLE_EQ(db::RunRepository(conn()).find(ids_[0])->velocity, 12.5);
    window().undoStack().redo();
    EXPECT_DOUBLE_EQ(db::RunRepository(conn()).find(ids_[0])->velocity, 13.25);
    // Through the model as the table's editor writes it; the tip deflection is typed in mm.
    const QModelIndex cell = grid().proxy().index(0, column("Tip deflection mean [mm]"));
    grid().proxy().setData(cell, "14", Qt::EditRole);
    EXPECT_NEAR(*db::RunRepository(conn()).find(ids_[0])->tipDeflectionMean, 0.014, 1e-15);
    // A refused edit: the run's rule, nothing written, no command.
    const int commands = window().undoStack().count();
    EXPECT_FALSE(grid().edit(0, velocity, "-3"));
    EXPECT_DOUBLE_EQ(db::RunRepository(conn()).find(ids_[0])->velocity, 13.25);
    EXPECT_EQ(window().undoStack().count(), commands);
    EXPECT_TRUE(grid().message().contains("value -3")) << grid().message().toStdString();
    EXPECT_TRUE(grid().message().contains("must not be negative"))
        << grid().message().toStdString();
}

// A running run finished in the grid gets its end time as the run log's Complete gives it (now,
// after its start); an abort still needs its reason; undo takes the run back to running.
TEST_F(RunsGridTest, CompletingARunningRunInTheGridStampsItsEnd) {
    lab::WindTunnelRun r;
    r.seriesId = seriesId_;
    r.sequence = 4;
    r.startedAt = "2026-12-18T10:05:00Z";
    r.status = lab::RunStatus::Running;
    r.velocity = 11.0;
    r.rootAngle = units::degToRad(2.0);
    const auto id = db::RunRepository(conn()).insert(r);
    grid().reload();
    grid().view().sortByColumn(0, Qt::AscendingOrder);  // row 3 is run 4
    const int status = column("Status");
    EXPECT_FALSE(grid().edit(3, status, "aborted"));
    EXPECT_TRUE(grid().message().contains("an aborted run needs a reason"))
        << grid().message().toStdString();
    EXPECT_EQ(db::RunRepository(conn()).find(id)->status, lab::RunStatus::Running);
    const double before = lab::isoTimeToSeconds(lab::nowIso(), "now");
    ASSERT_TRUE(grid().edit(3, status, "complete")) << grid().message().toStdString();
    const auto done = db::RunRepository(conn()).find(id);
    EXPECT_EQ(done->status, lab::RunStatus::Complete);
    ASSERT_FALSE(done->endedAt.empty());
    const double ended = lab::isoTimeToSeconds(done->endedAt, "ended");
    EXPECT_GE(ended, before - 1.0);
    EXPECT_LE(ended, lab::isoTimeToSeconds(lab::nowIso(), "now") + 1.0);
    window().undoStack().undo();
    EXPECT_EQ(db::RunRepository(conn()).find(id)->status, lab::RunStatus::Running);
    EXPECT_TRUE(db::RunRepository(conn()).find(id)->endedAt.empty());
}

TEST_F(RunsGridTest, SortsByVelocityAsNumbers) {
    const int velocity = column("Velocity [m/s]");
    grid().view().sortByColumn(velocity, Qt::AscendingOrder);
    QStringList shown;
    for (int r = 0; r < grid().proxy().rowCount(); ++r)
        shown << grid().proxy().index(r, velocity).data().toString();
    // As numbers; as text "10.00" would come before "9.50".
    EXPECT_EQ(shown, (QStringList{"9.50", "10.00", "12.50"}));
    grid().view().sortByColumn(velocity, Qt::DescendingOrder);
    EXPECT_EQ(grid().proxy().index(0, velocity).data().toString(), "12.50");
}

TEST_F(RunsGridTest, SelectionApiEmitsOnUserSelectionAndNotFromSelectRun) {
    QSignalSpy spy(&grid(), &RunsGrid::runsSelected);
    grid().selectRun(ids_[2]);
    EXPECT_EQ(spy.count(), 0) << "selectRun does not echo";
    EXPECT_EQ(grid().selectedRunIds(), QVector<qint64>{ids_[2]});
    // A user's click on another row tells the plots which run.
    grid().view().sortByColumn(0, Qt::AscendingOrder);
    window().show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window()));
    QTableView& v = grid().view();
    const QRect cell = v.visualRect(grid().proxy().index(1, 1));
    QTest::mouseClick(v.viewport(), Qt::LeftButton, {}, cell.center());
    ASSERT_EQ(spy.count(), 1);
    EXPECT_EQ(spy.takeFirst().at(0).value<QVector<qint64>>(), QVector<qint64>{ids_[1]});
}

// Bridge readings pasted give the tip values the run form gives for the same readings: the
// specimen's current calibrations, one rule for both ways in.
TEST_F(RunsGridTest, PastedBridgeReadingsAreConvertedAsTheRunFormConvertsThem) {
    ASSERT_TRUE(db::CalibrationRepository(conn()).current("W-0290", lab::GaugeChannel::Bending))
        << "the demo's W-0290 must have a bending calibration for this test";
    RunLogForm& form = view_->runForm();
    form.setValue("velocity", "20");
    form.setValue("rootAngle", "2");
    form.setValue("meanBending", "0.4");
    form.setValue("oscBending", "0.05");
    ASSERT_TRUE(form.saveRunning()) << form.generalError().toStdString();
    const auto typed = *db::RunRepository(conn()).find(form.currentRunId());
    ASSERT_TRUE(typed.tipDeflectionMean && typed.tipDeflectionAmplitude);
    ASSERT_TRUE(grid().paste("Velocity [m/s]\tRoot angle [deg]\tMean bending\tOscillatory bending\n"
                             "20\t2\t0.4\t0.05\n"))
        << grid().message().toStdString();
    const auto pasted = db::RunRepository(conn()).forSeries(seriesId_).back();
    ASSERT_TRUE(pasted.tipDeflectionMean && pasted.tipDeflectionAmplitude);
    EXPECT_DOUBLE_EQ(*pasted.tipDeflectionMean, *typed.tipDeflectionMean);
    EXPECT_DOUBLE_EQ(*pasted.tipDeflectionAmplitude, *typed.tipDeflectionAmplitude);
    EXPECT_EQ(pasted.bendingCalibrationId, typed.bendingCalibrationId);
    EXPECT_NE(pasted.bendingCalibrationId, 0);
}

}  // namespace

// The grid and the plots share one selection: a row clicked in the grid rings its run in every
// plot of the series; a run clicked in a plot selects its row and is ringed in every plot.
TEST_F(RunsGridTest, GridSelectionHighlightsEveryPlotAndAPlottedRunSelectsItsRow) {
    window().show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window()));
    grid().view().sortByColumn(0, Qt::AscendingOrder);
    QTableView& v = grid().view();
    QTest::mouseClick(v.viewport(), Qt::LeftButton, {},
                      v.visualRect(grid().proxy().index(0, 1)).center());
    for (PlotView* p : view_->plotViews())
        EXPECT_EQ(p->highlightedRuns(), QVector<qint64>{ids_[0]});
    emit view_->steadyPlot().runClicked(ids_[2]);
    EXPECT_EQ(grid().selectedRunIds(), QVector<qint64>{ids_[2]});
    for (PlotView* p : view_->plotViews())
        EXPECT_EQ(p->highlightedRuns(), QVector<qint64>{ids_[2]});
}

// Column widths (docs/ui/application.md, Runs grid): every title is whole; the timestamps are
// whole even when the grid was first sized while its only run was running (no end yet); long
// notes stop at a cap, elided, with the whole text in the cell's tooltip; a column the user
// resized keeps the user's width over reloads. Widths are checked against the text's own
// advance in the grid's font, not against the grid's sizing code.
TEST_F(RunsGridTest, ColumnsShowEveryTitleWholeTimestampsAndElideLongNotes) {
    lab::TestSeries s;
    s.name = "Grid widths";
    s.specimenCode = "W-0290";
    s.kind = lab::SeriesKind::ConstantRootAngle;
    const auto sid = db::SeriesRepository(conn()).insert(s);
    lab::WindTunnelRun r;
    r.seriesId = sid;
    r.sequence = 1;
    r.startedAt = "2026-12-18T15:59:43.997Z";
    r.status = lab::RunStatus::Running;
    r.velocity = 15.0;
    r.rootAngle = units::degToRad(2.0);
    r.id = db::RunRepository(conn()).insert(r);
    SeriesView* v = window().openSeries(sid);
    ASSERT_NE(v, nullptr);
    RunsGrid& g = v->runsGrid();
    r.status = lab::RunStatus::Complete;
    r.endedAt = "2026-12-18T15:59:44.045Z";
    r.notes = "gusty: the tunnel door was opened at 15:59 and the flow settled again after "
              "about ten seconds";
    db::RunRepository(conn()).update(r);
    g.reload();
    QTableView& t = g.view();
    const QFontMetrics fm = t.fontMetrics();
    const auto& cols = runColumns();
    for (int c = 0; c < static_cast<int>(cols.size()); ++c)
        EXPECT_GT(t.columnWidth(c), fm.horizontalAdvance(cols[size_t(c)].header))
            << cols[size_t(c)].header.toStdString();
    const int ended = column("Ended"), notes = column("Notes");
    EXPECT_GT(t.columnWidth(ended), fm.horizontalAdvance(QString::fromStdString(r.endedAt)));
    EXPECT_GT(t.columnWidth(column("Started")),
              fm.horizontalAdvance(QString::fromStdString(r.startedAt)));
    const QModelIndex cell = g.proxy().index(0, notes);
    EXPECT_LT(t.columnWidth(notes), fm.horizontalAdvance(QString::fromStdString(r.notes)));
    EXPECT_EQ(cell.data(Qt::ToolTipRole).toString().toStdString(), r.notes);
    EXPECT_FALSE(g.proxy().index(0, ended).data(Qt::ToolTipRole).isValid());  // not free text
    const int velocity = column("Velocity [m/s]");
    t.horizontalHeader()->resizeSection(velocity, 300);  // as the user drags it
    g.reload();
    EXPECT_EQ(t.columnWidth(velocity), 300);
}
