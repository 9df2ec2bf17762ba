// RunsGrid::paste: rows from a spreadsheet as new runs of the series, all or none.
#include "core/lab/LabVocabulary.h"
#include "db/RunRepository.h"
#include "ui/data/CreateCommand.h"
#include "ui/data/DatabaseSession.h"
#include "ui/editors/RunLogForm.h"
#include "ui/views/RunsGrid.h"
#include "ui/views/RunsGridModel.h"

#include <QLabel>
#include <QMap>
#include <QUndoStack>
#include <algorithm>

namespace flutter::ui {
namespace {

struct PastedRow {
    lab::WindTunnelRun run;
    QMap<int, QString> typed;  // grid column -> the cell as pasted
};

// A refused row, in the words the grid shows (row, column, value, rule).
struct Refused {
    QString message;
};

QString refusalOf(int row, const InputError& e, const PastedRow& r) {
    const int column = runColumnOf(e);
    if (column < 0)
        return RunsGrid::tr("Not pasted: row %1: %2")
            .arg(row)
            .arg(QString::fromStdString(e.what()));
    const QString value =
        r.typed.contains(column) ? r.typed.value(column) : QString::fromStdString(e.value());
    return RunsGrid::tr("Not pasted: row %1, column %2, value %3: %4. Nothing was stored.")
        .arg(row)
        .arg(runColumns()[column].header, value.isEmpty() ? RunsGrid::tr("(empty)") : value,
             QString::fromStdString(e.rule()));
}

QStringList cells(const QString& line) {
    QStringList out = line.split('\t');
    for (QString& c : out) c = c.trimmed();
    return out;
}

// The grid column of each pasted column: by title when the first line is a header row (every
// non-empty cell is a column title), else the grid's own order. `header` says which.
std::vector<int> columnMap(const QStringList& first, bool* header) {
    const auto& cols = runColumns();
    std::vector<int> byTitle;
    bool all = true;
    for (const QString& cell : first) {
        int found = -1;
        for (int i = 0; i < static_cast<int>(cols.size()); ++i)
            if (cell.compare(cols[i].header, Qt::CaseInsensitive) == 0) found = i;
        if (found < 0 && !cell.isEmpty()) all = false;
        byTitle.push_back(found);
    }
    *header = all;
    if (all) return byTitle;
    std::vector<int> inOrder;
    for (int i = 0; i < first.size(); ++i)
        inOrder.push_back(i < static_cast<int>(cols.size()) ? i : -1);
    return inOrder;
}

// Reads one pasted row into a run; throws Refused. A pasted run is complete unless its
// Status says otherwise, starts now unless Started says when, ends when it started; its
// bridge readings give its tip values as in the run form (convertBridgeReadings).
PastedRow readRow(db::Connection& c, const QStringList& line, const std::vector<int>& map, int row,
                  std::int64_t seriesId, int sequence) {
    PastedRow r;
    r.run.seriesId = seriesId;
    r.run.status = lab::RunStatus::Complete;
    const auto& cols = runColumns();
    for (int j = 0; j < line.size() && j < static_cast<int>(map.size()); ++j)
        if (map[j] >= 0 && cols[map[j]].read) r.typed[map[j]] = line[j];
    try {
        for (auto it = r.typed.cbegin(); it != r.typed.cend(); ++it)
            cols[it.key()].read(r.run, it.value());
        r.run.sequence = sequence;
        if (r.run.startedAt.empty()) r.run.startedAt = lab::nowIso();
        const bool statusGiven = std::any_of(r.typed.keyBegin(), r.typed.keyEnd(),
                                             [&](int c) { return cols[c].match == "status"; });
        if (!statusGiven && r.run.endedAt.empty()) r.run.endedAt = r.run.startedAt;
        convertBridgeReadings(c, r.run);
        r.run.validate();
    } catch (const InputError& e) {
        throw Refused{refusalOf(row, e, r)};
    }
    return r;
}

}  // namespace

bool RunsGrid::paste(const QString& tsv) {
    if (!session_.isOpen()) return false;
    QStringList lines;
    for (QString l : tsv.split('\n')) {
        l.remove('\r');
        if (!l.trimmed().isEmpty()) lines << l;
    }
    if (lines.isEmpty()) return say(tr("Nothing to paste."), true), false;
    bool header = false;
    const std::vector<int> map = columnMap(cells(lines.first()), &header);
    if (header) lines.removeFirst();
    auto& c = session_.database().connection();
    std::vector<lab::WindTunnelRun> stored;
    try {
        db::RunRepository repo(c);
        int sequence = 0;
        for (const auto& r : repo.forSeries(seriesId_)) sequence = std::max(sequence, r.sequence);
        db::Transaction t(c);
        for (int i = 0; i < lines.size(); ++i) {
            PastedRow p = readRow(c, cells(lines[i]), map, i + 1, seriesId_, sequence + i + 1);
            try {
                p.run.id = repo.insert(p.run);
            } catch (const InputError& e) {
                throw Refused{refusalOf(i + 1, e, p)};
            }
            stored.push_back(p.run);
        }
        t.commit();
    } catch (const Refused& r) {
        say(r.message, true);
        return false;
    } catch (const std::exception& e) {
        say(tr("Not pasted: %1. Nothing was stored.").arg(e.what()), true);
        return false;
    }
    auto* group = new QUndoCommand(tr("paste %n run(s)", nullptr, int(stored.size())));
    for (const auto& r : stored)
        new CreateCommand(session_, r, tr("log run %1").arg(r.sequence), group);
    undo_.push(group);
    session_.notifyChanged();
    say(tr("%n run(s) pasted.", nullptr, int(stored.size())), false);
    return true;
}

}  // namespace flutter::ui
