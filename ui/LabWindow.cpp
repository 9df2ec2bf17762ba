#include "ui/LabWindow.h"

#include "db/GaugeRepository.h"
#include "db/MaterialRepository.h"
#include "db/Migrations.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/ServerTarget.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"
#include "db/TimeHistoryRepository.h"
#include "db/VibrationRepository.h"
#include "ui/analysis/AnalysisRunner.h"
#include "ui/analysis/ReportExportJob.h"
#include "ui/data/DatabaseSession.h"
#include "ui/data/SnapshotLoader.h"
#include "ui/editors/Editors.h"
#include "ui/plots/PlotView.h"
#include "ui/views/CalibrationView.h"
#include "ui/views/CorrelationPlots.h"
#include "ui/views/EntityPredictions.h"
#include "ui/views/OverlayView.h"
#include "ui/views/ReportExportPanel.h"
#include "ui/views/SeriesView.h"
#include "ui/views/TimeHistoryView.h"
#ifdef FLUTTERLAB_HAVE_DAQ
#include "ui/live/LivePanel.h"
#endif

#include "flutterlab/Version.h"

#include <QAction>
#include <QCloseEvent>
#include <QDate>
#include <QDockWidget>
#include <QFileInfo>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTreeView>
#include <QUndoStack>
#include <QVBoxLayout>

