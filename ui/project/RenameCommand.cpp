#include "ui/project/RenameCommand.h"

namespace flutter::ui {

RenameCommand::RenameCommand(ProjectTreeModel& model, const QModelIndex& index, QString newName)
    : model_(model), index_(index), oldName_(ProjectTreeModel::name(index)),
      newName_(std::move(newName)) {
    setText(QObject::tr("Rename \"%1\" to \"%2\"").arg(oldName_, newName_));
}

void RenameCommand::redo() {
    if (index_.isValid()) model_.setName(index_, newName_);
}

void RenameCommand::undo() {
    if (index_.isValid()) model_.setName(index_, oldName_);
}

}  // namespace flutter::ui
