#pragma once
// Run logging for a tunnel session (docs/ui/application.md, Run logging). A run in a few
// keystrokes: velocity [m/s] or the alcohol manometer reading [in] (core/calibration/Manometer.h,
// air at the stated temperature and pressure), root angle [deg], mean and oscillation bridge
// readings (converted with the specimen's current calibrations when there are any) or tip values
// typed in mm/deg directly, or a time-history CSV reduced on the spot (core/signal Reduction:
// bending/torsion channels), flutter observed, notes. Ctrl+Return saves it at once as `running`;
// Complete and Abort (with a reason) finish it explicitly. Every write is undoable (CreateCommand,
// RunUpdateCommand) and the session's changed() makes the series plot redraw.
#include "core/lab/LabRecords.h"
#include "db/Connection.h"
#include "ui/editors/EntityForm.h"

#include <QUndoStack>

class QPushButton;

namespace flutter::ui {

class DatabaseSession;

// Bridge readings -> tip values with the specimen's current calibrations (y = slope x +
// intercept; amplitudes |slope| x), where the run has a reading and not the tip value, and the
// versions used recorded on the run. The one rule of the run form and the runs grid's paste.
void convertBridgeReadings(db::Connection& c, lab::WindTunnelRun& run);

class RunLogForm : public EntityForm {
    Q_OBJECT
public:
    RunLogForm(DatabaseSession& session, QUndoStack& undo, std::int64_t seriesId,
               QWidget* parent = nullptr);

    std::int64_t seriesId() const { return seriesId_; }
    std::int64_t currentRunId() const { return current_; }  // the run saved last (0: none)

    bool saveRunning();  // a new run, status running; false (and messages) when invalid
    bool complete();     // the current run -> complete
    bool abort(const QString& reason);
    // Reads the form into a run record (SI); throws InputError.
    lab::WindTunnelRun readRun() const;

signals:
    void runSaved(qint64 id);

private:
    void prefillConstant();
    void followUndo(int undoIndex);
    int messageIndex_ = -1;  // the undo index the form's message describes
    bool finish(lab::RunStatus status, const QString& reason);
    DatabaseSession& session_;
    QUndoStack& undo_;
    std::int64_t seriesId_;
    std::int64_t current_ = 0;
    QPushButton* completeButton_ = nullptr;
    QPushButton* abortButton_ = nullptr;
};

}  // namespace flutter::ui
