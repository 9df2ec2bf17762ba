#pragma once
// Undoable edit of an entity's name in the project tree (the first of the editors' QUndoStack
// commands). Undo restores the previous name. The index is persistent, so the
// command survives rows being added elsewhere in the tree.
#include "ui/project/ProjectTreeModel.h"

#include <QPersistentModelIndex>
#include <QUndoCommand>

namespace flutter::ui {

class RenameCommand : public QUndoCommand {
public:
    RenameCommand(ProjectTreeModel& model, const QModelIndex& index, QString newName);
    void redo() override;
    void undo() override;

private:
    ProjectTreeModel& model_;
    QPersistentModelIndex index_;
    QString oldName_;
    QString newName_;
};

}  // namespace flutter::ui
