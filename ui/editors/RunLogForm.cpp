#include "ui/editors/RunLogForm.h"

#include "core/calibration/Manometer.h"
#include "core/common/Units.h"
#include "core/io/NumberText.h"
#include "core/io/TimeHistoryCsv.h"
#include "core/signal/Reduction.h"
#include "db/CalibrationRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "ui/common/UndoShortcutRouter.h"
#include "ui/data/CreateCommand.h"
#include "ui/data/DatabaseSession.h"

#include <QPushButton>
#include <QShortcut>
#include <cmath>

namespace flutter::ui {

void convertBridgeReadings(db::Connection& c, lab::WindTunnelRun& r) {
    const auto series = db::SeriesRepository(c).find(r.seriesId);
    if (!series || series->specimenCode.empty()) return;
    db::CalibrationRepository cals(c);  // y = slope x + intercept
    if (auto cal = cals.current(series->specimenCode, lab::GaugeChannel::Bending)) {
        if (r.meanBending && !r.tipDeflectionMean)
            r.tipDeflectionMean = cal->slope * *r.meanBending + cal->intercept;
        if (r.oscBending && !r.tipDeflectionAmplitude)
            r.tipDeflectionAmplitude = std::abs(cal->slope * *r.oscBending);
        r.bendingCalibrationId = cal->id;
    }
    if (auto cal = cals.current(series->specimenCode, lab::GaugeChannel::Torsion)) {
        if (r.meanTorsion && !r.tipTwistMean)
            r.tipTwistMean = cal->slope * *r.meanTorsion + cal->intercept;
        if (r.oscTorsion && !r.tipTwistAmplitude)
            r.tipTwistAmplitude = std::abs(cal->slope * *r.oscTorsion);
        r.torsionCalibrationId = cal->id;
    }
}

RunLogForm::RunLogForm(DatabaseSession& session, QUndoStack& undo, std::int64_t seriesId,
                       QWidget* parent)
    : EntityForm(tr("Log a run"), parent), session_(session), undo_(undo), seriesId_(seriesId) {
    addNumber("velocity", tr("Velocity"), "m/s", {}, "velocity");
    addNumber("manometer", tr("or manometer (alcohol)"), "in", {}, "manometer reading");
    addNumber("airTemperature", tr("Air temperature"), "°C", "20", "air temperature");
    addNumber("airPressure", tr("Air pressure"), "kPa", "101.325", "air pressure");
    addNumber("rootAngle", tr("Root angle"), "deg", {}, "root angle");
    addNumber("meanBending", tr("Mean bending"), "bridge", {}, "mean bending");
    addNumber("meanTorsion", tr("Mean torsion"), "bridge", {}, "mean torsion");
    addNumber("oscBending", tr("Oscillation bending"), "bridge", {}, "oscillatory bending");
    addNumber("oscTorsion", tr("Oscillation torsion"), "bridge", {}, "oscillatory torsion");
    addNumber("tipDeflection", tr("or tip deflection (mean)"), "mm", {}, "deflection");
    addNumber("tipTwist", tr("or tip twist (mean)"), "deg", {}, "twist");
    addNumber("deflectionAmplitude", tr("Tip deflection amplitude"), "mm", {},
              "deflection amplitude");
    addNumber("twistAmplitude", tr("Tip twist amplitude"), "deg", {}, "twist amplitude");
    addText("timeHistory", tr("or time-history CSV"), {}, "time history");
    addNumber("frequency", tr("Frequency"), "Hz", {}, "frequency");
    addCheck("flutter", tr("Flutter observed"));
    addText("notes", tr("Notes"));
    addText("abortReason", tr("Abort reason"), {}, "abort reason");
    auto* save = addButton(tr("Save run (Ctrl+Return)"));
    save->setObjectName("SaveRun");
    connect(save, &QPushButton::clicked, this, [this] { saveRunning(); });
    completeButton_ = addButton(tr("Complete run"));
    connect(completeButton_, &QPushButton::clicked, this, [this] { complete(); });
    abortButton_ = addButton(tr("Abort run"));
    connect(abortButton_, &QPushButton::clicked, this, [this] { abort(text("abortReason")); });
    completeButton_->setEnabled(false);
    abortButton_->setEnabled(false);
    auto* sc = new QShortcut(QKeySequence(Qt::CTRL | Qt::Key_Return), this);
    sc->setContext(Qt::WidgetWithChildrenShortcut);
    connect(sc, &QShortcut::activated, this, [this] { saveRunning(); });
    prefillConstant();
    connect(&undo_, &QUndoStack::indexChanged, this, [this](int index) { followUndo(index); });
}

// Undo or redo moved the database away from what the form's message said ("Run 9 complete."
// after the completion was undone): the message goes, and Complete/Abort follow whether the
// form's run is still stored and running.
void RunLogForm::followUndo(int index) {
    if (index == messageIndex_) return;
    messageIndex_ = -1;
    clearErrors();
    if (current_ == 0 || !session_.isOpen()) return;
    const auto run = db::RunRepository(session_.database().connection()).find(current_);
    const bool running = run && run->status == lab::RunStatus::Running;
    completeButton_->setEnabled(running);
    abortButton_->setEnabled(running);
}

// A series of constant root angle (velocity) holds it from run to run: the form starts with the
// last run's, as the lab types it (deg, m/s). Nothing without a run yet.
void RunLogForm::prefillConstant() {
    if (!session_.isOpen()) return;
    auto& c = session_.database().connection();
    const auto series = db::SeriesRepository(c).find(seriesId_);
    if (!series) return;
    const auto runs = db::RunRepository(c).forSeries(seriesId_);
    if (runs.empty()) return;
    const auto& last = runs.back();
    if (series->kind == lab::SeriesKind::ConstantRootAngle)
        setValue("rootAngle",
                 QString::fromStdString(numtext::significant(units::radToDeg(last.rootAngle), 6)));
    else if (series->kind == lab::SeriesKind::ConstantVelocity)
        setValue("velocity", QString::fromStdString(numtext::significant(last.velocity, 6)));
}

lab::WindTunnelRun RunLogForm::readRun() const {
    lab::WindTunnelRun r;
    r.seriesId = seriesId_;
    calibration::AirState air;
    air.temperatureK = units::celsiusToKelvin(optNumber("airTemperature").value_or(20.0));
    air.pressurePa = units::kpaToPa(optNumber("airPressure").value_or(101.325));
    const auto velocity = optNumber("velocity");
    const auto reading = optNumber("manometer");
    if (reading) {
        calibration::ManometerSettings ms;  // alcohol, inches
        r.manometerReading = *reading;
        r.manometerUnit = "in";
        r.airTemperature = air.temperatureK;
        r.airPressure = air.pressurePa;
        r.velocity = calibration::tunnelVelocity(*reading, ms, air);
    } else if (velocity) {
        r.velocity = *velocity;
    } else {
        throw InputError("velocity", "", "give the velocity or the manometer reading");
    }
    r.rootAngle = units::degToRad(number("rootAngle"));
    r.meanBending = optNumber("meanBending");
    r.meanTorsion = optNumber("meanTorsion");
    r.oscBending = optNumber("oscBending");
    r.oscTorsion = optNumber("oscTorsion");
    r.frequency = optNumber("frequency");
    if (!text("timeHistory").isEmpty()) {  // reduce the record on the spot
        const auto h = signal::readTimeHistoryCsv(text("timeHistory").toStdString());
        signal::ReductionOptions o;
        o.amplitudeThreshold = 0.0;
        const auto red = signal::reduceTimeHistory(h, o);
        if (const auto* b = red.channel("bending"))
            r.meanBending = b->zeroedMean, r.oscBending = b->amplitude;
        if (const auto* t = red.channel("torsion"))
            r.meanTorsion = t->zeroedMean, r.oscTorsion = t->amplitude;
        if (!red.steady) r.frequency = red.frequencyHz;
        r.simulated = h.simulated;
    }
    if (auto d = optNumber("tipDeflection")) r.tipDeflectionMean = units::mmToM(*d);
    if (auto t = optNumber("tipTwist")) r.tipTwistMean = units::degToRad(*t);
    if (auto d = optNumber("deflectionAmplitude")) r.tipDeflectionAmplitude = units::mmToM(*d);
    if (auto t = optNumber("twistAmplitude")) r.tipTwistAmplitude = units::degToRad(*t);
    r.flutterObserved = checked("flutter");
    r.notes = text("notes").toStdString();
    return r;
}

bool RunLogForm::saveRunning() {
    clearErrors();
    if (!session_.isOpen()) return showGeneralError(tr("No database is open.")), false;
    std::int64_t id = 0;
    lab::WindTunnelRun stored;
    try {
        lab::WindTunnelRun r = readRun();
        auto& c = session_.database().connection();
        db::Transaction t(c);
        db::RunRepository runs(c);
        int seq = 0;
        for (const auto& x : runs.forSeries(seriesId_)) seq = std::max(seq, x.sequence);
        r.sequence = seq + 1;
        r.startedAt = lab::nowIso();
        r.status = lab::RunStatus::Running;
        convertBridgeReadings(c, r);
        r.validate();
        id = runs.insert(r);
        t.commit();
        stored = r;
        stored.id = id;
    } catch (const InputError& e) {
        showError(e);
        return false;
    } catch (const std::exception& e) {
        showGeneralError(QString::fromStdString(e.what()));
        return false;
    }
    current_ = id;
    undo_.push(new CreateCommand(session_, stored, tr("log run %1").arg(id)));
    session_.notifyChanged();
    markTextSaved(*this);
    showInfo(tr("Run %1 saved (running). Complete or abort it.").arg(id));
    messageIndex_ = undo_.index();
    completeButton_->setEnabled(true);
    abortButton_->setEnabled(true);
    emit runSaved(id);
    return true;
}

bool RunLogForm::finish(lab::RunStatus status, const QString& reason) {
    clearErrors();
    if (!session_.isOpen() || current_ == 0)
        return showGeneralError(tr("No run to finish.")), false;
    try {
        auto& c = session_.database().connection();
        db::RunRepository runs(c);
        const auto before = runs.find(current_);
        if (!before) throw InputError("run", std::to_string(current_), "is not stored");
        lab::WindTunnelRun after = *before;
        after.status = status;
        after.endedAt = lab::nowIso();
        after.abortReason = reason.toStdString();
        after.validate();
        db::Transaction t(c);
        runs.update(after);
        t.commit();
        undo_.push(
            new RunUpdateCommand(session_, *before, after,
                                 tr("%1 run %2")
                                     .arg(status == lab::RunStatus::Complete ? "complete" : "abort")
                                     .arg(current_)));
    } catch (const InputError& e) {
        showError(e);
        return false;
    } catch (const std::exception& e) {
        showGeneralError(QString::fromStdString(e.what()));
        return false;
    }
    session_.notifyChanged();
    showInfo(tr("Run %1 %2.").arg(current_).arg(QString::fromStdString(lab::toString(status))));
    messageIndex_ = undo_.index();
    completeButton_->setEnabled(false);
    abortButton_->setEnabled(false);
    return true;
}

bool RunLogForm::complete() { return finish(lab::RunStatus::Complete, {}); }
bool RunLogForm::abort(const QString& reason) { return finish(lab::RunStatus::Aborted, reason); }

}  // namespace flutter::ui
