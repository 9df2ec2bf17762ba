// flutterlab import static|vibration|run|signal --db FILE ...: the acquisition imports
// (docs/cli/acquisition.md). `static` and `run` take the static-points and runs CSVs of
// docs/database.md; `vibration` the vibration CSV of db/VibrationCsv.h; `signal` a time-history
// CSV (docs/calibration.md §4) stored as a run's time histories and, with --threshold, reduced
// through the calibration in force into the run's fields.
#include "app/CliSupport.h"
#include "app/CommandRegistry.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/io/TimeHistoryCsv.h"
#include "db/Acquisition.h"
#include "db/Database.h"
#include "db/LabCsv.h"
#include "db/VibrationCsv.h"
#include "db/VibrationRepository.h"

#include <QCommandLineParser>
#include <QFile>
#include <QTextStream>

namespace flutter::app {
namespace {

std::pair<std::string, std::string> dbAndFile(const QCommandLineParser& p) {
    if (!p.isSet("db")) throw UsageError("--db FILE is required");
    if (p.positionalArguments().size() != 1) throw UsageError("exactly one input FILE is required");
    return {p.value("db").toStdString(), p.positionalArguments().front().toStdString()};
}

int importCsvAlias(const QStringList& args, db::CsvEntity e, const char* what) {
    QCommandLineParser p;
    p.addOption({"db", "The FlutterLab database file (created when missing).", "FILE"});
    p.addPositionalArgument("FILE", "The CSV file.");
    if (!parseArgs(p, args,
                   QString("Import ") + what + " (CSV, docs/database.md), all or nothing."))
        return 0;
    const auto [dbPath, file] = dbAndFile(p);
    db::Database d(dbPath);
    const auto r = db::importCsvFile(d.connection(), e, file);
    if (p.isSet("json"))
        printJson(QJsonObject{{"entity", QString::fromStdString(db::toString(e))},
                              {"records", r.records},
                              {"simulated", r.simulated > 0},
                              {"simulated_records", r.simulated},
                              {"db", QString::fromStdString(dbPath)},
                              {"file", QString::fromStdString(file)}});
    else
        QTextStream(stdout) << "imported " << r.records << " "
                            << QString::fromStdString(db::toString(e)) << " record(s)\n";
    return 0;
}

int importStatic(const QStringList& a) {
    return importCsvAlias(a, db::CsvEntity::StaticPoints, "static tests and their points");
}
int importRun(const QStringList& a) {
    return importCsvAlias(a, db::CsvEntity::Runs, "test series and wind-tunnel runs");
}

int importVibration(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"db", "The FlutterLab database file (created when missing).", "FILE"});
    p.addPositionalArgument("FILE",
                            "CSV: specimen,date,method,mode,frequency_hz,damping_ratio,notes.");
    if (!parseArgs(p, args, "Import vibration tests (one row per mode), all or nothing.")) return 0;
    const auto [dbPath, file] = dbAndFile(p);
    QFile f(QString::fromStdString(file));
    if (!f.open(QIODevice::ReadOnly)) throw InputError("CSV file", file, "cannot be opened");
    db::Database d(dbPath);
    const auto ids = db::importVibrationCsv(d.connection(), f.readAll().toStdString(), file);
    QJsonArray a;
    bool simulated = false;
    for (auto id : ids) {
        a.append(double(id));
        simulated |= db::VibrationRepository(d.connection()).find(id)->simulated;
    }
    if (p.isSet("json"))
        printJson(QJsonObject{{"entity", "vibration"},
                              {"records", int(ids.size())},
                              {"vibration_test_ids", a},
                              {"simulated", simulated},
                              {"db", QString::fromStdString(dbPath)},
                              {"file", QString::fromStdString(file)}});
    else
        QTextStream(stdout) << "imported " << ids.size() << " vibration test(s)\n";
    return 0;
}

int importSignal(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"db", "The FlutterLab database file.", "FILE"});
    p.addOption({"run", "Id of the stored run the record belongs to.", "ID"});
    p.addOption({"sample-rate",
                 "Sample rate [Hz] (overrides the file's; required for files without one).", "HZ"});
    p.addOption(
        {"channels", "Channel names of a bare file (no header row), comma separated.", "NAMES"});
    p.addOption(
        {"threshold", "Reduce the run: steady/unsteady amplitude threshold in output units.", "V"});
    p.addPositionalArgument("FILE", "Time-history CSV (docs/calibration.md §4).");
    if (!parseArgs(p, args,
                   "Import a run's time-history CSV as its stored time histories (replacing stored "
                   "channels of the same names); with --threshold also "
                   "reduce it through the calibration in force into the run's fields."))
        return 0;
    const auto [dbPath, file] = dbAndFile(p);
    if (!p.isSet("run")) throw UsageError("--run ID is required");
    bool ok = false;
    const qlonglong runId = p.value("run").toLongLong(&ok);
    if (!ok || runId <= 0)
        throw UsageError("--run: '" + p.value("run").toStdString() + "' is not a positive id");
    signal::TimeHistoryCsvOptions o;
    o.sampleRateHz = optionalDouble(p, "sample-rate", 0);
    if (p.isSet("channels"))
        for (const auto& n : p.value("channels").split(','))
            o.bareChannelNames.push_back(n.trimmed().toStdString());
    const auto h = signal::readTimeHistoryCsv(file, o);
    db::Database d(dbPath);
    auto& c = d.connection();
    QJsonObject out{{"run_id", double(runId)},
                    {"channels", int(h.channels.size())},
                    {"frames", double(h.frames())},
                    {"sample_rate_hz", h.sampleRateHz},
                    {"simulated", h.simulated}};
    db::Transaction tx(c);
    db::storeRunHistory(c, runId, h, true);
    if (p.isSet("threshold")) {
        db::RunReductionSettings s;
        s.amplitudeThreshold = requireDouble(p, "threshold");
        const auto r = db::reduceRun(c, runId, h, s);
        out["steady"] = !r.run.flutterObserved;
        out["frequency_hz"] = r.run.frequency ? QJsonValue(*r.run.frequency) : QJsonValue();
        out["tip_deflection_mean_m"] = *r.run.tipDeflectionMean;
        out["tip_deflection_amplitude_m"] = *r.run.tipDeflectionAmplitude;
        out["tip_twist_mean_deg"] = units::radToDeg(*r.run.tipTwistMean);
        out["tip_twist_amplitude_deg"] = units::radToDeg(*r.run.tipTwistAmplitude);
        out["bending_calibration_id"] = double(r.run.bendingCalibrationId);
        out["torsion_calibration_id"] = double(r.run.torsionCalibrationId);
    }
    tx.commit();
    if (p.isSet("json"))
        printJson(out);
    else
        QTextStream(stdout) << "stored " << h.channels.size() << " channel(s), " << h.frames()
                            << " frames for run " << runId
                            << (p.isSet("threshold") ? " and reduced it" : "") << "\n";
    return 0;
}

RegisterCommand regStatic{
    {"import", "static", "static tests and their points (CSV)", false, &importStatic}};
RegisterCommand regRun{
    {"import", "run", "test series and wind-tunnel runs (CSV)", false, &importRun}};
RegisterCommand regVib{
    {"import", "vibration", "vibration tests, one row per mode (CSV)", false, &importVibration}};
RegisterCommand regSignal{
    {"import", "signal", "a run's time-history CSV (optionally reduced)", false, &importSignal}};

}  // namespace
}  // namespace flutter::app
