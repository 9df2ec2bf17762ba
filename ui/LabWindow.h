#pragma once
// The desktop application (docs/ui/application.md): MainWindow wired to a database session.
// File > New / Open / Open recent open databases (no modal message: failures go to the status
// bar), File > Save copy writes a copy of the open database (db::saveCopy) and keeps working on
// the open one, Lab > New ... opens the editors as tabs, activating a tree node opens its view
// (static test plots, frequencies table and node lines, 2-D loop, series view with run
// logging). Background analyses show a progress bar and a Cancel button in the status bar. The
// predictions of every view (static test, vibration test, airfoil frame, series) run on the
// AnalysisRunner: a view opens at once with its measured data and a "prediction: computing…"
// badge, and gets its curves when the runner finishes (at once on a cache hit).
//
// File ▸ Export ▸ Report shows the ReportExportPanel dock (no modal dialog); exportReport()
// writes the report of a series or specimen in the background (ReportExportJob, its own
// database connection) with a second progress bar and Cancel in the status bar.
//
// The title bar names the open database. `flutterlab FILE.flab` / `flutterlab --db FILE.flab`
// open the window on FILE (app/main.cpp, docs/cli.md).
#include "core/io/Json.h"
#include "ui/MainWindow.h"
#include "ui/editors/Editors.h"
#include "ui/report/ReportComposer.h"

#include <functional>
#include <map>
#include <optional>
#include <string>

class QDockWidget;
class QProgressBar;
class QPushButton;
class QStackedWidget;

namespace flutter::ui {

class AnalysisRunner;
class DatabaseSession;
class EntityEditor;
class OverlayChooser;
class OverlayView;
class ReportExportJob;
class ReportExportPanel;
class SeriesView;
struct PredictionRequest;

// The name a database file gets: path as typed when it ends in .flab or .sqlite (any case),
// else path + ".flab".
QString withDatabaseSuffix(const QString& path);

class LabWindow : public MainWindow {
    Q_OBJECT
public:
    explicit LabWindow(QWidget* parent = nullptr);
    ~LabWindow() override;

    DatabaseSession& session() { return *session_; }
    AnalysisRunner& runner() { return *runner_; }

    // The last database (QSettings "lastDatabase") if it still opens, else the demo database.
    bool openInitialDatabase(QString* error = nullptr);
    bool openDatabase(const QString& path, bool create, QString* error = nullptr);

    // Runs this program saved `running` and has not finished, when the window closes or another
    // database opens: the one place with a modal question (docs/ui/application.md): complete
    // them, abort them with a reason, or cancel the close/open. Tests answer it instead.
    enum class RunningRunsChoice { Complete, Abort, Cancel };
    using RunningRunsQuestion =
        std::function<RunningRunsChoice(const QStringList& runs, QString* abortReason)>;
    void setRunningRunsQuestion(RunningRunsQuestion q) { runningQuestion_ = std::move(q); }
    // False when the user cancelled (nothing changed); true when no run was running or each
    // was completed or aborted as chosen.
    bool settleRunningRuns(const QString& occasion);

    // Editors of child entities need a specimen: `specimenCode`, else the one selected in the tree.
    EntityEditor* openEditor(EditorKind kind, const std::string& specimenCode = {});
    QWidget* openEntity(NodeKind kind, qint64 id);
    // The stored material / specimen / strain gauge / static test / vibration test / series of
    // the tree node in its editor (save = update, undoable); nullptr (reason in the status bar)
    // otherwise.
    EntityEditor* editEntity(NodeKind kind, qint64 id);
    SeriesView* openSeries(qint64 seriesId);
    // View ▸ Overlay series… (also the tree's context menu on a series): the chooser tab
    // (OverlayView.h); its Overlay button opens openOverlay(checked). The overlay tab of those
    // series (raised when open); nullptr and the reason in the status bar when it cannot be.
    OverlayChooser* openOverlayChooser();
    OverlayView* openOverlay(const std::vector<qint64>& seriesIds);
    std::string selectedSpecimenCode() const;

    // File ▸ Save copy (Ctrl+Shift+S): db::saveCopy (SQLite online backup to a temporary file
    // renamed into place) to withDatabaseSuffix(path); the open database stays the working one.
    // false and the reason (status bar) on failure.
    bool saveCopy(const QString& path, QString* error = nullptr);

    QProgressBar& progressBar() { return *progress_; }
    QPushButton& cancelButton() { return *cancel_; }

    // Export ▸ Report: the series (a series or run node) or specimen (a specimen or any of its
    // tests) selected in the project tree; nullopt when nothing fits.
    std::optional<ReportSelection> selectedReportSelection() const;
    // Starts writing the report in the background; false (and the reason in the status bar)
    // when no database is open or an export is running. The result goes to the status bar
    // and the panel; ReportExportJob::finished tells the files.
    bool exportReport(const ReportSelection& selection, ReportFormat format, const QString& path,
                      QString* error = nullptr);
    ReportExportJob& reportJob() { return *reportJob_; }
    ReportExportPanel& reportPanel() { return *reportPanel_; }
    QDockWidget& reportDock() { return *reportDock_; }
    // The Run log dock: the run form and model options of the series tab on top.
    QDockWidget& runDock() { return *runDock_; }

    // The docks for a window `width` px wide (docs/ui/application.md "Layout"): below 1600 px
    // Project, Properties and Run log are tabs of one left column (three tenths of the
    // width); from 1600 px Project is on the left, Properties over Run log on the right. Either
    // way the central plot area gets over 60 % of the width. Used when no layout was saved.
    void applyDefaultLayout(int width);
    // Help ▸ About: version, git hash, the open database's schema version (and the latest
    // this program writes), and where the reference data come from.
    QString aboutText() const;
    QProgressBar& reportProgressBar() { return *reportProgress_; }
    QPushButton& reportCancelButton() { return *reportCancel_; }

    // What opening the database changed that the user must know (runs marked interrupted);
    // empty when nothing (also shown in the status bar).
    const QString& openNotice() const { return openNotice_; }

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    RunningRunsQuestion runningQuestion_;
    RunningRunsChoice askAboutRunningRuns(const QStringList& runs, const QString& occasion,
                                          QString* reason);
    QString interruptedNotice();
    QString openNotice_;
    QString lastingStatus_;    // a status message undo and redo leave standing
    bool keepStatus_ = false;  // the status message came from the undo or redo under way
    using ViewUpdate = std::function<void(const Json* prediction, const QString& state)>;
    void reload();
    void buildLabMenu();
    void buildReportExport();
    void buildRunDock();
    void connectRunner();
    void buildLiveDock();
    void buildHelpMenu();
    // Runs the request on the runner under owner; update(result or nullptr, state) when it ends.
    void predict(const QString& owner, PredictionRequest request, ViewUpdate update);
    std::map<QString, ViewUpdate> pendingViews_;
    ReportExportJob* reportJob_ = nullptr;
    ReportExportPanel* reportPanel_ = nullptr;
    QDockWidget* reportDock_ = nullptr;
    QProgressBar* reportProgress_ = nullptr;
    QPushButton* reportCancel_ = nullptr;
    QDockWidget* runDock_ = nullptr;
    QStackedWidget* runStack_ = nullptr;
    DatabaseSession* session_ = nullptr;
    AnalysisRunner* runner_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QPushButton* cancel_ = nullptr;
};

}  // namespace flutter::ui
