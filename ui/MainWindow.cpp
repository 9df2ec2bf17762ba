#include "ui/MainWindow.h"

#include "flutterlab/Version.h"
#include "ui/common/UndoShortcutRouter.h"
#include "ui/plots/PlotView.h"
#include "ui/project/PropertiesPanel.h"
#include "ui/project/RecentDatabases.h"
#include "ui/project/RenameCommand.h"
#include "ui/project/TreeState.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QTreeView>
#include <QUndoStack>
#include <algorithm>

namespace flutter::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setObjectName("FlutterLabMainWindow");
    setWindowTitle(QString("FlutterLab %1").arg(kVersion));
    undo_ = new QUndoStack(this);
    model_ = new ProjectTreeModel(this);

    tree_ = new QTreeView();
    tree_->setObjectName("ProjectTree");
    tree_->setModel(model_);
    tree_->setHeaderHidden(true);
    tree_->setUniformRowHeights(true);
    auto* treeDock = new QDockWidget(tr("Project"), this);
    treeDock->setObjectName("ProjectDock");
    treeDock->setWidget(tree_);
    addDockWidget(Qt::LeftDockWidgetArea, treeDock);

    properties_ = new PropertiesPanel();
    auto* propDock = new QDockWidget(tr("Properties"), this);
    propDock->setObjectName("PropertiesDock");
    propDock->setWidget(properties_);
    addDockWidget(Qt::RightDockWidgetArea, propDock);

    tabs_ = new QTabWidget(this);
    tabs_->setObjectName("CentralTabs");
    tabs_->setTabsClosable(true);
    tabs_->setDocumentMode(true);
    connect(tabs_, &QTabWidget::tabCloseRequested, this, &MainWindow::closeTab);
    setCentralWidget(tabs_);

    connect(
        tree_->selectionModel(), &QItemSelectionModel::currentChanged, this,
        [this](const QModelIndex& current, const QModelIndex&) { onCurrentNodeChanged(current); });
    connect(tree_, &QTreeView::activated, this, [this](const QModelIndex& index) {
        if (ProjectTreeModel::kind(index) != NodeKind::Group)
            emit nodeActivated(ProjectTreeModel::kind(index), ProjectTreeModel::id(index));
    });

    connect(undo_, &QUndoStack::indexChanged, this,
            [this] { properties_->showNode(tree_->currentIndex()); });

    databaseLabel_ = new QLabel();
    statusBar()->addPermanentWidget(databaseLabel_);
    buildMenus();
    resize(1280, 800);
    restoreWindowState();
    setSnapshot({});
    statusBar()->showMessage(tr("Ready"));
}

MainWindow::~MainWindow() = default;

void MainWindow::closeTab(int index) {
    QWidget* w = tabs_->widget(index);
    if (!w) return;
    tabs_->removeTab(index);
    delete w;
}

std::vector<std::pair<QString, QString>> MainWindow::keyboardShortcuts() const {
    std::vector<std::pair<QString, QString>> list;
    for (const QAction* a : findChildren<QAction*>()) {
        if (a->shortcuts().isEmpty()) continue;
        // Undo / Redo carry the next command's name in their text: the list says the action.
        QString what = a->objectName() == "Undo"   ? tr("Undo the last command")
                       : a->objectName() == "Redo" ? tr("Redo the command undone last")
                                                   : a->text();
        what.remove('&').remove(QString::fromUtf8("…"));
        for (const QKeySequence& k : a->shortcuts())
            list.emplace_back(k.toString(QKeySequence::NativeText), what);
    }
    list.emplace_back(QKeySequence(Qt::CTRL | Qt::Key_Return).toString(QKeySequence::NativeText),
                      tr("Save the run being logged as running (run form of a series)"));
    list.emplace_back(QKeySequence(QKeySequence::Copy).toString(QKeySequence::NativeText),
                      tr("Copy the selected runs as tab-separated text (runs grid of a series)"));
    list.emplace_back(QKeySequence(QKeySequence::Paste).toString(QKeySequence::NativeText),
                      tr("Paste spreadsheet rows as new runs (runs grid of a series)"));
    std::sort(list.begin(), list.end());
    return list;
}

namespace {
// The platform's keys of `standard` with `key` first (once).
QList<QKeySequence> withKey(QKeySequence::StandardKey standard, const QKeySequence& key) {
    QList<QKeySequence> keys = QKeySequence::keyBindings(standard);
    keys.removeAll(key);
    keys.prepend(key);
    return keys;
}
}  // namespace

