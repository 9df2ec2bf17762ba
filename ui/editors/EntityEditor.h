#pragma once
// Base of the entity editors (docs/ui/application.md, Editors and undo). A new entity: save()
// builds the record from the form (lab units -> SI), inserts it through its repository in one
// db::Transaction and pushes a CreateCommand (undo removes it). An existing one (edit(record): the
// form shows it): save() builds the record over the stored one (fields the form does not show are
// kept), updates it through the repository and pushes an UpdateCommand (undo writes the previous
// record back). The records' validate() and the repositories judge; on an InputError nothing is
// written and the message is shown next to the field it names. A message says what was true
// of the database when it was shown ("Saved: specimen X", "specimen code = X: already
// exists"): it goes when undo or redo moves the database away from that state. Editing a
// stored entity, the form then shows it as stored (undo of the edit shows the values before).
#include "db/Connection.h"
#include "ui/data/EntityRecord.h"
#include "ui/editors/EntityForm.h"

#include <QUndoStack>
#include <functional>
#include <optional>
#include <string>

namespace flutter::ui {

class DatabaseSession;

class EntityEditor : public EntityForm {
    Q_OBJECT
public:
    // Builds the record from the form over `base` (the stored record when editing, else null).
    using Builder = std::function<EntityRecord(const EntityRecord* base)>;
    using Shower = std::function<void(const EntityRecord&)>;  // record -> form fields
    using Describer =
        std::function<QString(const EntityRecord&)>;  // "material AS4" for the undo text

    EntityEditor(const QString& title, DatabaseSession& session, QUndoStack& undo,
                 QWidget* parent = nullptr);
    void setBuilder(Builder b, Shower s, Describer d) {
        build_ = std::move(b), show_ = std::move(s), describe_ = std::move(d);
    }
    // Edit the stored `record` (false when this kind cannot be edited: no Shower).
    bool edit(const EntityRecord& record);
    bool isEditing() const { return existing_.has_value(); }
    bool save();  // true when written

signals:
    void saved(qint64 id);

private:
    void followStored();
    int messageIndex_ = -1;  // the undo index the form's messages describe
    Builder build_;
    Shower show_;
    Describer describe_;
    std::optional<EntityRecord> existing_;
    DatabaseSession& session_;
    QUndoStack& undo_;
};

}  // namespace flutter::ui
