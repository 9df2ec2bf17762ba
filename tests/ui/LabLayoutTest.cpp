// Layout (docs/ui/application.md "Layout"): at 1280x800 the central plot area of a series gets
// at least 60 % of the window's width, the run form lives in the Run log dock beside it, Ctrl+W
// closes the current tab, F1 lists every shortcut (none bound twice: Qt fires neither of two
// actions sharing a key), Help ▸ About names the version, the git hash, the database's schema
// version and the data provenance. A screenshot of each default layout goes to
// $FLUTTERLAB_SCREENSHOT_DIR (default build/screenshots) — run under xvfb-run to look at it.
#include "db/Database.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "flutterlab/Version.h"
#include "ui/analysis/AnalysisRunner.h"
#include "ui/data/DatabaseSession.h"
#include "ui/editors/Editors.h"
#include "ui/editors/RunLogForm.h"
#include "ui/support/LabFixture.h"
#include "ui/views/RunsGrid.h"
#include "ui/views/RunsGridModel.h"
#include "ui/views/SeriesView.h"

#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QImage>
#include <QLabel>
#include <QPointer>
#include <QTabWidget>
#include <QTableWidget>
#include <QTest>
#include <map>
#include <set>

using namespace flutter;
using namespace flutter::ui;

namespace {

class LabLayout : public test::LabFixture {
protected:
    SeriesView* showDemoSeries(int width, int height) {
        window().resize(width, height);
        window().applyDefaultLayout(width);
        window().show();
        QApplication::setActiveWindow(&window());
        EXPECT_TRUE(QTest::qWaitForWindowExposed(&window()));
        const auto all =
            db::SeriesRepository(window().session().database().connection()).forSpecimen("W-0290");
        EXPECT_FALSE(all.empty());
        SeriesView* view = all.empty() ? nullptr : window().openSeries(all.front().id);
        QTest::qWait(50);
        return view;
    }
    void shoot(const QString& stem) {
        const QString dir = qEnvironmentVariable("FLUTTERLAB_SCREENSHOT_DIR",
                                                 QDir::current().filePath("screenshots"));
        ASSERT_TRUE(QDir().mkpath(dir));
        const QImage shot = window().grab().toImage();
        EXPECT_EQ(shot.width(), window().width());
        EXPECT_TRUE(shot.save(QDir(dir).filePath(stem + ".png")));
    }
};

}  // namespace

TEST_F(LabLayout, PlotsGetSixtyPercentOfTheWidthAt1280x800) {
    SeriesView* view = showDemoSeries(1280, 800);
    ASSERT_NE(view, nullptr);
    EXPECT_EQ(window().width(), 1280);
    EXPECT_GE(view->plotTabs().width(), 0.6 * window().width())
        << "plot area " << view->plotTabs().width() << " px of " << window().width();
    // The run form is on screen, in the Run log dock, not inside the plot area.
    EXPECT_TRUE(view->runForm().isVisible());
    EXPECT_TRUE(window().runDock().isAncestorOf(&view->runForm()));
    EXPECT_FALSE(view->isAncestorOf(&view->runForm()));
    shoot("app_layout_1280x800");
    window().runner().waitForIdle();
}

TEST_F(LabLayout, PlotsGetSixtyPercentOfTheWidthAt1920x1080) {
    SeriesView* view = showDemoSeries(1920, 1080);
    ASSERT_NE(view, nullptr);
    EXPECT_GE(view->plotTabs().width(), 0.6 * window().width());
    EXPECT_TRUE(view->runForm().isVisible());
    EXPECT_TRUE(window().findChild<QDockWidget*>("ProjectDock")->widget()->isVisible())
        << "the tree stays on screen beside the run form on a wide screen";
    shoot("app_layout_1920x1080");
    window().runner().waitForIdle();
}

TEST_F(LabLayout, CtrlWClosesTheCurrentTabAndItsRunForm) {
    SeriesView* view = showDemoSeries(1280, 800);
    ASSERT_NE(view, nullptr);
    window().runner().waitForIdle();
    const int tabs = window().tabs().count();
    QPointer<RunLogForm> form = &view->runForm();
    QTest::keyClick(&window().tabs(), Qt::Key_W, Qt::ControlModifier);
    EXPECT_EQ(window().tabs().count(), tabs - 1);
    EXPECT_TRUE(form.isNull()) << "the series' run form goes with its tab";
}

