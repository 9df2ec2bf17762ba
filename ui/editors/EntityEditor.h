#pragma once
// Base of the creation editors (issue 8 §2): save() reads the form (lab units -> SI),
// lets the record's validate() and the repository judge it, writes it in one db::Transaction
// and pushes a CreateCommand (undo retracts it). On an InputError nothing is written and the
// message is shown next to the field it names.
#include "db/Connection.h"
#include "ui/editors/EntityForm.h"

#include <QUndoStack>
#include <functional>
#include <string>

namespace flutter::ui {

class DatabaseSession;

class EntityEditor : public EntityForm {
    Q_OBJECT
public:
    struct Written {
        std::string retractionKey;
        QString undoText;
        std::int64_t id = 0;
    };
    // Builds the record from the form, validates and writes it (in save()'s transaction).
    using Writer = std::function<Written(db::Connection&)>;

    EntityEditor(const QString& title, DatabaseSession& session, QUndoStack& undo, QWidget* parent = nullptr);
    void setWriter(Writer writer) { writer_ = std::move(writer); }
    bool save();  // true when written

signals:
    void saved(qint64 id);

private:
    Writer writer_;
    DatabaseSession& session_;
    QUndoStack& undo_;
};

}  // namespace flutter::ui
