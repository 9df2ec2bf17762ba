#include "ui/MainWindow.h"
#include "ui/plots/PlotBuilder.h"
#include "ui/plots/PlotView.h"
#include "ui/project/PropertiesPanel.h"
#include "ui/project/RecentDatabases.h"
#include "ui/support/SamplePlots.h"
#include "ui/support/SampleSnapshot.h"

#include <QAction>
#include <QFileInfo>
#include <QMenuBar>
#include <QSettings>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTreeView>
#include <QUndoStack>
#include <gtest/gtest.h>

using namespace flutter::ui;

namespace {

QAction* menuAction(QMainWindow& w, const QString& menu, const QString& text) {
    for (auto* m : w.menuBar()->actions())
        if (m->text().remove('&') == menu && m->menu())
            for (auto* a : m->menu()->actions())
                if (a->text().remove('&').startsWith(text)) return a;
    return nullptr;
}

}  // namespace

TEST(MainWindow, OpensWithTitleAndMenus) {
    MainWindow w;
    w.show();
    EXPECT_TRUE(w.windowTitle().startsWith("FlutterLab"));
    for (const char* a : {"New database", "Open database", "Save copy as", "Quit"})
        EXPECT_NE(menuAction(w, "File", a), nullptr) << a;
    EXPECT_NE(menuAction(w, "Edit", "Undo"), nullptr);
    EXPECT_NE(menuAction(w, "Edit", "Redo"), nullptr);
}

TEST(MainWindow, TreeShowsTheSnapshot) {
    MainWindow w;
    w.setSnapshot(test::sampleSnapshot());
    auto& m = w.projectModel();
    ASSERT_EQ(m.rowCount(), 3);
    EXPECT_EQ(m.index(0, 0).data().toString(), "Materials (2)");
    EXPECT_EQ(m.index(1, 0).data().toString(), "Specimens (1)");
    EXPECT_EQ(m.index(2, 0).data().toString(), "Airfoil frames (1)");
    const QModelIndex assumed = m.find(NodeKind::Material, 2);
    ASSERT_TRUE(assumed.isValid());
    EXPECT_EQ(assumed.data().toString(), "Styrofoam HD-300 [assumed]");
    const QModelIndex specimen = m.find(NodeKind::Specimen, 10);
    ASSERT_TRUE(specimen.isValid());
    ASSERT_EQ(m.rowCount(specimen), 5);
    EXPECT_EQ(m.index(0, 0, specimen).data().toString(), "Static tests (1)");
    EXPECT_EQ(m.index(3, 0, specimen).data().toString(), "Test series (1)");
    const QModelIndex series = m.find(NodeKind::TestSeries, 50);
    EXPECT_EQ(m.rowCount(series), 3);
    EXPECT_EQ(m.find(NodeKind::Run, 62).data().toString(), "Run 3: 22 m/s, 2° [simulated]");
    EXPECT_EQ(series.parent().parent(), specimen);
    // Selecting a node shows its properties.
    w.projectTree().setCurrentIndex(specimen);
    EXPECT_EQ(w.properties().valueOf("Layup"), "[0_2/90]_s");
    w.projectTree().setCurrentIndex(assumed);
    EXPECT_EQ(w.properties().valueOf("Provenance"), "assumed");
}

TEST(MainWindow, OpeningAPlotTabAndUpdatingIt) {
    MainWindow w;
    w.show();
    EXPECT_EQ(w.tabs().count(), 0);
    PlotView* view = w.openPlot("Static SP-01", test::sampleLoadDeflection());
    ASSERT_NE(view, nullptr);
    EXPECT_EQ(w.tabs().count(), 1);
    EXPECT_EQ(w.currentPlot(), view);
    const int curves = curveCount(view->plot());
    PlotSpec more = test::sampleLoadDeflection();
    more.experiments.push_back(more.experiments[0]);
    EXPECT_EQ(w.openPlot("Static SP-01", more), view);  // same tab, updated in place
    EXPECT_EQ(w.tabs().count(), 1);
    EXPECT_EQ(curveCount(view->plot()), curves + 1);
    QTemporaryDir dir;
    EXPECT_TRUE(w.exportCurrentPlot(dir.filePath("p.svg")));
    EXPECT_TRUE(QFileInfo::exists(dir.filePath("p.svg")));
}

