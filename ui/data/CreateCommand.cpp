#include "ui/data/CreateCommand.h"

#include "core/common/Error.h"

namespace flutter::ui {
namespace {
// Runs write(connection) in a transaction; false and DatabaseSession::failed on an error. A
// command refused because another station changed the record is made obsolete: the stack drops
// it (a redo of what was never undone would write it twice), and the record stays as stored.
template <class F>
bool inTransaction(DatabaseSession& s, QUndoCommand* command, const QString& what, F write) {
    if (!s.isOpen()) return false;
    try {
        auto& c = s.database().connection();
        db::Transaction t(c);
        write(c);
        t.commit();
    } catch (const db::ConflictError& e) {
        command->setObsolete(true);
        s.notifyFailed(QObject::tr("Cannot %1: %2").arg(what, QString::fromStdString(e.what())));
        return false;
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
    inTransaction(session_, this, QObject::tr("redo %1").arg(text()), [&](db::Connection& c) {
        const std::int64_t old = session_.currentId(table(record_), recordId(record_));
        const std::int64_t id = insertRecord(c, record_);
        if (old && id && id != old) session_.renumber(table(record_), old, id);
    });
}

namespace {
// Refuses (db::ConflictError, naming who and when) when another station (another author) has
// changed the record since this one created it.
void requireNotChangedElsewhere(db::Connection& c, const EntityRecord& created) {
    const auto stamp = recordStamp(c, created);
    if (stamp && stamp->version > 1 && stamp->author != c.author())
        throw db::ConflictError(recordName(created), 1, *stamp);
}
}  // namespace

void CreateCommand::undo() {
    EntityRecord now = record_;
    setRecordId(now, session_.currentId(table(record_), recordId(record_)));
    inTransaction(session_, this, QObject::tr("undo %1").arg(text()), [&](db::Connection& c) {
        requireNotChangedElsewhere(c, now);  // never remove another station's edit unseen
        removeRecord(c, now);
    });
}

UpdateCommand::UpdateCommand(DatabaseSession& session, EntityRecord before, EntityRecord after,
                             const QString& text)
    : session_(session), before_(std::move(before)), after_(std::move(after)) {
    setText(text);
}

// Writes `r` over `expected`, what this command wrote last, as an edit of the version stored
// now — refused (db::ConflictError, naming who and when) when another station (another author)
// has changed the record since: an undo never overwrites another station's edit unseen.
// Re-created records start again at version 1, so the stored version is the one edited.
void UpdateCommand::write(EntityRecord r, EntityRecord expected) {
    const std::int64_t id = session_.currentId(table(r), recordId(r));
    setRecordId(r, id);
    setRecordId(expected, id);
    inTransaction(session_, this, text(), [&](db::Connection& c) {
        const auto stored = findRecord(c, expected);
        if (!stored) throw InputError(recordName(expected), "", "is no longer in the database");
        const auto stamp = recordStamp(c, expected);
        if (!sameContent(*stored, expected) && stamp && stamp->author != c.author())
            throw db::ConflictError(recordName(expected), recordRowVersion(expected), *stamp);
        setRecordRowVersion(r, recordRowVersion(*stored));
        updateRecord(c, r);
    });
}

void UpdateCommand::redo() {
    if (first_) {
        first_ = false;
        return;
    }
    write(after_, before_);
}

void UpdateCommand::undo() { write(before_, after_); }

}  // namespace flutter::ui
