#include "ui/views/RunsGrid.h"

#include "core/lab/LabVocabulary.h"
#include "db/RunRepository.h"
#include "ui/data/CreateCommand.h"
#include "ui/data/DatabaseSession.h"
#include "ui/views/RunsGridModel.h"

#include <QApplication>
#include <QClipboard>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QSet>
#include <QSortFilterProxyModel>
#include <QStyle>
#include <QTableView>
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>

namespace flutter::ui {
namespace {

// The refusal in the words the grid shows: where (row or run, column), the value as typed and
// the record's rule. `cell` is the typed text of the column the error names, when known.
QString refusal(const QString& where, const InputError& e, const QString& cell) {
    const int column = runColumnOf(e);
    if (column < 0) return QString("%1: %2").arg(where, QString::fromStdString(e.what()));
    const QString value = !cell.isNull() ? cell : QString::fromStdString(e.value());
    return RunsGrid::tr("%1, column %2, value %3: %4")
        .arg(where, runColumns()[column].header, value.isEmpty() ? RunsGrid::tr("(empty)") : value,
             QString::fromStdString(e.rule()));
}

}  // namespace

RunsGrid::RunsGrid(DatabaseSession& session, QUndoStack& undo, std::int64_t seriesId,
                   QWidget* parent)
    : QWidget(parent), session_(session), undo_(undo), seriesId_(seriesId) {
    setObjectName("RunsGrid");
    model_ = new RunsGridModel(this);
    proxy_ = new QSortFilterProxyModel(this);
    proxy_->setSourceModel(model_);
    proxy_->setSortRole(Qt::UserRole);
    view_ = new QTableView();
    view_->setObjectName("RunsTable");
    view_->setModel(proxy_);
    view_->setSortingEnabled(true);
    view_->sortByColumn(0, Qt::AscendingOrder);
    view_->setSelectionBehavior(QAbstractItemView::SelectRows);
    view_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    view_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                           QAbstractItemView::AnyKeyPressed);
    view_->verticalHeader()->hide();
    view_->verticalHeader()->setDefaultSectionSize(view_->fontMetrics().height() + 8);  // compact
    view_->horizontalHeader()->setSectionsMovable(false);
    view_->setTextElideMode(Qt::ElideRight);
    connect(view_->horizontalHeader(), &QHeaderView::sectionResized, this,
            [this](int column, int, int) {
                if (!sizing_) userSized_.insert(column);
            });
    message_ = new QLabel();
    message_->setObjectName("RunsGridMessage");
    message_->setWordWrap(true);
    message_->hide();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(view_, 1);
    layout->addWidget(message_);

    view_->installEventFilter(this);  // Ctrl+C / Ctrl+V: the grid's, not the cell's

    connect(model_, &RunsGridModel::editRequested, this,
            [this](int row, int column, const QString& t) { editModelRow(row, column, t); });
    connect(view_->selectionModel(), &QItemSelectionModel::selectionChanged, this, [this] {
        if (!quiet_) emit runsSelected(selectedRunIds());
    });
    connect(&session_, &DatabaseSession::changed, this, &RunsGrid::reload);
    connect(&undo_, &QUndoStack::indexChanged, this, [this] { say({}, false); });
    reload();
}

// The table view copies only its current cell on Ctrl+C and has no paste: the grid takes
// both keys (ShortcutOverride accepted, so no window action fires instead).
bool RunsGrid::eventFilter(QObject* watched, QEvent* event) {
    if (watched != view_ ||
        !(event->type() == QEvent::KeyPress || event->type() == QEvent::ShortcutOverride))
        return QWidget::eventFilter(watched, event);
    auto* key = static_cast<QKeyEvent*>(event);
    const bool copy = key->matches(QKeySequence::Copy), paste = key->matches(QKeySequence::Paste);
    if (!copy && !paste) return QWidget::eventFilter(watched, event);
    if (event->type() == QEvent::ShortcutOverride) {
        event->accept();
        return true;
    }
    if (copy) QApplication::clipboard()->setText(copySelection());
    if (paste) this->paste(QApplication::clipboard()->text());
    return true;
}

QString RunsGrid::message() const { return message_->text(); }

void RunsGrid::say(const QString& text, bool error) {
    message_->setText(text);
    message_->setStyleSheet(error ? "color: #b00020" : "color: #006400");
    message_->setVisible(!text.isEmpty());
}

QVector<qint64> RunsGrid::selectedRunIds() const {
    QVector<qint64> ids;
    auto rows = view_->selectionModel()->selectedRows();
    std::sort(rows.begin(), rows.end(), [](auto& a, auto& b) { return a.row() < b.row(); });
    for (const QModelIndex& i : rows) ids << i.data(Qt::UserRole + 1).toLongLong();
    return ids;
}

