#pragma once
// The runs of one test series as a table (docs/ui/application.md, Runs grid): every stored
// field of a run, one column each, in the lab's units (m/s, deg, mm, °C, kPa, Hz) with the
// precision the lab reads; status and provenance (measured / simulated) columns. The text a
// cell shows is the text it copies and the text it reads back (parse), so a copied row pastes.
// Sorting goes by Qt::UserRole (the number, not its text).
#include "core/common/Error.h"
#include "core/lab/RunRecords.h"

#include <QAbstractTableModel>
#include <QStringList>
#include <functional>
#include <vector>

namespace flutter::ui {

// How the grid sizes a column (RunsGrid): to its header and cells; a timestamp column to a
// whole ISO time even before a run has one; free text to its cells up to a cap, elided beyond
// it with the whole text in the cell's tooltip.
enum class RunColumnWidth { Contents, Timestamp, FreeText };

struct RunColumn {
    QString header;  // "Velocity [m/s]": the title, the copied header and the pasted one
    QString match;   // the words a run's InputError field ends with ("velocity")
    std::function<QString(const lab::WindTunnelRun&)> show;
    // Reads the typed text into the run (lab units -> SI); InputError(match, text, rule) when
    // it is no value of that kind. Null: the column cannot be typed (sequence, calibrations).
    std::function<void(lab::WindTunnelRun&, const QString&)> read;
    std::function<QVariant(const lab::WindTunnelRun&)> sortKey;  // null: the shown text
    RunColumnWidth width = RunColumnWidth::Contents;
};

// The grid's columns, in order.
const std::vector<RunColumn>& runColumns();
// The column an InputError names (longest `match` at the end of its field, else inside it);
// -1 when none.
int runColumnOf(const InputError& e);

class RunsGridModel : public QAbstractTableModel {
    Q_OBJECT
public:
    explicit RunsGridModel(QObject* parent = nullptr);

    void setRuns(std::vector<lab::WindTunnelRun> runs);
    const std::vector<lab::WindTunnelRun>& runs() const { return runs_; }
    int rowOf(qint64 runId) const;  // -1 when not shown

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation o, int role) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    // An edit: the run with that cell read in, handed to editRequested (the grid validates and
    // writes it through the repository and the undo stack); false — nothing changes here.
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;

signals:
    void editRequested(int row, int column, const QString& typed);

private:
    std::vector<lab::WindTunnelRun> runs_;
};

}  // namespace flutter::ui
