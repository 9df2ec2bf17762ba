// flutterlab import signal --db FILE --run ID [--threshold V] CSV: a run's time-history CSV
// (docs/calibration.md §4) stored as its time histories and, with --threshold, reduced through
// the calibration in force into the run's fields (docs/cli/acquisition.md).
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/ImportOptions.h"
#include "core/common/Units.h"
#include "core/io/TimeHistoryCsv.h"
#include "db/Acquisition.h"
#include "db/Database.h"

#include <QTextStream>

namespace flutter::app {
namespace {

void addOptions(QCommandLineParser& p) {
    addImportOptions(p, "Time-history CSV (docs/calibration.md §4).",
                     "The FlutterLab database file.");
    p.addOption({"run", "Id of the stored run the record belongs to.", "ID"});
    p.addOption({"sample-rate",
                 "Sample rate [Hz], > 0 (overrides the file's; required for files without one).",
                 "HZ"});
    p.addOption({"channels",
                 "Channel names of a bare file (no header row), comma separated; a file with a "
                 "header row is refused when they differ from its names.",
                 "NAMES"});
    p.addOption(
        {"threshold", "Reduce the run: steady/unsteady amplitude threshold in output units.", "V"});
}

qlonglong runIdOf(const QCommandLineParser& p) {
    if (!p.isSet("run")) throw UsageError("--run ID is required");
    bool ok = false;
    const qlonglong runId = p.value("run").toLongLong(&ok);
    if (!ok || runId <= 0)
        throw UsageError("--run: '" + p.value("run").toStdString() + "' is not a positive id");
    return runId;
}

// Reduces the stored run through the calibration in force; its fields into out.
void reduce(db::Connection& c, qlonglong runId, const signal::TimeHistory& h, double threshold,
            QJsonObject& out) {
    db::RunReductionSettings s;
    s.amplitudeThreshold = threshold;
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

int run(const QStringList& args) {
    QCommandLineParser p;
    addOptions(p);
    if (!parseArgs(p, args,
                   "Import a run's time-history CSV as its stored time histories (replacing stored "
                   "channels of the same names); with --threshold also "
                   "reduce it through the calibration in force into the run's fields."))
        return 0;
    const ImportFiles f = importFiles(p);
    const qlonglong runId = runIdOf(p);
    signal::TimeHistoryCsvOptions o;
    o.sampleRateHz = optionalDouble(p, "sample-rate", 0);
    if (p.isSet("sample-rate") && !(o.sampleRateHz > 0))
        throw UsageError("--sample-rate = '" + p.value("sample-rate").toStdString() +
                         "': must be a positive rate in Hz");
    if (p.isSet("channels"))
        for (const auto& n : p.value("channels").split(','))
            o.bareChannelNames.push_back(n.trimmed().toStdString());
    db::Database d(f.db);
    auto& c = d.connection();
    db::requireStoredRun(c, runId);  // before reading a long file for a run that is not there
    const auto h = signal::readTimeHistoryCsv(f.file, o);
    QJsonObject out{{"run_id", double(runId)},
                    {"channels", int(h.channels.size())},
                    {"frames", double(h.frames())},
                    {"sample_rate_hz", h.sampleRateHz},
                    {"simulated", h.simulated}};
    db::Transaction tx(c);
    db::storeRunHistory(c, runId, h, true);
    if (p.isSet("threshold")) reduce(c, runId, h, requireDouble(p, "threshold"), out);
    tx.commit();
    if (p.isSet("json"))
        printJson(out);
    else
        QTextStream(stdout) << "stored " << h.channels.size() << " channel(s), " << h.frames()
                            << " frames for run " << runId
                            << (p.isSet("threshold") ? " and reduced it" : "") << "\n";
    return 0;
}

RegisterCommand reg{
    {"import", "signal", "a run's time-history CSV (optionally reduced)", false, &run}};

}  // namespace
}  // namespace flutter::app