namespace flutter::ui {

LabWindow::LabWindow(QWidget* parent) : MainWindow(parent) {
    session_ = new DatabaseSession(this);
    runner_ = new AnalysisRunner(*session_, this);
    connectRunner();
    connect(session_, &DatabaseSession::opened, this, [this] {  // views of the previous database go
        runner_->cancel();
        pendingViews_.clear();
        while (tabs().count() > 0) {
            QWidget* w = tabs().widget(0);
            tabs().removeTab(0);
            delete w;
        }
        undoStack().clear();
    });
    connect(session_, &DatabaseSession::changed, this, &LabWindow::reload);
    connect(session_, &DatabaseSession::changedElsewhere, this, [this] {
        statusBar()->showMessage(
            tr("Another program changed the database: the tree and the open views show it now"),
            8000);
    });
    connect(session_, &DatabaseSession::failed, this, [this](const QString& m) {
        statusBar()->showMessage(m, 10000);
        keepStatus_ = true;  // said by the undo or redo that is moving the stack now
    });
    // A message about the database as it was ("Prediction ready", "Cannot show it: …") goes
    // when undo or redo changes it; what an undo leaves true stays: the reason an undo or redo
    // failed, the files written (report, copy) and what opening changed.
    connect(&undoStack(), &QUndoStack::indexChanged, this, [this] {
        const QString shown = statusBar()->currentMessage();
        if (!keepStatus_ && !shown.isEmpty() && shown != lastingStatus_)
            statusBar()->clearMessage();
        keepStatus_ = false;
    });
    connect(this, &MainWindow::newDatabaseRequested, this,
            [this](const QString& p) { openDatabase(p, true); });
    connect(this, &MainWindow::openDatabaseRequested, this,
            [this](const QString& p) { openDatabase(p, false); });
    connect(this, &MainWindow::nodeActivated, this,
            [this](NodeKind k, qint64 id) { openEntity(k, id); });
    connect(this, &MainWindow::saveCopyRequested, this, [this](const QString& p) { saveCopy(p); });
    buildLabMenu();
    buildReportExport();
    buildRunDock();
    buildLiveDock();
    buildHelpMenu();
    // No layout saved: the default for the window's width at first start.
    if (!restoreWindowState()) applyDefaultLayout(width());
}

// The status bar's progress and Cancel for the background analyses, and the delivery of their
// results to the views waiting for them.
void LabWindow::connectRunner() {
    progress_ = new QProgressBar();
    progress_->setRange(0, 1000);
    progress_->setMaximumWidth(220);
    progress_->hide();
    cancel_ = new QPushButton(tr("Cancel"));
    cancel_->hide();
    statusBar()->addPermanentWidget(progress_);
    statusBar()->addPermanentWidget(cancel_);
    connect(cancel_, &QPushButton::clicked, runner_, [this] { runner_->cancel(); });
    connect(runner_, &AnalysisRunner::started, this, [this](const QString&, const QString& what) {
        progress_->setValue(0);
        progress_->show();
        cancel_->show();
        statusBar()->showMessage(tr("Computing %1…").arg(what));
    });
    connect(runner_, &AnalysisRunner::progress, this, [this](double f, const QString& m) {
        progress_->setValue(static_cast<int>(f * 1000));
        progress_->setFormat(m);
    });
    auto idle = [this] {
        if (runner_->isRunning()) return;  // another view's analysis goes on
        progress_->hide();
        cancel_->hide();
    };
    // A view waiting for its prediction gets it (or the reason it has none).
    auto deliver = [this](const QString& owner, const Json* result, const QString& state) {
        const auto it = pendingViews_.find(owner);
        if (it == pendingViews_.end()) return;
        const ViewUpdate update = std::move(it->second);
        pendingViews_.erase(it);
        try {
            if (session_->isOpen()) update(result, state);
        } catch (const std::exception& e) {  // the entity went away meanwhile
            statusBar()->showMessage(tr("Cannot show it: %1").arg(e.what()), 8000);
        }
    };
    connect(runner_, &AnalysisRunner::finished, this,
            [this, idle, deliver](const QString& owner, const Json& r, bool cached) {
                idle();
                statusBar()->showMessage(
                    cached ? tr("Prediction from the cache") : tr("Prediction ready"), 4000);
                deliver(owner, &r, tr("ready"));
            });
    connect(runner_, &AnalysisRunner::failed, this,
            [this, idle, deliver](const QString& owner, const QString& m) {
                idle();
                statusBar()->showMessage(tr("Analysis stopped: %1").arg(m), 8000);
                deliver(owner, nullptr, tr("not available: %1").arg(m));
            });
}

// The Live panel in a dock, hidden at first (docs/acquisition.md); only with acquisition built in.
void LabWindow::buildLiveDock() {
#ifdef FLUTTERLAB_HAVE_DAQ
    auto* live = new QDockWidget(tr("Live"), this);  // acquisition (docs/acquisition.md)
    live->setObjectName("LiveDock");
    live->setWidget(new LivePanel(session_));
    addDockWidget(Qt::BottomDockWidgetArea, live);
    live->hide();
    if (QMenu* view = menuBar()->findChild<QMenu*>("ViewMenu"))
        view->addAction(live->toggleViewAction());
#endif
}

void LabWindow::buildRunDock() {
    runStack_ = new QStackedWidget();
    auto* none = new QLabel(tr("Open a test series to log its runs."));
    none->setAlignment(Qt::AlignCenter);
    none->setWordWrap(true);
    runStack_->addWidget(none);
    runDock_ = new QDockWidget(tr("Run log"), this);
    runDock_->setObjectName("RunLogDock");
    runDock_->setWidget(runStack_);
    addDockWidget(Qt::RightDockWidgetArea, runDock_);
    if (QMenu* view = menuBar()->findChild<QMenu*>("ViewMenu"))
        view->insertAction(view->actions().value(0), runDock_->toggleViewAction());
    connect(&tabs(), &QTabWidget::currentChanged, this, [this] {
        // The series tab on top shows its own run form; other tabs the placeholder.
        const auto* series = qobject_cast<SeriesView*>(tabs().currentWidget());
        const qlonglong id = series ? series->seriesId() : -1;
        int shown = 0;
        for (int i = 1; i < runStack_->count(); ++i)
            if (runStack_->widget(i)->property("seriesId").toLongLong() == id) shown = i;
        runStack_->setCurrentIndex(shown);
    });
}

void LabWindow::applyDefaultLayout(int width) {
    auto* project = findChild<QDockWidget*>("ProjectDock");
    auto* props = findChild<QDockWidget*>("PropertiesDock");
    if (!project || !props) return;
    for (QDockWidget* d : {project, props, runDock_}) d->setFloating(false), d->show();
    if (width < 1600) {
        for (QDockWidget* d : {project, props, runDock_}) addDockWidget(Qt::LeftDockWidgetArea, d);
        tabifyDockWidget(project, props);
        tabifyDockWidget(props, runDock_);
        project->raise();
        resizeDocks({project}, {width * 3 / 10}, Qt::Horizontal);  // the run form's units show
    } else {
        addDockWidget(Qt::LeftDockWidgetArea, project);
        addDockWidget(Qt::RightDockWidgetArea, props);
        splitDockWidget(props, runDock_, Qt::Vertical);
        resizeDocks({project, props}, {width * 3 / 20, width / 5}, Qt::Horizontal);
        resizeDocks({props, runDock_}, {height() / 4, height() * 3 / 4}, Qt::Vertical);
    }
}

void LabWindow::buildHelpMenu() {
    auto* help = menuBar()->addMenu(tr("&Help"));
    auto* keys = help->addAction(tr("&Keyboard shortcuts"), this, [this] {
        openTab(tr("Keyboard shortcuts"), [this] {
            const auto list = keyboardShortcuts();
            auto* table = new QTableWidget(static_cast<int>(list.size()), 2);
            table->setObjectName("ShortcutTable");
            table->setHorizontalHeaderLabels({tr("Key"), tr("Action")});
            table->horizontalHeader()->setStretchLastSection(true);
            table->verticalHeader()->hide();
            table->setEditTriggers(QAbstractItemView::NoEditTriggers);
            for (int r = 0; r < table->rowCount(); ++r) {
                table->setItem(r, 0, new QTableWidgetItem(list[r].first));
                table->setItem(r, 1, new QTableWidgetItem(list[r].second));
            }
            table->resizeColumnToContents(0);
            return table;
        });
    });
    keys->setObjectName("KeyboardShortcuts");
    keys->setShortcut(QKeySequence(Qt::Key_F1));
    help->addAction(tr("&About FlutterLab"), this, [this] {
        openTab(tr("About FlutterLab"), [this] {
            auto* label = new QLabel(aboutText());
            label->setObjectName("AboutText");
            label->setWordWrap(true);
            label->setTextFormat(Qt::PlainText);
            label->setAlignment(Qt::AlignTop | Qt::AlignLeft);
            label->setTextInteractionFlags(Qt::TextSelectableByMouse);
            label->setMargin(16);
            return label;
        });
    });
}

QString LabWindow::aboutText() const {
    const QString schema =
        session_->isOpen() ? tr("Database: %1, schema version %2 (this program writes version %3).")
                                 .arg(session_->path())
                                 .arg(session_->database().schemaVersion())
                                 .arg(db::kLatestSchemaVersion)
                           : tr("No database open (this program writes schema version %1).")
                                 .arg(db::kLatestSchemaVersion);
    return tr("FlutterLab %1 (git %2)\n"
              "Aeroelastic test lab notebook and analysis of composite wings for flutter "
              "(the model of Dunn, MIT 1989).\n\n%3\n\n"
              "Data provenance:\n"
              "• Airfoil frames: NACA 0012 in pitch, McAlister, Pucci, McCroskey & Carr, NASA "
              "TM-84245 Vol. 2 (1982), digitised by dos Santos & Marques (J. Fluids Struct. 106, "
              "2021).\n"
              "• Specimens: the thesis' ten specimens (chapter III). Materials: AS4/3501-6 "
              "literature nominal values; the HD-300 foam is an assumed placeholder.\n"
              "• The demo W-0290 campaign comes from the simulated test rig: simulated, never "
              "data. Every record says whether it is simulated (Properties).")
        .arg(kVersion, kGitHash, schema);
}

LabWindow::~LabWindow() {
    undoStack().disconnect(this);  // the stack clears itself when the window's children go
}

void LabWindow::buildReportExport() {
    reportJob_ = new ReportExportJob(this);
    reportPanel_ = new ReportExportPanel();
    reportDock_ = new QDockWidget(tr("Export report"), this);
    reportDock_->setObjectName("ReportExportDock");
    reportDock_->setWidget(reportPanel_);
    addDockWidget(Qt::RightDockWidgetArea, reportDock_);
    reportDock_->hide();
    if (QMenu* view = menuBar()->findChild<QMenu*>("ViewMenu"))
        view->addAction(reportDock_->toggleViewAction());
    reportProgress_ = new QProgressBar();
    reportProgress_->setObjectName("reportProgress");
    reportProgress_->setRange(0, 1000);
    reportProgress_->setMaximumWidth(220);
    reportProgress_->hide();
    reportCancel_ = new QPushButton(tr("Cancel report"));
    reportCancel_->hide();
    statusBar()->addPermanentWidget(reportProgress_);
    statusBar()->addPermanentWidget(reportCancel_);
    connect(reportCancel_, &QPushButton::clicked, reportJob_, [this] { reportJob_->cancel(); });
    connect(this, &MainWindow::exportReportRequested, this, [this] {
        reportPanel_->setSelection(selectedReportSelection());
        reportDock_->show();
        reportDock_->raise();
    });
    connect(projectTree().selectionModel(), &QItemSelectionModel::currentChanged, this,
            [this] { reportPanel_->setSelection(selectedReportSelection()); });
    connect(reportPanel_, &ReportExportPanel::exportRequested, this,
            [this](const ReportSelection& sel, ReportFormat f, const QString& path) {
                exportReport(sel, f, path);
            });
    connect(reportJob_, &ReportExportJob::started, this, [this](const QString& what) {
        reportProgress_->setValue(0);
        reportProgress_->show();
        reportCancel_->show();
        reportPanel_->setBusy(true);
        statusBar()->showMessage(tr("Writing the %1…").arg(what));
    });
    connect(reportJob_, &ReportExportJob::progress, this, [this](double f, const QString& m) {
        reportProgress_->setValue(static_cast<int>(f * 1000));
        reportProgress_->setFormat(m);
    });
    connect(reportJob_, &ReportExportJob::finished, this,
            [this](bool ok, const QStringList& files, const QString& e) {
                reportProgress_->hide();
                reportCancel_->hide();
                reportPanel_->setBusy(false);
                const QString text = ok ? tr("Report written: %1").arg(files.join(", "))
                                        : tr("Report not written: %1").arg(e);
                reportPanel_->setResult(text);
                reportPanel_->setWritten(ok && !files.isEmpty() ? files.first() : QString());
                statusBar()->showMessage(text, 15000);
                if (ok) lastingStatus_ = text;
            });
}

std::optional<ReportSelection> LabWindow::selectedReportSelection() const {
    if (!session_->isOpen()) return std::nullopt;
    auto& tree = const_cast<LabWindow*>(this)->projectTree();
    for (QModelIndex i = tree.currentIndex(); i.isValid(); i = i.parent()) {
        const NodeKind k = ProjectTreeModel::kind(i);
        if (k == NodeKind::TestSeries)
            if (const auto s = db::SeriesRepository(session_->database().connection())
                                   .find(ProjectTreeModel::id(i)))
                return ReportSelection{ReportScope::Series, QString::fromStdString(s->name)};
        if (k == NodeKind::Run) continue;  // its series is the parent
        if (k == NodeKind::Specimen) break;
    }
    const std::string code = selectedSpecimenCode();
    if (code.empty()) return std::nullopt;
    return ReportSelection{ReportScope::Specimen, QString::fromStdString(code)};
}

bool LabWindow::exportReport(const ReportSelection& selection, ReportFormat format,
                             const QString& path, QString* error) {
    QString e;
    if (!session_->isOpen()) e = tr("no database is open");
    ReportContext context;
    context.date = QDate::currentDate().toString(Qt::ISODate);
    context.databaseLabel = QFileInfo(session_->path()).fileName();
    if (e.isEmpty() && reportJob_->start(session_->path(), selection, format, path, context, &e))
        return true;
    statusBar()->showMessage(tr("Report not written: %1").arg(e), 10000);
    reportPanel_->setResult(tr("Report not written: %1").arg(e));
    if (error) *error = e;
    return false;
}

void LabWindow::predict(const QString& owner, PredictionRequest request, ViewUpdate update) {
    pendingViews_[owner] = std::move(update);  // before start: a cache hit finishes inside it
    runner_->start(owner, request.kind, request.key, std::move(request.job));
}

void LabWindow::buildLabMenu() {
    auto* lab = menuBar()->addMenu(tr("&Lab"));
    const std::pair<QString, EditorKind> items[] = {
        {tr("New &material"), EditorKind::Material},
        {tr("New &specimen"), EditorKind::Specimen},
        {tr("New strain &gauge"), EditorKind::StrainGauge},
        {tr("New s&tatic test"), EditorKind::StaticTest},
        {tr("New &vibration test"), EditorKind::VibrationTest},
        {tr("New test s&eries"), EditorKind::TestSeries}};
    for (const auto& [text, kind] : items) {
        const EditorKind k = kind;
        lab->addAction(text, this, [this, k] { openEditor(k); });
    }
    lab->addSeparator();
    // The entity selected in the tree, in its editor (save = update, undoable).
    auto* edit = lab->addAction(tr("&Edit selected"), this, [this] {
        const QModelIndex i = projectTree().currentIndex();
        editEntity(ProjectTreeModel::kind(i), ProjectTreeModel::id(i));
    });
    edit->setObjectName("EditSelected");
    edit->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    // Several series in one set of plots: chosen in a tab, or starting from a series in the tree.
    if (QMenu* view = menuBar()->findChild<QMenu*>("ViewMenu"))
        view->addAction(tr("&Overlay series…"), this, [this] { openOverlayChooser(); })
            ->setObjectName("OverlaySeries");
    projectTree().setContextMenuPolicy(Qt::CustomContextMenu);
    connect(&projectTree(), &QWidget::customContextMenuRequested, this, [this](const QPoint& at) {
        const QModelIndex i = projectTree().indexAt(at);
        if (ProjectTreeModel::kind(i) != NodeKind::TestSeries) return;
        QMenu menu;
        menu.addAction(tr("Overlay with other series…"), this,
                       [this, id = ProjectTreeModel::id(i)] {
                           if (auto* chooser = openOverlayChooser()) chooser->setChecked({id});
                       });
        menu.exec(projectTree().viewport()->mapToGlobal(at));
    });
}

OverlayChooser* LabWindow::openOverlayChooser() {
    return qobject_cast<OverlayChooser*>(openTab(tr("Overlay series"), [this] {
        auto* chooser = new OverlayChooser(*session_);
        connect(chooser, &OverlayChooser::overlayRequested, this, [this](const QList<qint64>& ids) {
            openOverlay({ids.begin(), ids.end()});
        });
        return chooser;
    }));
}

OverlayView* LabWindow::openOverlay(const std::vector<qint64>& ids) {
    if (!session_->isOpen()) return nullptr;
    try {
        QStringList names;
        for (qint64 id : ids)
            if (const auto s = db::SeriesRepository(session_->database().connection()).find(id))
                names << QString::fromStdString(s->name);
        return qobject_cast<OverlayView*>(openTab(
            overlayTitle(names), [&] { return new OverlayView(*session_, *runner_, ids); }));
    } catch (const std::exception& e) {
        statusBar()->showMessage(tr("Cannot overlay them: %1").arg(e.what()), 10000);
        return nullptr;
    }
}

bool LabWindow::openDatabase(const QString& path, bool create, QString* error) {
    if (!settleRunningRuns(tr("open %1").arg(QFileInfo(path).fileName()))) {
        if (error) *error = tr("cancelled: a run is still running");
        return false;
    }
    QString e;
    const bool ok = session_->open(path, create, &e);
    if (ok) {
        // A server database is remembered by its connection string (never holding a password:
        // the opening refuses one), a file by its absolute path.
        QSettings().setValue("lastDatabase", db::isServerTarget(path.toStdString())
                                                 ? path
                                                 : QFileInfo(path).absoluteFilePath());
        openNotice_ = interruptedNotice();
        lastingStatus_ = openNotice_.isEmpty() ? tr("Opened %1").arg(path) : openNotice_;
        statusBar()->showMessage(lastingStatus_, openNotice_.isEmpty() ? 4000 : 60000);
    } else {
        statusBar()->showMessage(
            tr("Could not open %1: %2")
                .arg(QString::fromStdString(db::printableTarget(path.toStdString())), e),
            10000);
    }
    if (error) *error = e;
    return ok;
}

namespace {
// "run 3 of series 'SIMULATED W-0290 root angle 2 deg'": how the window names a run in messages.
QString runName(db::Connection& c, const lab::WindTunnelRun& r) {
    const auto s = db::SeriesRepository(c).find(r.seriesId);
    return LabWindow::tr("run %1 of series '%2'")
        .arg(r.sequence)
        .arg(s ? QString::fromStdString(s->name) : QString("?"));
}
}  // namespace

LabWindow::RunningRunsChoice
LabWindow::askAboutRunningRuns(const QStringList& runs, const QString& occasion, QString* reason) {
    if (runningQuestion_) return runningQuestion_(runs, reason);
    QMessageBox box(
        QMessageBox::Question, tr("Runs still running"),
        tr("Before you %1: %2 still running. Complete or abort?").arg(occasion, runs.join(", ")),
        QMessageBox::NoButton, this);
    auto* complete = box.addButton(tr("Complete"), QMessageBox::AcceptRole);
    auto* abort = box.addButton(tr("Abort…"), QMessageBox::DestructiveRole);
    box.addButton(QMessageBox::Cancel);
    box.exec();
    if (box.clickedButton() == complete) return RunningRunsChoice::Complete;
    if (box.clickedButton() != abort) return RunningRunsChoice::Cancel;
    bool ok = false;
    *reason = QInputDialog::getText(this, tr("Abort runs"), tr("Abort reason:"), QLineEdit::Normal,
                                    tr("stopped when the session ended"), &ok);
    return ok ? RunningRunsChoice::Abort : RunningRunsChoice::Cancel;
}

bool LabWindow::settleRunningRuns(const QString& occasion) {
    if (!session_->isOpen()) return true;
    auto& c = session_->database().connection();
    db::RunRepository repo(c);
    const auto runs = repo.runningOwnedBy(db::processOwner());
    if (runs.empty()) return true;
    // No modal question from a window that is not on screen (headless paths, tests): the runs
    // stay running, as a crash would leave them (the next opening marks them interrupted).
    if (!runningQuestion_ && !isVisible()) return true;
    QStringList names;
    for (const auto& r : runs) names << runName(c, r);
    QString reason;
    const auto choice = askAboutRunningRuns(names, occasion, &reason);
    if (choice == RunningRunsChoice::Cancel) return false;
    try {
        db::Transaction t(c);
        for (auto r : runs) {  // each through the run's rules (validate) and the repository
            r.status = choice == RunningRunsChoice::Complete ? lab::RunStatus::Complete
                                                             : lab::RunStatus::Aborted;
            r.endedAt = lab::nowIso();
            if (choice == RunningRunsChoice::Abort)
                r.abortReason = reason.trimmed().isEmpty() ? "stopped when the session ended"
                                                           : reason.trimmed().toStdString();
            repo.update(r);
        }
        t.commit();
    } catch (const std::exception& e) {
        statusBar()->showMessage(tr("Runs not finished: %1").arg(e.what()), 15000);
        return false;  // nothing lost: the runs stay running, the window stays
    }
    undoStack().clear();  // the runs' commands no longer describe the stored runs
    session_->notifyChanged();
    return true;
}

void LabWindow::closeEvent(QCloseEvent* event) {
    if (!settleRunningRuns(tr("quit"))) {
        event->ignore();
        return;
    }
    MainWindow::closeEvent(event);
}

// Runs a process that ended left `running`, marked aborted ("interrupted") on opening
// (db::RunRepository::abortInterrupted): named by series and sequence; empty when none.
QString LabWindow::interruptedNotice() {
    if (!session_->isOpen()) return {};
    const auto& ids = session_->database().interruptedRunIds();
    if (ids.empty()) return {};
    auto& c = session_->database().connection();
    QStringList runs;
    for (auto id : ids)
        if (const auto r = db::RunRepository(c).find(id)) runs << runName(c, *r);
    return tr("%n run(s) left running by a program that ended were marked aborted "
              "(interrupted): %1",
              nullptr, static_cast<int>(ids.size()))
        .arg(runs.join(", "));
}

QString withDatabaseSuffix(const QString& path) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    return suffix == "flab" || suffix == "sqlite" ? path : path + ".flab";
}