void MainWindow::buildMenus() {
    auto* file = menuBar()->addMenu(tr("&File"));
    // Dialogs only here, behind actions a user triggers.
    file->addAction(
        tr("&New database…"), this,
        [this] {
            const QString p = QFileDialog::getSaveFileName(
                this, tr("New database"), {}, tr("FlutterLab database (*.flab *.sqlite)"));
            if (!p.isEmpty()) emit newDatabaseRequested(p);
        },
        QKeySequence::New);
    file->addAction(
        tr("&Open database…"), this,
        [this] {
            const QString p = QFileDialog::getOpenFileName(
                this, tr("Open database"), {},
                tr("FlutterLab database (*.flab *.sqlite);;All files (*)"));
            if (!p.isEmpty()) emit openDatabaseRequested(p);
        },
        QKeySequence::Open);
    recentMenu_ = file->addMenu(tr("Open &recent"));
    recentMenu_->setObjectName("RecentMenu");
    // Ctrl+Shift+S bound explicitly: QKeySequence::SaveAs is empty on plain X11.
    saveCopy_ = file->addAction(
        tr("&Save copy as…"), this,
        [this] {
            const QString p = QFileDialog::getSaveFileName(this, tr("Save a copy of the database"),
                                                           {}, tr("FlutterLab database (*.flab)"));
            if (!p.isEmpty()) emit saveCopyRequested(p);
        },
        QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    saveCopy_->setObjectName("SaveCopy");
    auto* closeTab = file->addAction(tr("&Close tab"), this,
                                     [this] { MainWindow::closeTab(tabs_->currentIndex()); });
    closeTab->setObjectName("CloseTab");
    closeTab->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_W));  // explicit: ::Close is Ctrl+F4
    auto* exportMenu = file->addMenu(tr("&Export"));
    exportMenu->addAction(tr("&Plot…"), this, [this] {
        if (!currentPlot()) return;
        const QString p = QFileDialog::getSaveFileName(this, tr("Export plot"), {},
                                                       tr("PNG (*.png);;SVG (*.svg);;PDF (*.pdf)"));
        QString error;
        if (!p.isEmpty() && !exportCurrentPlot(p, &error))
            QMessageBox::warning(this, tr("Export failed"), error);
    });
    exportMenu->addAction(tr("&Report…"), this, [this] { emit exportReportRequested(); });
    file->addSeparator();
    file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);

    auto* edit = menuBar()->addMenu(tr("&Edit"));
    // Ctrl+Z / Ctrl+Shift+Z bound explicitly beside the platform's keys, and routed to the
    // stack from spin boxes, combo boxes and saved text fields (UndoShortcutRouter).
    QAction* undo = undo_->createUndoAction(this, tr("&Undo"));
    undo->setObjectName("Undo");
    undo->setShortcuts(withKey(QKeySequence::Undo, QKeySequence(Qt::CTRL | Qt::Key_Z)));
    QAction* redo = undo_->createRedoAction(this, tr("&Redo"));
    redo->setObjectName("Redo");
    redo->setShortcuts(withKey(QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)));
    new UndoShortcutRouter(*this, this);
    edit->addAction(undo);
    edit->addAction(redo);

    auto* view = menuBar()->addMenu(tr("&View"));
    view->setObjectName("ViewMenu");
    for (auto* dock : findChildren<QDockWidget*>()) view->addAction(dock->toggleViewAction());
    view->addAction(tr("Reset &zoom"), this, [this] {
        if (auto* p = currentPlot()) p->resetZoom();
    });
    // Log axes where they fit (frequencies, amplitudes): non-positive points are dropped and
    // counted in a badge by PlotBuilder.
    view->addAction(tr("&Logarithmic y axis"), this, [this] { toggleLogAxis(false); });
    view->addAction(tr("Logarithmic &x axis"), this, [this] { toggleLogAxis(true); });
}

void MainWindow::rebuildRecentMenu() {
    recentMenu_->clear();
    const QStringList recent = RecentDatabases::load();
    for (const auto& path : recent)
        recentMenu_->addAction(path, this, [this, path] { emit openDatabaseRequested(path); });
    recentMenu_->setEnabled(!recent.isEmpty());
}

QStringList MainWindow::recentDatabases() const { return RecentDatabases::load(); }

