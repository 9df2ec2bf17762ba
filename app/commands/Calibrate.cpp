// flutterlab calibrate --db FILE --specimen CODE --static-test ID [--static-test ID ...]
// Static calibration stored as new immutable versions, and the stiffness correlation (K22^C fit,
// measured vs predicted stiffness). The fitted K22^C is stored with the specimen (value,
// standard error, the static tests, the modes; docs/calibration.md §7) unless --keep-k22c.
// Keys: docs/cli/acquisition.md.
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "core/calibration/StiffnessCorrelation.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "db/Acquisition.h"
#include "db/Database.h"
#include "db/MaterialRepository.h"
#include "db/SpecimenRepository.h"

#include <QCommandLineParser>
#include <QTextStream>

namespace flutter::app {
namespace {

QJsonObject channelJson(const lab::Calibration& c, std::int64_t superseded,
                        const calibration::ChannelCalibration& ch) {
    QJsonArray flagged;
    for (int i : ch.flaggedPoints) flagged.append(i + 1);
    return QJsonObject{
        {"calibration_id", double(c.id)},
        {"superseded_id", superseded ? QJsonValue(double(superseded)) : QJsonValue()},
        {"slope", c.slope},
        {"intercept", c.intercept},
        {"slope_std_error", c.slopeStdError},
        {"intercept_std_error", c.interceptStdError},
        {"residual_std_error", c.residualStdError},
        {"r_squared", c.rSquared},
        {"n", c.n},
        {"output_per_unit", ch.line.slope},
        {"output_per_unit_std_error", ch.line.slopeSE},
        {"no_load_output", ch.line.intercept},
        {"flagged_points", flagged}};
}

QJsonValue stiffnessJson(const std::optional<calibration::StiffnessComparison>& s) {
    if (!s) return QJsonValue();
    return QJsonObject{{"n", s->n},
                       {"measured", s->measured},
                       {"measured_std_error", s->measuredSE},
                       {"predicted_linear", s->predictedLinear},
                       {"predicted_fitted", s->predictedFitted},
                       {"percent_difference_linear", s->percentDifferenceLinear},
                       {"percent_difference_fitted", s->percentDifferenceFitted}};
}

void addOptions(QCommandLineParser& p) {
    p.addOption({"db", "The FlutterLab database file.", "FILE"});
    p.addOption({"specimen", "Specimen code, e.g. W-0290.", "CODE"});
    p.addOption({"static-test",
                 "Static test id (repeat to pool several, e.g. a force and a moment test).", "ID"});
    p.addOption({"operator", "Operator name stored with the versions.", "NAME", ""});
    p.addOption({"date", "ISO date stored with the versions (default: now).", "ISO", ""});
    p.addOption({"modes",
                 "Ritz modes of the stiffness correlation's model (2..5; default 2, the "
                 "aeroelastic analyses' default). The stored K22^C belongs to that many modes: "
                 "an analysis with another number refuses it.",
                 "N", "2"});
    p.addOption({"keep-k22c",
                 "Fit and print K22^C but keep the specimen's stored K22^C (default: store the "
                 "converged fit with the specimen)."});
}

std::vector<std::int64_t> staticTestIds(const QCommandLineParser& p) {
    std::vector<std::int64_t> ids;
    for (const auto& v : p.values("static-test")) {
        bool ok = false;
        const qlonglong id = v.toLongLong(&ok);
        if (!ok || id <= 0)
            throw UsageError("--static-test: '" + v.toStdString() + "' is not a positive id");
        ids.push_back(id);
    }
    return ids;
}

QJsonValue correlationJson(const std::optional<calibration::StiffnessCorrelation>& corr, int modes,
                           bool stored) {
    if (!corr) return QJsonValue();
    return QJsonObject{{"cubic_torsion_n_per_m3", corr->cubicTorsion},
                       {"stored", stored},
                       {"cubic_torsion_std_error", corr->cubicTorsionSE},
                       {"converged", corr->status.converged},
                       {"message", QString::fromStdString(corr->status.reason)},
                       {"reason_code", reasonCode(corr->status)},
                       {"rms_twist_linear_deg", units::radToDeg(corr->rmsTwistLinearRad)},
                       {"rms_twist_fitted_deg", units::radToDeg(corr->rmsTwistFittedRad)},
                       {"bending_n_per_m", stiffnessJson(corr->bending)},
                       {"torsion_n_m_per_rad", stiffnessJson(corr->torsion)},
                       {"modes", modes}};
}

void printText(const std::string& code, const db::StoredCalibration& stored,
               const std::optional<calibration::StiffnessCorrelation>& corr,
               const std::string& stiffNote, bool k22cStored) {
    QTextStream o(stdout);
    o << "calibration of " << QString::fromStdString(code) << " from "
      << stored.points.points.size() << " points\n";
    o << "  bending: version " << stored.bending.id << " deflection [m] = " << stored.bending.slope
      << " x output + " << stored.bending.intercept << "  (R^2 " << stored.bending.rSquared
      << ")\n";
    o << "  torsion: version " << stored.torsion.id << " twist [rad] = " << stored.torsion.slope
      << " x output + " << stored.torsion.intercept << "  (R^2 " << stored.torsion.rSquared
      << ")\n";
    if (!corr) {
        o << "  no stiffness correlation: " << QString::fromStdString(stiffNote) << "\n";
        return;
    }
    o << "  K22^C = " << corr->cubicTorsion << " +- " << corr->cubicTorsionSE << " N/m^3"
      << (k22cStored ? " (stored with the specimen)" : "") << "\n";
    if (!k22cStored) o << "  " << QString::fromStdString(stiffNote) << "\n";
    if (corr->bending)
        o << "  bending stiffness measured " << corr->bending->measured << " N/m, predicted "
          << corr->bending->predictedLinear << " (" << corr->bending->percentDifferenceLinear
          << " %)\n";
    if (corr->torsion)
        o << "  torsion stiffness measured " << corr->torsion->measured << " N m/rad, predicted "
          << corr->torsion->predictedLinear << " linear (" << corr->torsion->percentDifferenceLinear
          << " %), " << corr->torsion->predictedFitted << " with K22^C ("
          << corr->torsion->percentDifferenceFitted << " %)\n";
}

int runCalibrate(const QStringList& args) {
    QCommandLineParser p;
    addOptions(p);
    if (!parseArgs(
            p, args,
            "Fit the bending and torsion calibration lines to static tests and store them as new "
            "calibration versions superseding the current ones; fit the cubic torsional stiffening "
            "K22^C to the same points and compare measured and predicted stiffness."))
        return 0;
    for (const char* o : {"db", "specimen", "static-test"})
        if (!p.isSet(o)) throw UsageError(std::string("--") + o + " is required");
    const std::vector<std::int64_t> ids = staticTestIds(p);
    const std::string code = p.value("specimen").toStdString();
    db::Database d(p.value("db").toStdString());
    auto& c = d.connection();
    // The calibration versions and the K22^C with the specimen in one transaction.
    db::Transaction tx(c);
    const auto stored = db::calibrateFromStaticTests(
        c, code, ids, p.value("operator").toStdString(), p.value("date").toStdString());
    // Stiffness correlation on the same points (needs a twisted tip).
    const int modes = optionalInt(p, "modes", 2);
    if (modes < 2 || modes > 5)
        throw InputError("--modes", std::to_string(modes),
                         "must lie in 2..5 (K22^C acts on the 1st torsion mode)");
    std::string stiffNote;
    std::optional<calibration::StiffnessCorrelation> corr;
    bool k22cStored = false;
    try {
        const auto fit =
            db::fitCubicTorsion(c, code, ids, stored.points.points, modes, !p.isSet("keep-k22c"));
        corr = fit.correlation;
        k22cStored = fit.stored.has_value();
        if (!k22cStored) stiffNote = "K22^C " + fit.note + "; the specimen's K22^C is unchanged";
    } catch (const InputError& e) {
        stiffNote = e.what();
    }
    tx.commit();
    if (!p.isSet("json")) {
        printText(code, stored, corr, stiffNote, k22cStored);
        return 0;
    }
    QJsonArray idArr;
    for (auto id : ids) idArr.append(double(id));
    printJson(QJsonObject{
        {"specimen", QString::fromStdString(code)},
        {"static_tests", idArr},
        {"points", int(stored.points.points.size())},
        {"output_unit", QString::fromStdString(stored.points.outputUnit)},
        {"bending", channelJson(stored.bending, stored.supersededBending, stored.fit.bending)},
        {"torsion", channelJson(stored.torsion, stored.supersededTorsion, stored.fit.torsion)},
        {"stiffness", correlationJson(corr, modes, k22cStored)},
        {"stiffness_note", QString::fromStdString(stiffNote)}});
    return 0;
}

RegisterCommand reg{{"calibrate", "",
                     "fit a strain-gauge calibration from static tests (new version)", false,
                     &runCalibrate}};

}  // namespace
}  // namespace flutter::app
