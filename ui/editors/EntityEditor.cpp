#include "ui/editors/EntityEditor.h"

#include "ui/common/UndoShortcutRouter.h"
#include "ui/data/CreateCommand.h"
#include "ui/data/DatabaseSession.h"

#include <QPushButton>

namespace flutter::ui {

EntityEditor::EntityEditor(const QString& title, DatabaseSession& session, QUndoStack& undo,
                           QWidget* parent)
    : EntityForm(title, parent), session_(session), undo_(undo) {
    connect(&undo_, &QUndoStack::indexChanged, this, [this](int index) {
        if (index == messageIndex_) return;
        clearErrors();
        followStored();
    });
}

// Undo or redo wrote another version of the entity being edited: the form shows what is
// stored now, and the next save builds over it (and undoes back to it).
void EntityEditor::followStored() {
    if (!existing_ || !show_ || !session_.isOpen()) return;
    try {
        const auto stored = findRecord(session_.database().connection(), *existing_);
        if (!stored) return showGeneralError(tr("It is no longer in the database."));
        existing_ = *stored;
        show_(*existing_);
        markTextSaved(*this);
    } catch (const std::exception& e) {
        showGeneralError(QString::fromStdString(e.what()));
    }
}

bool EntityEditor::edit(const EntityRecord& record) {
    if (!show_) return false;
    show_(record);
    existing_ = record;
    clearErrors();
    return true;
}

bool EntityEditor::save() {
    clearErrors();
    if (!session_.isOpen()) {
        showGeneralError(tr("No database is open."));
        return false;
    }
    std::optional<EntityRecord> written;
    std::int64_t id = 0;
    try {
        if (!build_) throw std::logic_error("editor without a builder");
        auto& c = session_.database().connection();
        db::Transaction t(c);
        EntityRecord r = build_(existing_ ? &*existing_ : nullptr);
        if (existing_) {
            setRecordId(r, recordId(*existing_));
            setRecordRowVersion(r, updateRecord(c, r));  // the next save edits this version
            id = recordId(r);
        } else {
            id = insertRecord(c, r);
            setRecordId(r, id);
        }
        t.commit();
        written = std::move(r);
    } catch (const InputError& e) {
        showError(e);
        messageIndex_ = undo_.index();
        return false;
    } catch (const std::exception& e) {
        showGeneralError(QString::fromStdString(e.what()));
        messageIndex_ = undo_.index();
        return false;
    }
    const QString what = describe_ ? describe_(*written) : QString();
    if (existing_) {
        undo_.push(new UpdateCommand(session_, *existing_, *written, tr("edit %1").arg(what)));
        existing_ = written;
    } else {
        undo_.push(new CreateCommand(session_, *written, tr("new %1").arg(what)));
    }
    session_.notifyChanged();
    markTextSaved(*this);
    showInfo(tr("Saved: %1").arg(what));
    messageIndex_ = undo_.index();
    emit saved(id);
    return true;
}

}  // namespace flutter::ui