bool LabWindow::saveCopy(const QString& typed, QString* error) {
    const QString path = withDatabaseSuffix(typed);
    QString e;
    if (!session_->isOpen())
        e = tr("no database is open");
    else
        try {
            db::saveCopy(session_->database(), path.toStdString());
        } catch (const std::exception& x) {
            e = QString::fromStdString(x.what());
        }
    if (e.isEmpty())
        statusBar()->showMessage(lastingStatus_ = tr("Copy saved: %1").arg(path), 6000);
    else
        statusBar()->showMessage(tr("Copy not saved: %1").arg(e), 10000);
    if (error) *error = e;
    return e.isEmpty();
}

bool LabWindow::openInitialDatabase(QString* error) {
    const QString last = QSettings().value("lastDatabase").toString();
    if (!last.isEmpty() && db::isOpenableTarget(last.toStdString()) && openDatabase(last, false))
        return true;
    QString e;
    const bool ok = session_->openDemo(&e);
    if (ok)
        QSettings().setValue("lastDatabase", session_->path());
    else
        statusBar()->showMessage(tr("Could not open the demo database: %1").arg(e), 10000);
    if (error) *error = e;
    return ok;
}

void LabWindow::reload() {
    if (!session_->isOpen()) return setSnapshot({});
    try {  // the tree keeps its expansion, selection and scroll position (MainWindow)
        setSnapshot(loadSnapshot(session_->database()));
    } catch (const std::exception& e) {
        statusBar()->showMessage(tr("Could not read the database: %1").arg(e.what()), 10000);
    }
}

