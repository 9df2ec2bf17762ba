// Undo everywhere (docs/ui/application.md "Editors and undo"): Ctrl+Z / Ctrl+Shift+Z reach the
// window's undo stack from a focused spin box, combo box or check box; a text field with
// unsaved typing undoes that typing first; model-option changes are undoable commands named in
// the Edit menu; every command on the stack has a name. Keys are real QTest key events on the
// shown, active window (offscreen).
#include "db/Database.h"
#include "db/SeriesRepository.h"
#include "ui/analysis/AnalysisRunner.h"
#include "ui/analysis/ModelOptions.h"
#include "ui/data/DatabaseSession.h"
#include "ui/editors/EntityEditor.h"
#include "ui/editors/RunLogForm.h"
#include "ui/support/LabFixture.h"
#include "ui/views/ModelOptionsPanel.h"
#include "ui/views/SeriesView.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QSpinBox>
#include <QTest>
#include <QUndoStack>

using namespace flutter;
using namespace flutter::ui;

namespace {

class LabUndo : public test::LabFixture {
protected:
    db::Connection& conn() { return window().session().database().connection(); }
    // A new series on a demo specimen (no runs: its prediction is quick), open in its view,
    // the window shown and active so that shortcuts are live.
    SeriesView* openNewSeries() {
        auto* se = window().openEditor(EditorKind::TestSeries, "P-0290");
        EXPECT_NE(se, nullptr);
        se->setValue("name", "P-0290 undo keys");
        EXPECT_TRUE(se->save()) << se->generalError().toStdString();
        const auto s = db::SeriesRepository(conn()).find("P-0290 undo keys");
        EXPECT_TRUE(s.has_value());
        seriesId_ = s ? s->id : 0;
        SeriesView* view = window().openSeries(seriesId_);
        window().show();
        QApplication::setActiveWindow(&window());
        EXPECT_TRUE(QTest::qWaitForWindowActive(&window()));
        return view;
    }
    ModelOptions stored() { return loadModelOptions(conn(), seriesId_); }
    QString editMenuUndoText() {
        for (QAction* m : window().menuBar()->actions())
            if (m->menu() && m->text() == "&Edit")
                for (QAction* a : m->menu()->actions())
                    if (a->text().startsWith("&Undo")) return a->text();
        return {};
    }
    void press(QWidget* w, bool redo) {
        w->setFocus();
        QTest::keyClick(w, Qt::Key_Z,
                        redo ? Qt::ControlModifier | Qt::ShiftModifier : Qt::ControlModifier);
    }
    std::int64_t seriesId_ = 0;
};

}  // namespace

TEST_F(LabUndo, CtrlZInAFocusedSpinBoxUndoesTheLastCommand) {
    SeriesView* view = openNewSeries();
    ASSERT_NE(view, nullptr);
    auto* modes = view->optionsPanel().findChild<QSpinBox*>("modes");
    ASSERT_NE(modes, nullptr);
    const int before = stored().modes;
    modes->setFocus();
    ASSERT_EQ(QApplication::focusWidget(), modes);
    QTest::keyClick(modes, Qt::Key_Up);  // a model-option change: one command
    ASSERT_EQ(stored().modes, before + 1);
    EXPECT_EQ(editMenuUndoText(), QString("&Undo model options of series P-0290 undo keys: "
                                          "modes %1")
                                      .arg(before + 1));
    const int index = window().undoStack().index();

    press(modes, false);  // the spin box keeps the focus and does not eat the key
    EXPECT_EQ(QApplication::focusWidget(), modes);
    EXPECT_EQ(window().undoStack().index(), index - 1);
    EXPECT_EQ(stored().modes, before) << "the database is back";
    EXPECT_EQ(modes->value(), before) << "the panel shows the stored options";

    press(modes, true);
    EXPECT_EQ(window().undoStack().index(), index);
    EXPECT_EQ(stored().modes, before + 1);
    EXPECT_EQ(modes->value(), before + 1);

    // Undo from a check box and a combo box too: back past the series' creation.
    press(view->optionsPanel().findChild<QCheckBox*>("cubicStiffening"), false);
    EXPECT_EQ(stored().modes, before);
    press(view->optionsPanel().findChild<QComboBox*>("curveSet"), false);
    EXPECT_FALSE(db::SeriesRepository(conn()).find("P-0290 undo keys").has_value());
    window().runner().waitForIdle();
}

