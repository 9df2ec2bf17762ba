// The project tree keeps what the user made of it — open nodes, the selected node, the scroll
// position — across saves, undo, redo and background reloads (ui/project/TreeState.h: nodes
// keyed by kind and id, never by row), and messages go when they stop being true: the status
// bar's after undo, an editor's "Saved" and "already exists" once the save is undone.
#include "core/common/Units.h"
#include "db/CalibrationRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"
#include "db/TimeHistoryRepository.h"
#include "ui/data/DatabaseSession.h"
#include "ui/editors/Editors.h"
#include "ui/editors/RunLogForm.h"
#include "ui/project/TreeState.h"
#include "ui/support/LabFixture.h"
#include "ui/views/SeriesView.h"

#include <QScrollBar>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTest>
#include <QTreeView>
#include <QUndoStack>

using namespace flutter;
using namespace flutter::ui;
using flutter::ui::test::fill;

namespace {

class LabTreeState : public test::LabFixture {
protected:
    void SetUp() override {
        LabFixture::SetUp();
        window().resize(1280, 800);
        window().show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&window()));
    }
    db::Connection& conn() { return window().session().database().connection(); }
    QTreeView& tree() { return window().projectTree(); }
    // The W-0290 series with the most runs: its open node overfills the tree's height.
    lab::TestSeries longestSeries() {
        lab::TestSeries best;
        std::size_t most = 0;
        for (const auto& s : db::SeriesRepository(conn()).forSpecimen("W-0290"))
            if (const auto n = db::RunRepository(conn()).forSeries(s.id).size(); n > most)
                best = s, most = n;
        return best;
    }
    // Opens the series and the specimen above it, closes Materials, selects a run in the
    // middle of the series and scrolls half way: a state no default layout gives.
    TreeState arrange(const lab::TestSeries& series, qint64 runId) {
        auto& m = window().projectModel();
        const QModelIndex s = m.find(NodeKind::TestSeries, series.id);
        EXPECT_TRUE(s.isValid());
        for (QModelIndex i = s; i.isValid(); i = i.parent()) tree().expand(i);
        tree().collapse(m.index(0, 0));  // Materials
        tree().setCurrentIndex(m.find(NodeKind::Run, runId));
        QCoreApplication::processEvents();
        QScrollBar* bar = tree().verticalScrollBar();
        EXPECT_GT(bar->maximum(), 4) << "the tree must scroll for this test";
        bar->setValue(bar->maximum() / 2);
        return captureTreeState(tree());
    }
    void expectState(const TreeState& want, const char* after) {
        SCOPED_TRACE(after);
        QCoreApplication::processEvents();
        const TreeState now = captureTreeState(tree());
        EXPECT_EQ(now.expanded, want.expanded);
        EXPECT_EQ(now.currentPath, want.currentPath);
        EXPECT_EQ(now.verticalScroll, want.verticalScroll);
        EXPECT_FALSE(tree().isExpanded(window().projectModel().index(0, 0))) << "Materials";
    }
};

TEST_F(LabTreeState, ExpansionSelectionAndScrollSurviveSaveUndoRedoAndReload) {
    const auto series = longestSeries();
    const auto runs = db::RunRepository(conn()).forSeries(series.id);
    ASSERT_GE(runs.size(), 6u);
    const qint64 runId = runs[runs.size() / 2].id;
    const TreeState want = arrange(series, runId);
    ASSERT_EQ(want.currentPath.value(0),
              treeNodeKey(window().projectModel().find(NodeKind::Run, runId)));
    // A save (an edit of another specimen) refills the tree.
    auto* sp =
        window().editEntity(NodeKind::Specimen, db::SpecimenRepository(conn()).idOf("P-0290"));
    ASSERT_NE(sp, nullptr);
    fill(*sp, "chord", "80");
    ASSERT_TRUE(sp->save()) << sp->generalError().toStdString();
    expectState(want, "save");
    window().undoStack().undo();
    expectState(want, "undo");
    window().undoStack().redo();
    expectState(want, "redo");
    window().session().notifyChanged();  // what a background write makes the window do
    expectState(want, "reload");
}

