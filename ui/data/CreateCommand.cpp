#include "ui/data/CreateCommand.h"

namespace flutter::ui {
namespace {
// Runs write(connection) in a transaction; false and DatabaseSession::failed on an error.
template <class F> bool inTransaction(DatabaseSession& s, const QString& what, F write) {
    if (!s.isOpen()) return false;
    try {
        auto& c = s.database().connection();
        db::Transaction t(c);
        write(c);
        t.commit();
    } catch (const std::exception& e) {
        s.notifyFailed(QObject::tr("Cannot %1: %2").arg(what, QString::fromStdString(e.what())));
        return false;
    }
    s.notifyChanged();
    return true;
}
const char* table(const EntityRecord& r) {
    static const char* names[] = {"materials",    "materials",       "specimens",   "strain_gauges",
                                  "static_tests", "vibration_tests", "test_series", "runs"};
    return names[r.index()];
}
}  // namespace

CreateCommand::CreateCommand(DatabaseSession& session, EntityRecord created, const QString& text,
                             QUndoCommand* parent)
    : QUndoCommand(parent), session_(session), record_(std::move(created)) {
    setText(text);
}

void CreateCommand::redo() {
    if (first_) {  // the editor wrote the entity already
        first_ = false;
        return;
    }
    inTransaction(session_, QObject::tr("redo %1").arg(text()), [&](db::Connection& c) {
        const std::int64_t old = session_.currentId(table(record_), recordId(record_));
        const std::int64_t id = insertRecord(c, record_);
        if (old && id && id != old) session_.renumber(table(record_), old, id);
    });
}

void CreateCommand::undo() {
    EntityRecord now = record_;
    setRecordId(now, session_.currentId(table(record_), recordId(record_)));
    inTransaction(session_, QObject::tr("undo %1").arg(text()),
                  [&](db::Connection& c) { removeRecord(c, now); });
}

UpdateCommand::UpdateCommand(DatabaseSession& session, EntityRecord before, EntityRecord after,
                             const QString& text)
    : session_(session), before_(std::move(before)), after_(std::move(after)) {
    setText(text);
}

void UpdateCommand::write(EntityRecord r) {
    setRecordId(r, session_.currentId(table(r), recordId(r)));
    inTransaction(session_, text(), [&](db::Connection& c) { updateRecord(c, r); });
}

void UpdateCommand::redo() {
    if (first_) {
        first_ = false;
        return;
    }
    write(after_);
}

void UpdateCommand::undo() { write(before_); }

}  // namespace flutter::ui