TEST_F(LabUndo, ATextFieldWithUnsavedTypingUndoesItsTypingFirst) {
    SeriesView* view = openNewSeries();
    ASSERT_NE(view, nullptr);
    auto* velocity = qobject_cast<QLineEdit*>(view->runForm().field("velocity"));
    ASSERT_NE(velocity, nullptr);
    const int index = window().undoStack().index();
    velocity->setFocus();
    QTest::keyClicks(velocity, "37");
    ASSERT_TRUE(velocity->isUndoAvailable());
    for (int k = 0; k < 3 && velocity->isUndoAvailable(); ++k) press(velocity, false);
    EXPECT_EQ(velocity->text(), "") << "the typing goes";
    EXPECT_EQ(window().undoStack().index(), index) << "the series stays";
    press(velocity, false);  // nothing typed any more: the window's last command
    EXPECT_EQ(window().undoStack().index(), index - 1);
    EXPECT_FALSE(db::SeriesRepository(conn()).find("P-0290 undo keys").has_value());
    window().runner().waitForIdle();
}

TEST_F(LabUndo, ModelOptionChangesAreNamedUndoableCommands) {
    SeriesView* view = openNewSeries();
    ASSERT_NE(view, nullptr);
    auto& panel = view->optionsPanel();
    auto* cubic = panel.findChild<QCheckBox*>("cubicStiffening");
    const bool wasOn = stored().cubicStiffening;
    cubic->setChecked(!wasOn);
    EXPECT_EQ(stored().cubicStiffening, !wasOn);
    EXPECT_EQ(window().undoStack().undoText(),
              QString("model options of series P-0290 undo keys: cubic stiffening %1")
                  .arg(wasOn ? "off" : "on"));
    // Typing a curve-set name is one command, not one per keystroke.
    auto* curves = panel.findChild<QComboBox*>("curveSet");
    const std::string curveBefore = stored().curveSet;
    const int index = window().undoStack().index();
    curves->setFocus();
    curves->lineEdit()->selectAll();
    QTest::keyClicks(curves->lineEdit(), "naca0012-2d");
    EXPECT_EQ(stored().curveSet, "naca0012-2d");
    EXPECT_EQ(window().undoStack().index(), index + 1);
    window().undoStack().undo();
    EXPECT_EQ(stored().curveSet, curveBefore);
    EXPECT_EQ(curves->currentText().toStdString(), curveBefore);
    window().undoStack().undo();
    EXPECT_EQ(stored().cubicStiffening, wasOn);
    EXPECT_EQ(cubic->isChecked(), wasOn);
    window().undoStack().redo();
    EXPECT_EQ(stored().cubicStiffening, !wasOn);
    // Every command on the stack has a name for the Edit menu.
    for (int i = 0; i < window().undoStack().count(); ++i)
        EXPECT_FALSE(window().undoStack().text(i).trimmed().isEmpty()) << i;
    window().runner().waitForIdle();
}

// Another station changes the series' model options after this one did: undoing this one's
// change is refused naming that station, writes nothing and is dropped from the stack.
TEST_F(LabUndo, UndoOfModelOptionsAnotherStationChangedSinceIsRefused) {
    SeriesView* view = openNewSeries();
    ASSERT_NE(view, nullptr);
    auto* cubic = view->optionsPanel().findChild<QCheckBox*>("cubicStiffening");
    const bool wasOn = stored().cubicStiffening;
    cubic->setChecked(!wasOn);
    ASSERT_EQ(stored().cubicStiffening, !wasOn);
    {
        db::Database other(window().session().database().path());
        other.connection().setAuthor("bo@office");
        ModelOptions theirs = loadModelOptions(other.connection(), seriesId_);
        theirs.modes = theirs.modes == 4 ? 3 : 4;
        storeModelOptions(other.connection(), seriesId_, theirs);
    }
    const ModelOptions theirs = stored();
    QString said;
    QObject::connect(&window().session(), &DatabaseSession::failed,
                     [&](const QString& m) { said = m; });
    const int commands = window().undoStack().count();
    window().undoStack().undo();
    EXPECT_NE(said.indexOf("bo@office"), -1) << said.toStdString();
    EXPECT_EQ(stored().toJson().dump(), theirs.toJson().dump()) << "nothing of theirs undone";
    EXPECT_EQ(window().undoStack().count(), commands - 1);
    window().runner().waitForIdle();
}