void RunsGrid::reload() {
    if (!session_.isOpen()) return;
    const QVector<qint64> selected = selectedRunIds();
    quiet_ = true;
    try {
        model_->setRuns(db::RunRepository(session_.database().connection()).forSeries(seriesId_));
    } catch (const std::exception& e) {
        say(QString::fromStdString(e.what()), true);
    }
    fitColumns();
    for (qint64 id : selected) {
        const int row = model_->rowOf(id);
        if (row < 0) continue;
        view_->selectionModel()->select(proxy_->mapFromSource(model_->index(row, 0)),
                                        QItemSelectionModel::Select | QItemSelectionModel::Rows);
    }
    quiet_ = false;
    if (selectedRunIds() != selected) emit runsSelected(selectedRunIds());  // a run went away
}

// Every column not resized by the user, to its header and its cells (RunColumnWidth): so
// every title is whole, a timestamp column is as wide as a full ISO time even while its runs
// are running, and free text stops at about 28 characters (elided, its tooltip whole).
void RunsGrid::fitColumns() {
    const QFontMetrics fm = view_->fontMetrics();
    const int pad = 2 * view_->style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, view_) +
                    view_->showGrid() + 8;
    const int stamp = fm.horizontalAdvance("2026-12-18T15:59:44.134Z") + pad;
    const int cap = fm.horizontalAdvance(QString(28, QChar('n'))) + pad;
    QHeaderView* header = view_->horizontalHeader();
    sizing_ = true;
    for (int c = 0; c < model_->columnCount(); ++c) {
        if (userSized_.contains(c)) continue;
        const int title = header->sectionSizeHint(c);
        // QTableView hides it; its base declares it public (the same virtual).
        int cells = static_cast<QAbstractItemView*>(view_)->sizeHintForColumn(c);
        switch (runColumns()[static_cast<size_t>(c)].width) {
        case RunColumnWidth::Contents: break;
        case RunColumnWidth::Timestamp: cells = std::max(cells, stamp); break;
        case RunColumnWidth::FreeText: cells = std::min(cells, cap); break;
        }
        header->resizeSection(c, std::max(title, cells));
    }
    sizing_ = false;
}

void RunsGrid::selectRun(qint64 runId) {
    const int row = model_->rowOf(runId);
    if (row < 0) return;
    const QModelIndex at = proxy_->mapFromSource(model_->index(row, 0));
    quiet_ = true;
    view_->selectionModel()->setCurrentIndex(at, QItemSelectionModel::ClearAndSelect |
                                                     QItemSelectionModel::Rows);
    view_->scrollTo(at);
    quiet_ = false;
}

QString RunsGrid::copySelection() const {
    const auto& cols = runColumns();
    QStringList header;
    for (const auto& c : cols) header << c.header;
    QStringList lines{header.join('\t')};
    auto rows = view_->selectionModel()->selectedRows();
    std::sort(rows.begin(), rows.end(), [](auto& a, auto& b) { return a.row() < b.row(); });
    for (const QModelIndex& r : rows) {
        QStringList cells;
        for (int c = 0; c < static_cast<int>(cols.size()); ++c)
            cells << proxy_->index(r.row(), c).data(Qt::DisplayRole).toString();
        lines << cells.join('\t');
    }
    return lines.join('\n') + '\n';
}

bool RunsGrid::edit(int viewRow, int column, const QString& text) {
    const QModelIndex source = proxy_->mapToSource(proxy_->index(viewRow, column));
    return source.isValid() && editModelRow(source.row(), column, text.trimmed());
}

bool RunsGrid::editModelRow(int row, int column, const QString& text) {
    if (!session_.isOpen() || row < 0 || row >= static_cast<int>(model_->runs().size()))
        return false;
    const RunColumn& col = runColumns()[column];
    const lab::WindTunnelRun before = model_->runs()[row];
    lab::WindTunnelRun after = before;
    const QString where = tr("Not saved: run %1").arg(before.sequence);
    try {
        if (!col.read)
            throw InputError(col.match.toStdString(), text.toStdString(), "is not typed");
        col.read(after, text);
        after.validate();
        auto& c = session_.database().connection();
        db::Transaction t(c);
        db::RunRepository(c).update(after);
        t.commit();
    } catch (const InputError& e) {
        say(refusal(where, e, runColumnOf(e) == column ? text : QString()), true);
        return false;
    } catch (const std::exception& e) {
        say(QString("%1: %2").arg(where, e.what()), true);
        return false;
    }
    undo_.push(new UpdateCommand(session_, before, after,
                                 tr("edit run %1: %2").arg(before.sequence).arg(col.header)));
    session_.notifyChanged();
    return true;
}

}  // namespace flutter::ui