// Rows added above a node do not move the state: keyed by kind and id, a new specimen
// "A-0001" (specimens are listed by code, so it comes first) keeps the same run selected and
// the same nodes open (by row, W-0290's place would go to the specimen before it).
TEST_F(LabTreeState, AddedRowsDoNotMoveTheSelectionAndAnUndoneNodeSelectsItsParent) {
    const auto series = longestSeries();
    const auto runs = db::RunRepository(conn()).forSeries(series.id);
    ASSERT_GT(runs.size(), 2u);
    const TreeState want = arrange(series, runs[1].id);
    const QModelIndex w = window().projectModel().find(
        NodeKind::Specimen, db::SpecimenRepository(conn()).idOf("W-0290"));
    const int rowBefore = w.row();
    auto* e = window().openEditor(EditorKind::Specimen);
    ASSERT_NE(e, nullptr);
    fill(*e, "code", "A-0001");
    ASSERT_TRUE(e->save()) << e->generalError().toStdString();
    const QModelIndex again = window().projectModel().find(
        NodeKind::Specimen, db::SpecimenRepository(conn()).idOf("W-0290"));
    ASSERT_EQ(again.row(), rowBefore + 1) << "the new specimen is above W-0290";
    QCoreApplication::processEvents();
    const TreeState now = captureTreeState(tree());
    EXPECT_EQ(now.expanded, want.expanded);
    EXPECT_EQ(now.currentPath, want.currentPath);
    SeriesView* view = window().openSeries(series.id);
    ASSERT_NE(view, nullptr);
    auto& f = view->runForm();
    f.setValue("velocity", "21");
    f.setValue("rootAngle", "2");
    f.setValue("tipDeflection", "12");
    f.setValue("tipTwist", "0.5");
    ASSERT_TRUE(f.saveRunning()) << f.generalError().toStdString();
    EXPECT_EQ(ProjectTreeModel::kind(tree().currentIndex()), NodeKind::Run);
    EXPECT_EQ(ProjectTreeModel::id(tree().currentIndex()), runs[1].id);
    // The new run selected, then its creation undone: its series is selected.
    tree().setCurrentIndex(window().projectModel().find(NodeKind::Run, f.currentRunId()));
    window().undoStack().undo();
    EXPECT_EQ(ProjectTreeModel::kind(tree().currentIndex()), NodeKind::TestSeries);
    EXPECT_EQ(ProjectTreeModel::id(tree().currentIndex()), series.id);
    EXPECT_TRUE(tree().isExpanded(tree().currentIndex()));
}

// "Saved: specimen T-1" and, in a second editor, "already exists" are no longer true once the
// creation is undone; a status message about the database as it was goes too, while the
// reason an undo failed stays.
TEST_F(LabTreeState, MessagesGoWhenUndoMakesThemUntrue) {
    auto* e = window().openEditor(EditorKind::Specimen);
    ASSERT_NE(e, nullptr);
    fill(*e, "code", "T-1");
    ASSERT_TRUE(e->save()) << e->generalError().toStdString();
    EXPECT_TRUE(e->generalError().contains("Saved")) << e->generalError().toStdString();
    EXPECT_FALSE(e->save()) << "a second T-1";
    const QString refusal = e->errorText("code") + " " + e->generalError();
    EXPECT_TRUE(refusal.contains("already exists")) << refusal.toStdString();
    window().statusBar()->showMessage("Prediction ready");
    window().undoStack().undo();  // T-1 is gone
    ASSERT_FALSE(db::SpecimenRepository(conn()).find("T-1"));
    EXPECT_TRUE(e->errorText("code").isEmpty()) << e->errorText("code").toStdString();
    EXPECT_TRUE(e->generalError().isEmpty()) << e->generalError().toStdString();
    EXPECT_TRUE(window().statusBar()->currentMessage().isEmpty())
        << window().statusBar()->currentMessage().toStdString();
    // Now it saves again, and "Saved" stands until that save is undone.
    ASSERT_TRUE(e->save()) << e->generalError().toStdString();
    EXPECT_TRUE(e->generalError().contains("Saved"));
    window().undoStack().undo();
    EXPECT_TRUE(e->generalError().isEmpty()) << e->generalError().toStdString();
    // The reason an undo failed is what the user must read after it: it stays. A static
    // test created, then a calibration fitted on it outside the stack: db/ refuses the undo.
    auto* st = window().openEditor(EditorKind::StaticTest, "P-0290");
    ASSERT_NE(st, nullptr);
    fill(*st, "label", "refused undo");
    fill(*st, "points", "0, 0, 0, 0, 0\n100, 0.1, 0.01, 1.2, 0.1");
    ASSERT_TRUE(st->save()) << st->generalError().toStdString();
    lab::Calibration cal;
    cal.specimenCode = "P-0290";
    cal.channel = lab::GaugeChannel::Bending;
    cal.staticTestId = db::StaticTestRepository(conn()).forSpecimen("P-0290").back().id;
    cal.slope = 0.01;
    cal.points = {{0, 0}, {1, 0.01}, {2, 0.02}};
    cal.n = 3;
    cal.rSquared = 1;
    cal.date = "2026-01-01";
    ASSERT_NO_THROW(db::CalibrationRepository(conn()).insert(cal));
    window().undoStack().undo();
    const QString said = window().statusBar()->currentMessage();
    EXPECT_TRUE(said.startsWith("Cannot undo")) << said.toStdString();
}