std::string LabWindow::selectedSpecimenCode() const {
    if (!session_->isOpen()) return {};
    for (QModelIndex i = const_cast<LabWindow*>(this)->projectTree().currentIndex(); i.isValid();
         i = i.parent())
        if (ProjectTreeModel::kind(i) == NodeKind::Specimen) {
            db::SpecimenRepository repo(session_->database().connection());
            for (const auto& s : repo.all())
                if (repo.idOf(s.code) == ProjectTreeModel::id(i)) return s.code;
        }
    return {};
}

EntityEditor* LabWindow::openEditor(EditorKind kind, const std::string& specimenCode) {
    const std::string code = !editorNeedsSpecimen(kind) ? std::string()
                             : specimenCode.empty()     ? selectedSpecimenCode()
                                                        : specimenCode;
    if (editorNeedsSpecimen(kind) && code.empty()) {
        statusBar()->showMessage(tr("Select a specimen in the project tree first"), 6000);
        return nullptr;
    }
    return qobject_cast<EntityEditor*>(openTab(
        editorTitle(kind, code), [&] { return makeEditor(kind, *session_, undoStack(), code); }));
}

EntityEditor* LabWindow::editEntity(NodeKind kind, qint64 id) {
    if (!session_->isOpen()) return nullptr;
    auto& c = session_->database().connection();
    try {
        std::optional<EntityRecord> record;
        EditorKind ek = EditorKind::Material;
        std::string code, title;
        switch (kind) {
        case NodeKind::Material: {
            const std::string name = materialName(session_->database(), id);
            db::MaterialRepository repo(c);
            if (auto p = repo.findPly(name))
                record = *p;
            else if (auto f = repo.findIsotropic(name))
                record = *f;
            title = "material " + name;
            break;
        }
        case NodeKind::Specimen: {
            db::SpecimenRepository repo(c);
            for (const auto& sp : repo.all())
                if (repo.idOf(sp.code) == id) record = sp, code = sp.code;
            ek = EditorKind::Specimen, title = "specimen " + code;
            break;
        }
        case NodeKind::StaticTest:
            if (auto t = db::StaticTestRepository(c).find(id))
                record = *t, code = t->specimenCode, title = "static test " + t->label;
            ek = EditorKind::StaticTest;
            break;
        case NodeKind::VibrationTest:
            if (auto v = db::VibrationRepository(c).find(id))
                record = *v, code = v->specimenCode, title = "vibration test " + v->date;
            ek = EditorKind::VibrationTest;
            break;
        case NodeKind::TestSeries:
            if (auto t = db::SeriesRepository(c).find(id))
                record = *t, code = t->specimenCode, title = "series " + t->name;
            ek = EditorKind::TestSeries;
            break;
        case NodeKind::StrainGauge:
            if (auto g = db::GaugeRepository(c).find(id))
                record = *g, code = g->specimenCode, title = "gauge " + g->serial;
            ek = EditorKind::StrainGauge;
            break;
        default: break;
        }
        if (!record) {
            statusBar()->showMessage(tr("Nothing to edit there"), 6000);
            return nullptr;
        }
        const QString tabTitle = tr("Edit %1 (%2)").arg(QString::fromStdString(title)).arg(id);
        return qobject_cast<EntityEditor*>(openTab(tabTitle, [&]() -> QWidget* {
            auto* e = makeEditor(ek, *session_, undoStack(), code);
            e->edit(*record);
            return e;
        }));
    } catch (const std::exception& e) {
        statusBar()->showMessage(tr("Cannot edit it: %1").arg(e.what()), 10000);
        return nullptr;
    }
}

