#pragma once
// The FlutterLab main window (docs/ui/plots-and-reports.md, Main window): project tree dock,
// central tab area of plots, properties dock, status bar, File / Edit / View menus, recent
// databases and window state persisted with QSettings, a QUndoStack behind Edit > Undo/Redo.
//
// Database actions are signals: the window knows no database. Dialogs open only from the menu
// actions a user triggers (File > Open..., Save copy..., Export > Plot...); every slot below runs
// without one, so tests and headless paths never block.
#include "ui/plots/PlotSpec.h"
#include "ui/project/ProjectSnapshot.h"
#include "ui/project/ProjectTreeModel.h"

#include <QMainWindow>
#include <functional>
#include <utility>
#include <vector>

class QTabWidget;
class QTreeView;
class QUndoStack;
class QMenu;
class QLabel;
class QAction;

namespace flutter::ui {

class PlotView;
class PropertiesPanel;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    void setSnapshot(const ProjectSnapshot& snapshot);  // refills tree, status bar, recent list
    ProjectTreeModel& projectModel() { return *model_; }
    QTreeView& projectTree() { return *tree_; }
    PropertiesPanel& properties() { return *properties_; }
    QTabWidget& tabs() { return *tabs_; }
    QUndoStack& undoStack() { return *undo_; }

    // Opens (or, if a tab of that title exists, updates and raises) a plot tab.
    PlotView* openPlot(const QString& title, const PlotSpec& spec);
    PlotView* currentPlot() const;
    // Raises the tab of that title, or adds `make()` as a new one; returns the tab's widget.
    QWidget* openTab(const QString& title, const std::function<QWidget*()>& make);
    QWidget* tabWidget(const QString& title) const;  // nullptr when no tab has that title
    QAction* saveCopyAction() const { return saveCopy_; }
    void closeTab(int index);  // File ▸ Close tab (Ctrl+W) on the current one

    // Help ▸ Keyboard shortcuts (F1): every action of the window with a key, in the menus'
    // words, and the keys of forms inside tabs; (key, what) in the platform's notation.
    std::vector<std::pair<QString, QString>> keyboardShortcuts() const;

    // Toggles a logarithmic x or y axis on the current plot (View menu).
    void toggleLogAxis(bool xAxis);

    // Undoable rename of the entity at index (pushes a RenameCommand).
    void renameNode(const QModelIndex& index, const QString& newName);

    // Exports the current plot tab to path (.png/.svg/.pdf); no dialog.
    bool exportCurrentPlot(const QString& path, QString* error = nullptr);

    QStringList recentDatabases() const;
    QMenu* recentMenu() const { return recentMenu_; }

signals:
    void newDatabaseRequested(const QString& path);
    void openDatabaseRequested(const QString& path);
    void saveCopyRequested(const QString& path);
    void exportReportRequested();
    // A tree entity was activated (double click / Enter): the caller opens its view.
    void nodeActivated(flutter::ui::NodeKind kind, qint64 id);

protected:
    void closeEvent(QCloseEvent* event) override;
    // The dock layout and geometry of the last session; false when there is none.
    bool restoreWindowState();

private:
    void buildMenus();
    void rebuildRecentMenu();
    void showStatus();
    void saveWindowState();
    void onCurrentNodeChanged(const QModelIndex& index);

    ProjectTreeModel* model_ = nullptr;
    QTreeView* tree_ = nullptr;
    QTabWidget* tabs_ = nullptr;
    PropertiesPanel* properties_ = nullptr;
    QUndoStack* undo_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QAction* saveCopy_ = nullptr;
    QLabel* databaseLabel_ = nullptr;
    ProjectSnapshot snapshot_;
};

}  // namespace flutter::ui