void MainWindow::setSnapshot(const ProjectSnapshot& snapshot) {
    // The same database again (a save, undo, redo, a reload): the tree stays as the user left
    // it. Another database: its tree opens on the top two levels.
    const bool sameDatabase =
        !snapshot.databasePath.empty() && snapshot.databasePath == snapshot_.databasePath;
    const TreeState state = captureTreeState(*tree_);
    snapshot_ = snapshot;
    model_->setSnapshot(snapshot_);
    if (sameDatabase)
        restoreTreeState(*tree_, state);
    else
        tree_->expandToDepth(1);
    if (!snapshot_.databasePath.empty())
        RecentDatabases::add(QString::fromStdString(snapshot_.databasePath));
    rebuildRecentMenu();
    showStatus();
}

void MainWindow::showStatus() {
    const QString db = snapshot_.databasePath.empty()
                           ? tr("no database")
                           : QString::fromStdString(snapshot_.databasePath);
    // The title bar names the open database (its file name; the full path is in the status bar).
    setWindowTitle(
        snapshot_.databasePath.empty()
            ? QString("FlutterLab %1").arg(kVersion)
            : QString("%1 — FlutterLab %2")
                  .arg(QFileInfo(QString::fromStdString(snapshot_.databasePath)).fileName(),
                       kVersion));
    databaseLabel_->setText(tr("%1 — %2 specimens, %3 runs")
                                .arg(db)
                                .arg(snapshot_.specimens.size())
                                .arg(snapshot_.runCount()));
}

PlotView* MainWindow::openPlot(const QString& title, const PlotSpec& spec) {
    for (int i = 0; i < tabs_->count(); ++i)
        if (tabs_->tabText(i) == title)
            if (auto* view = qobject_cast<PlotView*>(tabs_->widget(i))) {
                view->setSpec(spec);
                tabs_->setCurrentIndex(i);
                return view;
            }
    auto* view = new PlotView(spec);
    tabs_->setCurrentIndex(tabs_->addTab(view, title));
    return view;
}

QWidget* MainWindow::tabWidget(const QString& title) const {
    for (int i = 0; i < tabs_->count(); ++i)
        if (tabs_->tabText(i) == title) return tabs_->widget(i);
    return nullptr;
}

QWidget* MainWindow::openTab(const QString& title, const std::function<QWidget*()>& make) {
    if (QWidget* w = tabWidget(title)) {
        tabs_->setCurrentWidget(w);
        return w;
    }
    QWidget* w = make();
    tabs_->setCurrentIndex(tabs_->addTab(w, title));
    return w;
}

PlotView* MainWindow::currentPlot() const {
    QWidget* w = tabs_->currentWidget();
    if (auto* v = qobject_cast<PlotView*>(w)) return v;
    if (!w) return nullptr;
    // A composite tab (series view, vibration view): its plot tab on top, else its first plot.
    for (auto* t : w->findChildren<QTabWidget*>())
        if (auto* v = qobject_cast<PlotView*>(t->currentWidget())) return v;
    const auto views = w->findChildren<PlotView*>();
    return views.isEmpty() ? nullptr : views.front();
}

bool MainWindow::exportCurrentPlot(const QString& path, QString* error) {
    PlotView* view = currentPlot();
    if (!view) {
        if (error) *error = tr("no plot tab is open");
        return false;
    }
    const bool ok = view->exportTo(path, {}, error);
    statusBar()->showMessage(ok ? tr("Plot written to %1").arg(path) : *error, 5000);
    return ok;
}

void MainWindow::toggleLogAxis(bool xAxis) {
    PlotView* v = currentPlot();
    if (!v) return;
    PlotSpec spec = v->spec();
    PlotAxis& a = xAxis ? spec.x : spec.y;
    a.logarithmic = !a.logarithmic;
    v->setSpec(spec);
}

void MainWindow::renameNode(const QModelIndex& index, const QString& newName) {
    if (!index.isValid() || ProjectTreeModel::kind(index) == NodeKind::Group) return;
    if (newName.trimmed().isEmpty() || newName == ProjectTreeModel::name(index)) return;
    undo_->push(new RenameCommand(*model_, index, newName.trimmed()));
}

void MainWindow::onCurrentNodeChanged(const QModelIndex& index) { properties_->showNode(index); }

void MainWindow::saveWindowState() {
    QSettings s;
    s.setValue("mainWindow/geometry", saveGeometry());
    s.setValue("mainWindow/state", saveState());
}

bool MainWindow::restoreWindowState() {
    QSettings s;
    restoreGeometry(s.value("mainWindow/geometry").toByteArray());
    const QByteArray state = s.value("mainWindow/state").toByteArray();
    return !state.isEmpty() && restoreState(state);
}

void MainWindow::closeEvent(QCloseEvent* event) {
    saveWindowState();
    event->accept();
}

}  // namespace flutter::ui