// The editor of a stored specimen after its edit is undone shows the stored chord again, and
// a second edit builds over what is stored: its undo goes back to that, not to the first edit.
TEST_F(LabTreeState, AnEditorOfAStoredEntityShowsWhatUndoWroteBack) {
    auto& c = conn();
    const double chord = db::SpecimenRepository(c).find("P-0290")->chord;
    auto* sp = window().editEntity(NodeKind::Specimen, db::SpecimenRepository(c).idOf("P-0290"));
    ASSERT_NE(sp, nullptr);
    fill(*sp, "chord", "80");
    ASSERT_TRUE(sp->save()) << sp->generalError().toStdString();
    window().undoStack().undo();
    EXPECT_NEAR(sp->number("chord"), units::mToMm(chord), 1e-9) << "the stored chord";
    fill(*sp, "notes", "second edit");
    ASSERT_TRUE(sp->save()) << sp->generalError().toStdString();
    EXPECT_DOUBLE_EQ(db::SpecimenRepository(c).find("P-0290")->chord, chord);
    window().undoStack().undo();
    EXPECT_DOUBLE_EQ(db::SpecimenRepository(c).find("P-0290")->chord, chord)
        << "undo writes back what was stored before the second edit";
    EXPECT_NE(db::SpecimenRepository(c).find("P-0290")->notes, "second edit");
}

}  // namespace

// Another program writing to the file (a second connection, as `flutterlab acquire` or a
// second station on the same file would): the next poll shows its run in the tree, the tree
// keeps the user's open nodes and selection, and the status bar says why the tree changed. The
// chunks a recording appends change no record the tree shows: no reload for them.
TEST_F(LabTreeState, AnotherProgramsWritesAppearAndTheTreeKeepsItsState) {
    const auto series = longestSeries();
    const auto runs = db::RunRepository(conn()).forSeries(series.id);
    ASSERT_GE(runs.size(), 6u);
    const TreeState want = arrange(series, runs[runs.size() / 2].id);
    QSignalSpy changed(&window().session(), &DatabaseSession::changed);
    window().session().pollExternalChanges();
    EXPECT_EQ(changed.count(), 0) << "nobody else wrote";
    std::int64_t added = 0;
    {
        db::Connection other(window().session().database().path());
        lab::WindTunnelRun r = runs.back();
        r.id = 0;
        r.sequence = runs.back().sequence + 100;
        r.startedAt = "2026-12-18T16:00:00Z";
        r.endedAt = "2026-12-18T16:01:00Z";
        added = db::RunRepository(other).insert(r);
    }
    window().session().pollExternalChanges();
    EXPECT_EQ(changed.count(), 1);
    EXPECT_TRUE(window().projectModel().find(NodeKind::Run, added).isValid());
    QCoreApplication::processEvents();
    const TreeState now = captureTreeState(tree());
    EXPECT_EQ(now.currentPath, want.currentPath);
    for (const auto& e : want.expanded) EXPECT_TRUE(now.expanded.contains(e)) << e.toStdString();
    EXPECT_TRUE(window().statusBar()->currentMessage().contains("Another program changed"))
        << window().statusBar()->currentMessage().toStdString();
    {
        db::Connection other(window().session().database().path());
        db::TimeHistoryRepository th(other);
        const auto hid = th.beginRecorded(added, "bending", "V", 100);
        const double samples[] = {0.1, 0.2, 0.3};
        th.append(hid, samples, 3);
        th.append(hid, samples, 3);
    }
    // The header (a new channel row) is no record the tree shows either.
    window().session().pollExternalChanges();
    EXPECT_EQ(changed.count(), 1) << "a recording's chunks reloaded the views";
}