TEST(MainWindow, UndoRedoOfARename) {
    MainWindow w;
    w.setSnapshot(test::sampleSnapshot());
    const QModelIndex specimen = w.projectModel().find(NodeKind::Specimen, 10);
    w.projectTree().setCurrentIndex(specimen);
    w.renameNode(specimen, "SP-01b");
    EXPECT_EQ(specimen.data().toString(), "SP-01b");
    EXPECT_EQ(w.properties().valueOf("Name"), "SP-01b");
    EXPECT_TRUE(w.undoStack().canUndo());
    menuAction(w, "Edit", "Undo")->trigger();
    EXPECT_EQ(specimen.data().toString(), "SP-01 [0_2/90]_s");
    EXPECT_EQ(w.properties().valueOf("Name"), "SP-01 [0_2/90]_s");
    menuAction(w, "Edit", "Redo")->trigger();
    EXPECT_EQ(specimen.data().toString(), "SP-01b");
    // The provenance flag survives a rename.
    const QModelIndex run = w.projectModel().find(NodeKind::Run, 62);
    w.renameNode(run, "Run 3");
    EXPECT_EQ(run.data().toString(), "Run 3 [simulated]");
    w.undoStack().undo();
    EXPECT_EQ(run.data().toString(), "Run 3: 22 m/s, 2° [simulated]");
    // Groups and empty names are not renamed.
    const int depth = w.undoStack().count();
    w.renameNode(w.projectModel().index(0, 0), "X");
    w.renameNode(specimen, "   ");
    EXPECT_EQ(w.undoStack().count(), depth);
}

TEST(MainWindow, RecentDatabasesPersistAndReopenWithoutDialog) {
    RecentDatabases::clear();
    {
        MainWindow w;
        w.setSnapshot(test::sampleSnapshot());
    }
    // A new window (as after a restart) lists the database from the settings.
    MainWindow w;
    ASSERT_EQ(w.recentDatabases(), QStringList{"/tmp/flutterlab-test/demo.flab"});
    EXPECT_TRUE(QSettings().fileName().contains("FlutterLabTest"))
        << QSettings().fileName().toStdString();
    QSignalSpy spy(&w, &MainWindow::openDatabaseRequested);
    ASSERT_EQ(w.recentMenu()->actions().size(), 1);
    w.recentMenu()->actions().first()->trigger();
    ASSERT_EQ(spy.count(), 1);
    EXPECT_EQ(spy.first().first().toString(), "/tmp/flutterlab-test/demo.flab");
    for (int i = 0; i < RecentDatabases::kMax + 3; ++i)
        RecentDatabases::add(QString("/tmp/db%1.flab").arg(i));
    const QStringList list = RecentDatabases::load();
    EXPECT_EQ(list.size(), RecentDatabases::kMax);
    EXPECT_EQ(list.first(), QString("/tmp/db%1.flab").arg(RecentDatabases::kMax + 2));
    RecentDatabases::add("/tmp/db5.flab");
    EXPECT_EQ(RecentDatabases::load().first(), "/tmp/db5.flab");
    EXPECT_EQ(RecentDatabases::load().count("/tmp/db5.flab"), 1);
}

TEST(MainWindow, ActivatingATreeNodeEmitsItsKindAndId) {
    MainWindow w;
    w.setSnapshot(test::sampleSnapshot());
    qRegisterMetaType<NodeKind>("flutter::ui::NodeKind");
    QSignalSpy spy(&w, &MainWindow::nodeActivated);
    emit w.projectTree().activated(w.projectModel().find(NodeKind::TestSeries, 50));
    ASSERT_EQ(spy.count(), 1);
    EXPECT_EQ(spy.first().at(1).toLongLong(), 50);
}