namespace {
// The vibration tab: the frequencies table over the node-line plot.
QWidget* newVibrationView() {
    auto* split = new QSplitter(Qt::Vertical);
    auto* table = new QTableWidget(0, 3);
    table->setObjectName("FrequencyTable");
    table->setHorizontalHeaderLabels(
        {LabWindow::tr("Mode"), LabWindow::tr("Measured [Hz]"), LabWindow::tr("Predicted [Hz]")});
    table->horizontalHeader()->setStretchLastSection(true);
    split->addWidget(table);
    split->addWidget(new PlotView(PlotSpec{}));
    split->setStretchFactor(1, 3);
    return split;
}
void showVibration(QWidget* view, const VibrationPlots& p) {
    if (!view) return;
    if (auto* table = view->findChild<QTableWidget*>("FrequencyTable")) {
        table->setRowCount(static_cast<int>(p.frequencyRows.size()));
        for (int r = 0; r < table->rowCount(); ++r)
            for (int c = 0; c < 3; ++c)
                table->setItem(r, c, new QTableWidgetItem(p.frequencyRows[r].value(c)));
    }
    if (auto* plot = view->findChild<PlotView*>()) plot->setSpec(p.nodeLines);
}
}  // namespace

SeriesView* LabWindow::openSeries(qint64 id) {
    if (!session_->isOpen()) return nullptr;
    const auto series = db::SeriesRepository(session_->database().connection()).find(id);
    if (!series) return nullptr;
    auto* view = qobject_cast<SeriesView*>(
        openTab(tr("Series %1").arg(QString::fromStdString(series->name)), [&] {
            auto* v = new SeriesView(*session_, undoStack(), *runner_, id);
            QWidget* controls = v->detachControls();  // into the Run log dock
            controls->setProperty("seriesId", static_cast<qlonglong>(id));
            runStack_->addWidget(controls);
            return v;
        }));
    if (view) {
        for (int i = 1; i < runStack_->count(); ++i)
            if (runStack_->widget(i)->property("seriesId").toLongLong() == id)
                runStack_->setCurrentIndex(i);
        runDock_->show();
        runDock_->raise();
    }
    return view;
}

