#pragma once
// The undoable writes of the editors, each in one db::Transaction through the
// repositories (EntityRecord.h), each emitting the session's changed() so the tree and the
// plots reload. The first redo() is the write the editor already did.
//   CreateCommand: undo() removes the entity (the repository refuses, naming the dependents,
//     when something refers to it: the reason goes to DatabaseSession::failed), redo()
//     inserts it again (SQLite gives it back the same id when it was the last one; otherwise
//     the new id is recorded with DatabaseSession::renumber so later commands find it).
//   UpdateCommand: undo() writes `before` back, redo() `after`.
#include "ui/data/DatabaseSession.h"
#include "ui/data/EntityRecord.h"

#include <QUndoCommand>

namespace flutter::ui {

class CreateCommand : public QUndoCommand {
public:
    // `parent`: a command that groups several creations into one (a paste of runs).
    CreateCommand(DatabaseSession& session, EntityRecord created, const QString& text,
                  QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;
    const EntityRecord& record() const { return record_; }

private:
    DatabaseSession& session_;
    EntityRecord record_;
    bool first_ = true;
};

class UpdateCommand : public QUndoCommand {
public:
    UpdateCommand(DatabaseSession& session, EntityRecord before, EntityRecord after,
                  const QString& text);
    void redo() override;
    void undo() override;

private:
    void write(EntityRecord r, EntityRecord expected);
    DatabaseSession& session_;
    EntityRecord before_, after_;
    bool first_ = true;
};

using RunUpdateCommand = UpdateCommand;  // complete / abort / corrections of a run

}  // namespace flutter::ui