TEST_F(LabLayout, F1ListsEveryShortcutAndNoKeyIsBoundTwice) {
    showDemoSeries(1280, 800);
    window().runner().waitForIdle();
    const auto list = window().keyboardShortcuts();
    std::map<QString, int> bound;
    for (const auto& [key, what] : list) {
        EXPECT_FALSE(what.trimmed().isEmpty()) << key.toStdString();
        ++bound[key];
    }
    for (const auto& [key, n] : bound) EXPECT_EQ(n, 1) << key.toStdString() << " bound " << n;
    auto native = [](const QKeySequence& k) { return k.toString(QKeySequence::NativeText); };
    for (const QKeySequence& k :
         {QKeySequence(Qt::CTRL | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z),
          QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S), QKeySequence(Qt::CTRL | Qt::Key_W),
          QKeySequence(Qt::Key_F1), QKeySequence(Qt::CTRL | Qt::Key_E),
          QKeySequence(Qt::CTRL | Qt::Key_Return)})
        EXPECT_EQ(bound.count(native(k)), 1u) << native(k).toStdString();
    // Every action with a key in the window is listed.
    for (const QAction* a : window().findChildren<QAction*>())
        for (const QKeySequence& k : a->shortcuts())
            EXPECT_EQ(bound.count(native(k)), 1u) << a->text().toStdString();
    // F1 opens the list as a tab.
    QTest::keyClick(&window().tabs(), Qt::Key_F1);
    auto* table = qobject_cast<QTableWidget*>(window().tabs().currentWidget());
    ASSERT_NE(table, nullptr);
    EXPECT_EQ(table->rowCount(), static_cast<int>(list.size()));
}

TEST_F(LabLayout, AboutNamesVersionGitHashSchemaAndProvenance) {
    const QString about = window().aboutText();
    EXPECT_TRUE(about.contains(flutter::kVersion));
    EXPECT_TRUE(about.contains(flutter::kGitHash));
    // The schema version as the file itself says it (a connection of its own).
    db::Database own(window().session().path().toStdString(), {});
    EXPECT_TRUE(about.contains(QString("schema version %1").arg(own.schemaVersion())))
        << about.toStdString();
    EXPECT_TRUE(about.contains("NASA TM-84245"));
    EXPECT_TRUE(about.contains("simulated"));
}

// The runs grid under the series' plots at 1280x800: on screen with every run, the plots still
// over 60 % of the width and most of the height; and a specimen editor's refusals under their
// fields. Screenshots app_series_runs_grid.png and app_editor_refusal.png.
TEST_F(LabLayout, RunsGridUnderThePlotsAndEditorRefusalsOnScreen) {
    SeriesView* view = showDemoSeries(1280, 800);
    ASSERT_NE(view, nullptr);
    window().runner().waitForIdle();
    RunsGrid& grid = view->runsGrid();
    EXPECT_TRUE(grid.isVisible());
    EXPECT_EQ(grid.model().rowCount(),
              static_cast<int>(db::RunRepository(window().session().database().connection())
                                   .forSeries(view->seriesId())
                                   .size()));
    EXPECT_GE(view->plotTabs().width(), 0.6 * window().width());
    EXPECT_GT(view->plotTabs().height(), grid.height()) << "the plots keep most of the height";
    if (grid.model().rowCount() > 1) grid.selectRun(grid.model().runs()[1].id);
    shoot("app_series_runs_grid");

    auto* e = window().openEditor(EditorKind::Specimen);
    ASSERT_NE(e, nullptr);
    e->setValue("code", "L-9");
    e->setValue("layup", "[0_2/9O]s");
    EXPECT_FALSE(e->save());
    QTest::qWait(30);
    EXPECT_TRUE(e->findChild<QLabel*>("layup_error")->isVisible());
    shoot("app_editor_refusal");
}