QWidget* LabWindow::openEntity(NodeKind kind, qint64 id) {
    if (!session_->isOpen()) return nullptr;
    auto& d = session_->database();
    try {
        switch (kind) {
        case NodeKind::StaticTest: {  // measured now, the model curves from the runner
            const auto p = staticTestPlots(d, id);
            openPlot(p.momentTwist.title, p.momentTwist);
            PlotView* view = openPlot(p.loadDeflection.title, p.loadDeflection);
            predict(QString("static:%1").arg(id), staticTestPrediction(d, id),
                    [this, id](const Json* r, const QString& st) {
                        const auto q = staticTestPlots(session_->database(), id, r, st);
                        for (const PlotSpec* s : {&q.loadDeflection, &q.momentTwist})
                            if (auto* v = qobject_cast<PlotView*>(tabWidget(s->title)))
                                v->setSpec(*s);
                    });
            return view;
        }
        case NodeKind::VibrationTest: {
            const auto p = vibrationTestPlots(d, id);
            QWidget* view = openTab(p.nodeLines.title, newVibrationView);
            showVibration(view, p);
            predict(QString("vibration:%1").arg(id), vibrationTestPrediction(d, id),
                    [this, id](const Json* r, const QString& st) {
                        const auto q = vibrationTestPlots(session_->database(), id, r, st);
                        showVibration(tabWidget(q.nodeLines.title), q);
                    });
            return view;
        }
        case NodeKind::AirfoilFrame: {
            const std::string name = frameName(d, id);
            const auto spec = airfoilFramePlot(d, name);
            PlotView* view = openPlot(spec.title, spec);
            predict(QString("frame:%1").arg(id), airfoilFramePrediction(d, name),
                    [this, name](const Json* r, const QString& st) {
                        const auto q = airfoilFramePlot(session_->database(), name, r, st);
                        if (auto* v = qobject_cast<PlotView*>(tabWidget(q.title))) v->setSpec(q);
                    });
            return view;
        }
        case NodeKind::TestSeries: return openSeries(id);
        case NodeKind::Calibration:
            return openTab(tr("Calibration version %1").arg(id),
                           [&] { return new CalibrationView(d, id); });
        case NodeKind::Run: {  // its series, and its stored time history when it has one
            const QModelIndex run = projectModel().find(NodeKind::Run, id);
            QWidget* series =
                run.isValid() ? openSeries(ProjectTreeModel::id(run.parent())) : nullptr;
            if (!run.isValid() || db::TimeHistoryRepository(d.connection()).channels(id).empty())
                return series;
            return openTab(
                tr("Time history of %1").arg(run.data(ProjectTreeModel::NameRole).toString()),
                [&] { return new TimeHistoryView(d, id); });
        }
        default: return nullptr;
        }
    } catch (const std::exception& e) {
        statusBar()->showMessage(tr("Cannot show it: %1").arg(e.what()), 10000);
        return nullptr;
    }
}

}  // namespace flutter::ui
