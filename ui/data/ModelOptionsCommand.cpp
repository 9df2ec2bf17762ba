#include "ui/data/ModelOptionsCommand.h"

#include "ui/data/DatabaseSession.h"

#include "db/RowVersion.h"

#include <QObject>
#include <QStringList>

namespace flutter::ui {

namespace {

QString onOff(bool b) { return b ? QObject::tr("on") : QObject::tr("off"); }

// The text fields whose keystrokes merge: curve set, ONERA set.
bool onlyTextFieldDiffers(const ModelOptions& a, const ModelOptions& b, bool curveSet) {
    ModelOptions same = b;
    (curveSet ? same.curveSet : same.oneraSet) = curveSet ? a.curveSet : a.oneraSet;
    return same.toJson() == a.toJson() &&
           (curveSet ? a.curveSet != b.curveSet : a.oneraSet != b.oneraSet);
}

}  // namespace

ModelOptionsNotifier& ModelOptionsNotifier::instance() {
    static ModelOptionsNotifier notifier;
    return notifier;
}

QString describeModelOptionsChange(const ModelOptions& a, const ModelOptions& b) {
    QStringList d;
    if (a.modes != b.modes) d << QObject::tr("modes %1").arg(b.modes);
    const std::pair<bool ModelOptions::*, const char*> flags[] = {
        {&ModelOptions::cubicStiffening, "cubic stiffening"},
        {&ModelOptions::nonlinearAerodynamics, "nonlinear aerodynamics"},
        {&ModelOptions::spanwiseDrop, "spanwise lift drop"},
        {&ModelOptions::finiteSpanReduction, "finite-span reduction"},
        {&ModelOptions::exactAngle, "exact angle"},
        {&ModelOptions::flutterBoundary, "harmonic-balance boundary"}};
    for (const auto& [field, words] : flags)
        if (a.*field != b.*field) d << QObject::tr("%1 %2").arg(words, onOff(b.*field));
    if (a.curveSet != b.curveSet)
        d << QObject::tr("curve set %1").arg(QString::fromStdString(b.curveSet));
    if (a.oneraSet != b.oneraSet)
        d << QObject::tr("ONERA set %1").arg(QString::fromStdString(b.oneraSet));
    return d.join(", ");
}

ModelOptionsCommand::ModelOptionsCommand(DatabaseSession& session, std::int64_t seriesId,
                                         const QString& seriesName, ModelOptions before,
                                         ModelOptions after)
    : session_(session), seriesId_(seriesId), seriesName_(seriesName), before_(std::move(before)),
      after_(std::move(after)) {
    name();
}

void ModelOptionsCommand::name() {
    setText(QObject::tr("model options of series %1: %2")
                .arg(seriesName_, describeModelOptionsChange(before_, after_)));
}

// Stores `o` over `expected`, the options this command left (db/RowVersion.h): refused, naming
// who and when, when the stored options are no longer those and another author wrote the
// series last — an undo never replaces another station's options unseen. A refused command is
// dropped from the stack.
void ModelOptionsCommand::write(const ModelOptions& o, const ModelOptions& expected) {
    if (!session_.isOpen()) return;
    try {
        auto& c = session_.database().connection();
        db::Transaction t(c);
        const auto stamp = db::rowStamp(c, "test_series", "id", seriesId_);
        if (stamp && stamp->author != c.author() &&
            loadModelOptions(c, seriesId_).toJson().dump() != expected.toJson().dump())
            throw db::ConflictError("model options of series " + seriesName_.toStdString(),
                                    written_, *stamp);
        written_ = storeModelOptions(c, seriesId_, o);
        t.commit();
    } catch (const db::ConflictError& e) {
        setObsolete(true);
        session_.notifyFailed(QObject::tr("Model options not stored: %1").arg(e.what()));
    } catch (const std::exception& e) {
        session_.notifyFailed(QObject::tr("Model options not stored: %1").arg(e.what()));
    }
    emit ModelOptionsNotifier::instance().changed(seriesId_);
}

void ModelOptionsCommand::redo() { write(after_, before_); }
void ModelOptionsCommand::undo() { write(before_, after_); }

bool ModelOptionsCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = dynamic_cast<const ModelOptionsCommand*>(other);
    if (!o || o->seriesId_ != seriesId_) return false;
    for (const bool curveSet : {true, false})
        if (onlyTextFieldDiffers(before_, after_, curveSet) &&
            onlyTextFieldDiffers(after_, o->after_, curveSet)) {
            after_ = o->after_;
            name();
            return true;
        }
    return false;
}

}  // namespace flutter::ui
