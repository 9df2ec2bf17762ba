// flutterlab acquire --source demo|sigrok:DRIVER[:CONN]|simulated|file:CSV --map bending=A0,...
// --sample-rate HZ --duration S --db FILE --specimen CODE [...]: records a run's bridge signals
// into the database while it runs and reduces it; flutterlab acquire --scan lists the devices
// (docs/cli.md, "acquire"; docs/acquisition.md).
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/AcquireSession.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/lab/LabVocabulary.h"
#include "db/Database.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"

#ifdef FLUTTERLAB_HAVE_DAQ
#include "daq/SigrokDevices.h"
#include "daq/SourceSpec.h"
#include "db/SimulatedCampaign.h"
#endif

#include <QJsonArray>
#include <QTextStream>

namespace flutter::app {
namespace {

#ifdef FLUTTERLAB_HAVE_DAQ

void addOptions(QCommandLineParser& p) {
    p.addOption({"scan", "List the devices libsigrok finds (with --source: that driver's)."});
    p.addOption({"source", "demo | sigrok:DRIVER[:key=value...] | simulated | file:CSV.", "SOURCE",
                 "demo"});
    p.addOption({"map",
                 "Channel map NAME=CHANNEL,... of a sigrok device (default: bending and "
                 "torsion on its first two analog channels).",
                 "MAP"});
    p.addOption({"sample-rate", "Sample rate [Hz] (a device: 0 or unset = its own).", "HZ"});
    p.addOption({"duration", "Record length [s] (a file: all of it when unset).", "S"});
    p.addOption({"db", "The FlutterLab database file.", "FILE"});
    p.addOption({"specimen", "Specimen code of the run.", "CODE"});
    p.addOption({"series", "Series of a new run (created when missing).", "NAME"});
    p.addOption({"run", "Id of a stored running run to record into (default: a new run).", "ID"});
    p.addOption({"velocity", "Tunnel speed of a new run [m/s].", "MPS", "0"});
    p.addOption({"root-angle-deg", "Root angle of a new run [deg].", "DEG", "0"});
    p.addOption({"zero-before", "Wind-off zero recorded before the run [s].", "S"});
    p.addOption({"zero-after", "Wind-off zero recorded after the run [s].", "S"});
    p.addOption({"threshold",
                 "Steady/unsteady amplitude threshold [output units] (default 0.004; the "
                 "simulated rig: its 20 noise SDs).",
                 "V"});
}

double positiveOption(const QCommandLineParser& p, const QString& name, double fallback) {
    if (!p.isSet(name)) return fallback;
    const double v = requireDouble(p, name);
    if (!(v > 0) || !std::isfinite(v))
        throw UsageError("--" + name.toStdString() + " = '" + p.value(name).toStdString() +
                         "': must be a positive number");
    return v;
}

AcquireRequest requestOf(const QCommandLineParser& p) {
    AcquireRequest r;
    r.source.spec = daq::parseSourceSpec(p.value("source").toStdString());
    if (p.isSet("map")) r.source.map = daq::parseChannelMap(p.value("map").toStdString());
    if (p.isSet("sample-rate")) r.source.sampleRateHz = requireDouble(p, "sample-rate");
    if (r.source.sampleRateHz < 0 || !std::isfinite(r.source.sampleRateHz))
        throw UsageError("--sample-rate = '" + p.value("sample-rate").toStdString() +
                         "': must be a rate in Hz (0: the device's own)");
    r.source.durationS = positiveOption(p, "duration", 0);
    if (r.source.durationS == 0 && r.source.spec.kind != daq::SourceKind::File)
        throw UsageError("--duration S is required (the record length in seconds)");
    if (!p.isSet("db")) throw UsageError("--db FILE is required");
    if (!p.isSet("specimen") && !p.isSet("run")) throw UsageError("--specimen CODE is required");
    r.specimen = p.value("specimen").toStdString();
    r.series = p.value("series").toStdString();
    if (p.isSet("run")) {
        bool ok = false;
        r.runId = p.value("run").toLongLong(&ok);
        if (!ok || r.runId <= 0)
            throw UsageError("--run: '" + p.value("run").toStdString() + "' is not a positive id");
    }
    r.velocity = optionalDouble(p, "velocity", 0);
    r.rootAngleRad = units::degToRad(optionalDouble(p, "root-angle-deg", 0));
    r.zeroBeforeS = positiveOption(p, "zero-before", 0);
    r.zeroAfterS = positiveOption(p, "zero-after", 0);
    if ((r.zeroBeforeS > 0 || r.zeroAfterS > 0) && r.source.spec.kind == daq::SourceKind::File)
        throw UsageError("--zero-before/--zero-after: a file has no wind-off phase to record");
    r.threshold = positiveOption(p, "threshold", -1);
    return r;
}

int runScan(const QCommandLineParser& p) {
    std::vector<daq::SigrokDeviceInfo> found;
    if (p.isSet("source")) {
        const auto spec = daq::parseSourceSpec(p.value("source").toStdString());
        if (spec.kind != daq::SourceKind::Sigrok)
            throw UsageError("--scan --source: only a sigrok device is scanned, not " +
                             spec.text());
        found = daq::scanSigrok(spec.device);
    } else {
        found = daq::scanAllSigrok();
    }
    if (p.isSet("json")) {
        QJsonArray devices;
        for (const auto& d : found) devices.append(toQtJson(d.toJson()));
        printJson(QJsonObject{{"library", QString::fromStdString(daq::sigrokVersion())},
                              {"devices", devices}});
        return 0;
    }
    QTextStream out(stdout);
    out << QString::fromStdString(daq::sigrokVersion()) << ": " << found.size() << " device(s)\n";
    for (const auto& d : found) {
        QStringList analog;
        for (const auto& ch : d.analogChannels()) analog << QString::fromStdString(ch);
        const QString name = QString::fromStdString(d.vendor + " " + d.model).trimmed();
        out << "  " << QString::fromStdString(d.spec) << ": " << name << ", analog channels "
            << analog.join(", ") << "; sample rates " << QString::fromStdString(d.sampleRates)
            << "\n";
    }
    return 0;
}

QJsonValue opt(const std::optional<double>& v, double scale = 1) {
    return v ? QJsonValue(*v * scale) : QJsonValue();
}

// The stored run in the words of `import signal` and `simulate series`, with the recording.
QJsonObject runJson(const AcquireResult& a) {
    const auto& x = a.reduced.run;
    QJsonObject o{{"run_id", double(x.id)},
                  {"series_id", double(x.seriesId)},
                  {"sequence", x.sequence},
                  {"status", QString::fromStdString(lab::toString(x.status))},
                  {"abort_reason", QString::fromStdString(x.abortReason)},
                  {"interrupted", a.interrupted},
                  {"simulated", x.simulated},
                  {"source", QString::fromStdString(a.description)},
                  {"sample_rate_hz", a.sampleRateHz},
                  {"frames", double(a.frames)},
                  {"chunks", double(a.chunks)},
                  {"gaps", double(a.gaps)},
                  {"missing_frames", double(a.missingFrames)},
                  {"dropped_frames", double(a.droppedFrames)},
                  {"wall_s", a.wallSeconds},
                  {"velocity_mps", x.velocity},
                  {"zero_bending_before", opt(x.zeroBendingBefore)},
                  {"zero_torsion_before", opt(x.zeroTorsionBefore)},
                  {"zero_bending_after", opt(x.zeroBendingAfter)},
                  {"zero_torsion_after", opt(x.zeroTorsionAfter)},
                  {"reduced", a.isReduced}};
    QJsonArray channels;  // the record in output units (the reduction's figures)
    for (const auto& ch : a.reduced.reduction.channels)
        channels.append(QJsonObject{{"name", QString::fromStdString(ch.name)},
                                    {"unit", QString::fromStdString(ch.unit)},
                                    {"mean", ch.mean},
                                    {"zeroed_mean", ch.zeroedMean},
                                    {"amplitude", ch.amplitude},
                                    {"amplitude_se", ch.amplitudeSE},
                                    {"peak_frequency_hz", ch.peakFrequencyHz},
                                    {"oscillating", ch.oscillating}});
    o["channels"] = channels;
    o["amplitude_threshold_v"] = *a.thresholdV;
    if (!a.isReduced) {
        o["not_reduced"] = QString::fromStdString(a.notReduced);
        return o;
    }
    o["steady"] = !x.flutterObserved;
    o["frequency_hz"] = opt(x.frequency);
    o["tip_deflection_mean_m"] = opt(x.tipDeflectionMean);
    o["tip_deflection_amplitude_m"] = opt(x.tipDeflectionAmplitude);
    o["tip_twist_mean_deg"] = opt(x.tipTwistMean, units::radToDeg(1.0));
    o["tip_twist_amplitude_deg"] = opt(x.tipTwistAmplitude, units::radToDeg(1.0));
    o["bending_calibration_id"] = double(x.bendingCalibrationId);
    o["torsion_calibration_id"] = double(x.torsionCalibrationId);
    return o;
}

void printText(const AcquireResult& a) {
    const auto& x = a.reduced.run;
    QTextStream out(stdout);
    out << (x.simulated ? "SIMULATED " : "") << "run " << x.id << " (sequence " << x.sequence
        << "): " << QString::fromStdString(lab::toString(x.status))
        << (x.abortReason.empty() ? "" : " (" + QString::fromStdString(x.abortReason) + ")") << ", "
        << a.frames << " frames at " << a.sampleRateHz << " Hz in " << a.chunks << " chunk(s) from "
        << QString::fromStdString(a.description) << "; dropped " << a.droppedFrames << ", missing "
        << a.missingFrames << "\n";
    if (!a.isReduced) {
        if (x.status == lab::RunStatus::Complete)
            out << "  not converted: " << QString::fromStdString(a.notReduced) << "\n";
        for (const auto& ch : a.reduced.reduction.channels)
            out << "  " << QString::fromStdString(ch.name) << ": mean " << ch.mean << " "
                << QString::fromStdString(ch.unit) << ", amplitude " << ch.amplitude << " "
                << QString::fromStdString(ch.unit) << ", peak " << ch.peakFrequencyHz << " Hz\n";
        return;
    }
    out << "  " << (x.flutterObserved ? "unsteady" : "steady");
    if (x.frequency) out << ", " << *x.frequency << " Hz";
    out << "; tip deflection " << *x.tipDeflectionMean << " m mean, " << *x.tipDeflectionAmplitude
        << " m amplitude; twist " << units::radToDeg(*x.tipTwistMean) << " deg mean, "
        << units::radToDeg(*x.tipTwistAmplitude) << " deg amplitude\n";
}

int run(const QStringList& args) {
    QCommandLineParser p;
    addOptions(p);
    if (!parseArgs(p, args,
                   "Record a run's bridge signals from a device (libsigrok), the simulated rig "
                   "or a file into the database while it runs, then reduce it through the "
                   "calibration in force. Ctrl+C stops and keeps the record (run interrupted)."))
        return 0;
    InterruptWatch watch;  // before libsigrok starts a thread
    if (p.isSet("scan")) return runScan(p);
    AcquireRequest r = requestOf(p);
    db::Database d(p.value("db").toStdString());
    auto& c = d.connection();
    if (r.runId > 0 && r.specimen.empty()) {  // the given run's specimen is its series'
        db::requireStoredRun(c, r.runId);
        const auto run = db::RunRepository(c).find(r.runId);
        if (const auto s = db::SeriesRepository(c).find(run->seriesId))
            r.specimen = s->specimenCode;
    }
    if (r.source.spec.kind == daq::SourceKind::Simulated) {
        if (r.specimen.empty()) throw UsageError("--source simulated needs --specimen CODE");
        const auto rig = db::rigSourceSetup(c, r.specimen);
        calibration::RunRigOptions ro;
        ro.velocity = r.velocity;
        ro.rootAngle = r.rootAngleRad;
        ro.sampleRateHz = r.source.sampleRateHz > 0 ? r.source.sampleRateHz : 500;
        ro.startedAt = lab::nowIso();
        r.source.rig = daq::RigInputs{rig.response, rig.instrument, ro};
        if (r.threshold <= 0) r.threshold = rig.amplitudeThresholdV;
    }
    const auto a = acquire(c, r, watch);
    if (p.isSet("json"))
        printJson(runJson(a));
    else
        printText(a);
    if (!a.failure.empty()) throw std::runtime_error(a.failure);
    return 0;
}

#else

int run(const QStringList&) {
    throw std::runtime_error("flutterlab acquire: this build has no acquisition (libsigrok was "
                             "not found when it was built; scripts/install-deps installs it)");
}

#endif

RegisterCommand reg{{"acquire", "",
                     "record a run from a device (libsigrok), the simulated rig or a file", false,
                     &run}};

}  // namespace
}  // namespace flutter::app
