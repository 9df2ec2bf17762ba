#include "ui/editors/EntityEditor.h"

#include "ui/data/CreateCommand.h"
#include "ui/data/DatabaseSession.h"

#include <QPushButton>

namespace flutter::ui {

EntityEditor::EntityEditor(const QString& title, DatabaseSession& session, QUndoStack& undo, QWidget* parent)
    : EntityForm(title, parent), session_(session), undo_(undo) {}

bool EntityEditor::save() {
    clearErrors();
    if (!session_.isOpen()) {
        showGeneralError(tr("No database is open."));
        return false;
    }
    Written w;
    try {
        auto& c = session_.database().connection();
        db::Transaction t(c);
        if (!writer_) throw std::logic_error("editor without a writer");
        w = writer_(c);
        t.commit();
    } catch (const InputError& e) {
        showError(e);
        return false;
    } catch (const std::exception& e) {
        showGeneralError(QString::fromStdString(e.what()));
        return false;
    }
    undo_.push(new CreateCommand(session_, w.retractionKey, w.undoText));
    session_.notifyChanged();
    showInfo(tr("Saved: %1").arg(w.undoText));
    emit saved(w.id);
    return true;
}

}  // namespace flutter::ui
