#pragma once
// The runs grid of a test series (docs/ui/application.md, Runs grid): a sortable table of its
// runs (RunsGridModel behind a QSortFilterProxyModel), every stored field in the lab's units.
//  - An edit is read in lab units, judged by the run's validate() and the repository in one
//    transaction, and pushed as a named command ("edit run 3: Velocity [m/s]"); a refusal is
//    shown under the grid (row, column, value, rule) and writes nothing.
//  - Ctrl+C copies the selected rows as tab-separated text with a header row (the cells as
//    shown). Ctrl+V pastes rows from a spreadsheet as new runs: tab-separated, the header row
//    optional (with it, the columns go by their titles; without, in the grid's order), every
//    row validated; all rows in one transaction or none, one undo command ("paste 3 runs").
//    A pasted run gets the next sequence number; without a Started cell it starts now, and
//    without a Status it is complete (a row from a notebook is a run done), ending when it
//    started; bridge readings give tip values with the specimen's current calibrations, as
//    in the run form.
//  - Selection API for the plots: runsSelected(ids) when the selection changes; selectRun(id)
//    selects and shows that row without emitting runsSelected.
#include <QSet>
#include <QVector>
#include <QWidget>
#include <cstdint>

class QLabel;
class QSortFilterProxyModel;
class QTableView;
class QUndoStack;

namespace flutter::ui {

class DatabaseSession;
class RunsGridModel;

class RunsGrid : public QWidget {
    Q_OBJECT
public:
    RunsGrid(DatabaseSession& session, QUndoStack& undo, std::int64_t seriesId,
             QWidget* parent = nullptr);

    QTableView& view() { return *view_; }
    RunsGridModel& model() { return *model_; }
    QSortFilterProxyModel& proxy() { return *proxy_; }
    QString message() const;  // the last refusal (or result); empty when none
    QVector<qint64> selectedRunIds() const;

    void reload();  // the series' runs from the database (keeps the selected runs)
    // Selected rows as tab-separated text: a header row, then one line per row, in the order
    // shown (sorted as the grid is).
    QString copySelection() const;
    // New runs from tab-separated text; false (nothing written, the reason under the grid)
    // when a row is refused.
    bool paste(const QString& tsv);
    // The cell (view row and column) typed as `text` through the repository; false on refusal.
    bool edit(int viewRow, int column, const QString& text);

public slots:
    void selectRun(qint64 runId);

signals:
    void runsSelected(const QVector<qint64>& runIds);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    bool editModelRow(int row, int column, const QString& text);
    void say(const QString& text, bool error);
    DatabaseSession& session_;
    QUndoStack& undo_;
    std::int64_t seriesId_;
    RunsGridModel* model_ = nullptr;
    QSortFilterProxyModel* proxy_ = nullptr;
    QTableView* view_ = nullptr;
    QLabel* message_ = nullptr;
    void fitColumns();
    QSet<int> userSized_;  // columns the user resized: reloads keep their widths
    bool sizing_ = false;  // fitColumns is resizing (not the user)
    bool quiet_ = false;   // selecting from selectRun or a reload: no runsSelected
};

}  // namespace flutter::ui
