// flutterlab analyze margin --db FILE --specimen CODE --series NAME [--coverage P] [--store]
//                           [--identify-again] [--json]
// Subcritical flutter prediction from a series' measured responses (db/SeriesMargin.h,
// docs/modal-identification.md): the modes identified at each run below flutter beside the
// model's, the flutter-margin and damping trends extrapolated to the onset, the model's first
// instability and the observed onset. The model is the series' own model options (as the GUI
// and the report predict it).
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/DbOptions.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "db/Database.h"
#include "db/SeriesMargin.h"
#include "db/SeriesRepository.h"
#include "ui/analysis/ModelOptions.h"

#include <QCommandLineParser>
#include <QJsonArray>
#include <QTextStream>
#include <cmath>

namespace flutter::app {
namespace {

QJsonValue number(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); }

QJsonObject modeJson(const signal::IdentifiedMode& m, const aeroelastic::LinearisedMode& model) {
    QJsonObject o{{"label", QString::fromStdString(m.label)},
                  {"found", m.found},
                  {"model_frequency_hz", model.frequencyHz},
                  {"model_damping_ratio", model.dampingRatio}};
    if (m.found) {
        o["frequency_hz"] = m.frequencyHz;
        o["damping_ratio"] = m.dampingRatio;
        o["frequency_std_error"] = m.frequencySE;
        o["damping_std_error"] = m.dampingSE;
        o["frequency_half_width"] = m.frequencyHalfWidth;
        o["damping_half_width"] = m.dampingHalfWidth;
        o["stable_orders"] = int(m.stableOrders.size());
    }
    if (!m.reason.empty()) o["note"] = QString::fromStdString(m.reason);
    return o;
}

QJsonValue onsetJson(const correlation::OnsetPrediction* p) {
    if (!p) return QJsonValue();
    return QJsonObject{{"quantity", QString::fromStdString(p->quantity)},
                       {"converged", p->status.converged},
                       {"reason_code", reasonCode(p->status)},
                       {"message", QString::fromStdString(p->status.reason)},
                       {"velocity_mps", number(p->velocity)},
                       {"lower_velocity_mps", number(p->lowerVelocity)},
                       {"upper_velocity_mps", number(p->upperVelocity)},
                       {"dynamic_pressure_pa", number(p->dynamicPressurePa)}};
}

QJsonObject toJson(const db::SeriesMargin& m, double coverage) {
    QJsonArray runs;
    for (const auto& r : m.runs) {
        QJsonArray modes;
        for (size_t k = 0; k < r.identification.modes.size() && k < r.model.size(); ++k)
            modes.append(modeJson(r.identification.modes[k], r.model[k]));
        runs.append(
            QJsonObject{{"run", r.sequence},
                        {"run_id", double(r.runId)},
                        {"velocity_mps", r.velocity},
                        {"dynamic_pressure_pa", r.dynamicPressurePa},
                        {"method", QString::fromStdString(toString(r.identification.method))},
                        {"identification", r.fromStore ? "stored" : "identified"},
                        {"modes", modes}});
    }
    QJsonArray damping, skipped;
    for (const auto& d : m.fromDamping) damping.append(onsetJson(d ? &*d : nullptr));
    for (const auto& s : m.skipped) skipped.append(QString::fromStdString(s));
    QJsonValue model;
    if (m.modelOnset)
        model = QJsonObject{{"velocity_mps", m.modelOnset->velocity},
                            {"frequency_hz", m.modelOnset->frequencyHz},
                            {"kind", QString::fromStdString(toString(m.modelOnset->kind))}};
    return QJsonObject{
        {"series", QString::fromStdString(m.seriesName)},
        {"specimen", QString::fromStdString(m.specimenCode)},
        {"root_angle_deg", units::radToDeg(m.rootAngleRad)},
        {"coverage", coverage},
        {"runs", runs},
        {"skipped", skipped},
        {"flutter_margin", onsetJson(m.margin ? &m.margin->fromMargin : nullptr)},
        {"damping_trends", damping},
        {"predicted_onset", onsetJson(m.predicted())},
        {"model_first_instability", model},
        {"model_note", QString::fromStdString(m.modelNote)},
        {"observed_onset_mps", m.observedOnset ? QJsonValue(*m.observedOnset) : QJsonValue()}};
}

QString velocityText(double v) {
    return std::isfinite(v) ? QString::number(v, 'f', 2) + " m/s" : QString("open");
}

void printText(const db::SeriesMargin& m) {
    QTextStream o(stdout);
    o << "series " << QString::fromStdString(m.seriesName) << " ("
      << QString::fromStdString(m.specimenCode) << ", root angle "
      << QString::number(units::radToDeg(m.rootAngleRad), 'f', 2) << " deg)\n";
    for (const auto& r : m.runs) {
        o << "  run " << r.sequence << " at " << QString::number(r.velocity, 'f', 2) << " m/s"
          << (r.fromStore ? " (stored identification)" : "") << ":";
        for (size_t k = 0; k < r.identification.modes.size() && k < r.model.size(); ++k) {
            const auto& md = r.identification.modes[k];
            o << "  " << QString::fromStdString(md.label) << " ";
            if (md.found)
                o << QString::number(md.frequencyHz, 'f', 2) << " Hz, zeta "
                  << QString::number(md.dampingRatio, 'f', 4) << " +- "
                  << QString::number(md.dampingHalfWidth, 'f', 4);
            else
                o << "not found"
                  << (md.reason.empty() ? "" : " [" + QString::fromStdString(md.reason) + "]");
            o << " (model " << QString::number(r.model[k].frequencyHz, 'f', 2) << " Hz, "
              << QString::number(r.model[k].dampingRatio, 'f', 4) << ")";
        }
        o << "\n";
    }
    for (const auto& s : m.skipped) o << "  left out: " << QString::fromStdString(s) << "\n";
    if (const auto* p = m.predicted())
        o << "predicted onset from the " << QString::fromStdString(p->quantity) << ": "
          << velocityText(p->velocity) << " [" << velocityText(p->lowerVelocity) << ", "
          << velocityText(p->upperVelocity) << "]\n";
    else
        o << "no onset predicted from the data (fewer than 3 runs with a mode, or no zero "
             "crossing)\n";
    if (m.modelOnset)
        o << "model's first instability: " << velocityText(m.modelOnset->velocity) << ", "
          << QString::number(m.modelOnset->frequencyHz, 'f', 2) << " Hz, "
          << QString::fromStdString(toString(m.modelOnset->kind)) << "\n";
    else
        o << "model's first instability: none (" << QString::fromStdString(m.modelNote) << ")\n";
    if (m.observedOnset) o << "observed onset: " << velocityText(*m.observedOnset) << "\n";
}

int runMargin(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"db", "The FlutterLab database file.", "FILE"});
    p.addOption({"specimen", "Specimen code, e.g. W-0290.", "CODE"});
    p.addOption({"series", "Name of a constant-root-angle test series of that specimen.", "NAME"});
    p.addOption({"coverage", "Coverage of the intervals (default 0.95).", "P", "0.95"});
    p.addOption({"store", "Store each run's identification with the run (replacing a stored "
                          "one); opens the database for writing."});
    p.addOption({"identify-again", "Identify every run from its time history even where an "
                                   "identification with these settings is stored."});
    if (!parseArgs(p, args,
                   "Identify the modal frequency and damping of each run below flutter from its "
                   "stored time history, extrapolate the damping and flutter-margin trends to "
                   "the onset, and compare with the model's first instability."))
        return 0;
    for (const char* o : {"db", "specimen", "series"})
        if (!p.isSet(o)) throw UsageError(std::string("--") + o + " is required");
    const QString path = p.value("db");
    requireExistingDbFile(path);
    db::SeriesMarginOptions mo;
    mo.coverage = optionalDouble(p, "coverage", 0.95);
    mo.store = p.isSet("store");
    mo.useStored = !p.isSet("identify-again");
    db::OpenOptions oo;
    oo.readOnly = !mo.store;
    db::Database d(path.toStdString(), oo);
    auto& c = d.connection();
    const std::string name = p.value("series").toStdString();
    const auto series = db::SeriesRepository(c).find(name);
    if (!series) throw InputError("--series", name, "is not a series in this database");
    const std::string code = p.value("specimen").toStdString();
    if (series->specimenCode != code)
        throw InputError("--series", name,
                         "belongs to specimen " + series->specimenCode + ", not " + code);
    const auto config = ui::loadPredictionOptions(c, series->id).config();
    const auto m = db::analyzeSeriesMargin(c, series->id, config, mo);
    if (p.isSet("json"))
        printJson(toJson(m, mo.coverage));
    else
        printText(m);
    return 0;
}

RegisterCommand reg{{"analyze", "margin",
                     "modal damping per run, damping trend and flutter margin of a series", false,
                     &runMargin}};

}  // namespace
}  // namespace flutter::app
