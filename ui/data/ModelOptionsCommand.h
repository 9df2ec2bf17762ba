#pragma once
// An undoable change of a series' model options (docs/ui/application.md "Editors and undo"):
// redo() stores `after`, undo() `before` (storeModelOptions, the series' own
// model_options_json), each followed by ModelOptionsNotifier::changed(series) so the open series
// view shows the options and recomputes. Consecutive keystrokes in the same text field (curve set,
// ONERA set) merge into one command. Its name in the Edit menu says what changed ("model options of
// series W-0290: cubic stiffening on").
#include "ui/analysis/ModelOptions.h"

#include <QObject>
#include <QString>
#include <QUndoCommand>
#include <cstdint>

namespace flutter::ui {

class DatabaseSession;

// Tells the series views that a series' stored model options changed (undo / redo).
class ModelOptionsNotifier : public QObject {
    Q_OBJECT
public:
    static ModelOptionsNotifier& instance();
signals:
    void changed(qint64 seriesId);
};

// "cubic stiffening on, modes 3": the fields that differ, in the panel's words; empty when none.
QString describeModelOptionsChange(const ModelOptions& before, const ModelOptions& after);

class ModelOptionsCommand : public QUndoCommand {
public:
    ModelOptionsCommand(DatabaseSession& session, std::int64_t seriesId, const QString& seriesName,
                        ModelOptions before, ModelOptions after);
    void redo() override;
    void undo() override;
    int id() const override { return 0x4d4f; }  // model options
    bool mergeWith(const QUndoCommand* other) override;

private:
    void write(const ModelOptions& o, const ModelOptions& expected);
    void name();
    DatabaseSession& session_;
    std::int64_t seriesId_;
    QString seriesName_;
    ModelOptions before_, after_;
    std::int64_t written_ = 0;  // the series' row version this command's last write stored
};

}  // namespace flutter::ui
