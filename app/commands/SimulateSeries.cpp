// flutterlab simulate series --db FILE --specimen CODE --velocities A:B:STEP: a simulated
// constant-root-angle series of wind-tunnel runs by aeroelastic time marching, stored marked
// simulated and reduced through the calibration in force (docs/cli/acquisition.md).
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/SimulateOptions.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "db/Database.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SimulatedCampaign.h"

#include <QJsonArray>
#include <QTextStream>
#include <algorithm>
#include <cmath>

namespace flutter::app {
namespace {

// "--OPTION = VALUE: RULE" as a usage error.
[[noreturn]] void refuse(const char* option, const QString& value, const std::string& rule) {
    throw UsageError(std::string("--") + option + " = " + value.toStdString() + ": " + rule);
}

// The gust (docs/cli/acquisition.md, "Gust and tap"): on with --gust-rms-deg, its band and seed
// only with it; the core's defaults otherwise (calibration::TurbulenceOptions).
std::optional<calibration::TurbulenceOptions> gustOf(const QCommandLineParser& p) {
    if (!p.isSet("gust-rms-deg")) {
        for (const char* o : {"gust-band", "gust-seed"})
            if (p.isSet(o))
                throw UsageError(std::string("--") + o +
                                 " needs --gust-rms-deg (without it there is no gust)");
        return std::nullopt;
    }
    calibration::TurbulenceOptions t;
    const double rms = optionalDouble(p, "gust-rms-deg", 0);
    if (!(rms > 0) || !std::isfinite(rms))
        refuse("gust-rms-deg", p.value("gust-rms-deg"),
               "the gust's RMS angle of attack [deg] must be > 0 and finite (leave the option "
               "out for no gust)");
    t.rmsAngleRad = units::degToRad(rms);
    if (p.isSet("gust-band")) {
        const QStringList b = p.value("gust-band").split(':');
        bool ok0 = false, ok1 = false;
        const double lo = b.size() == 2 ? b[0].toDouble(&ok0) : 0;
        const double hi = b.size() == 2 ? b[1].toDouble(&ok1) : 0;
        if (!ok0 || !ok1 || !std::isfinite(lo) || !std::isfinite(hi))
            refuse("gust-band", p.value("gust-band"), "must be LO:HI, two numbers [Hz]");
        if (!(lo >= 0)) refuse("gust-band", p.value("gust-band"), "the lower edge must be >= 0 Hz");
        if (!(hi > lo))
            refuse("gust-band", p.value("gust-band"), "the upper edge must exceed the lower edge");
        t.minFrequencyHz = lo;
        t.maxFrequencyHz = hi;
    }
    const int seed = optionalInt(p, "gust-seed", int(t.seed));
    if (seed < 0) refuse("gust-seed", p.value("gust-seed"), "must be >= 0");
    t.seed = unsigned(seed);
    return t;
}

// The tap at the tip: on with --tap-ns; its time must fall inside the record.
void tapOf(const QCommandLineParser& p, db::SeriesRigOptions& o) {
    if (!p.isSet("tap-ns")) {
        for (const char* x : {"tap-time", "tap-chord"})
            if (p.isSet(x))
                throw UsageError(std::string("--") + x +
                                 " needs --tap-ns (without it there is no tap)");
        return;
    }
    o.tapImpulseNs = optionalDouble(p, "tap-ns", 0);
    if (!(o.tapImpulseNs > 0) || !std::isfinite(o.tapImpulseNs))
        refuse("tap-ns", p.value("tap-ns"),
               "the tap's impulse [N s] must be > 0 and finite (leave the option out for no tap)");
    o.tapTimeS = optionalDouble(p, "tap-time", o.tapTimeS);
    if (!(o.tapTimeS >= 0) || !(o.tapTimeS < o.durationS))
        refuse("tap-time", p.isSet("tap-time") ? p.value("tap-time") : "0.1 (the default)",
               "the tap [s into the record] must lie in [0, " + InputError::str(o.durationS) +
                   ") (before the record's end, --duration)");
    o.tapChordPosition = optionalDouble(p, "tap-chord", o.tapChordPosition);
    if (!(o.tapChordPosition >= 0 && o.tapChordPosition <= 1))
        refuse("tap-chord", p.value("tap-chord"),
               "the tap's chord position must lie in [0, 1] (0 = leading edge)");
}

// The rig's series options from the command line.
db::SeriesRigOptions seriesOptions(const QCommandLineParser& p) {
    if (!p.isSet("velocities")) throw UsageError("--velocities is required");
    db::SeriesRigOptions o;
    o.velocities = parseRange(p.value("velocities"), "velocities");
    o.rootAngleRad = units::degToRad(optionalDouble(p, "root-angle-deg", 2));
    o.durationS = optionalDouble(p, "duration", 1);
    if (!(o.durationS > 0) || !std::isfinite(o.durationS))
        refuse("duration", p.value("duration"), "the record length [s] must be > 0");
    o.sampleRateHz = optionalDouble(p, "sample-rate", 400);
    o.settleS = optionalDouble(p, "settle", 1);
    o.amplitudeThresholdV = optionalDouble(p, "threshold", -1);
    o.modes = optionalInt(p, "modes", 2);
    o.gaussPoints = optionalInt(p, "gauss", o.gaussPoints);
    o.stepsPerSecond = optionalDouble(p, "steps-per-second", 0);
    if (!(o.stepsPerSecond >= 0) || !std::isfinite(o.stepsPerSecond))
        refuse("steps-per-second", p.value("steps-per-second"),
               "must be >= 0 (0: the time marching's default)");
    o.modelOptionsJson = p.value("model-options").toStdString();
    o.name = p.value("name").toStdString();
    o.seed = seedOf(p, 3);
    o.turbulence = gustOf(p);
    tapOf(p, o);
    return o;
}

void addSeriesOptions(QCommandLineParser& p) {
    addSimulateOptions(p);
    p.addOption(
        {"root-angle-deg", "Root angle of the constant-root-angle series [deg].", "DEG", "2"});
    p.addOption({"velocities", "Tunnel speeds A:B:STEP or one value [m/s].", "RANGE"});
    p.addOption({"duration", "Record length per run [s].", "S", "1"});
    p.addOption({"sample-rate", "Sample rate of the records [Hz].", "HZ", "400"});
    p.addOption({"settle", "Marched before each record starts [s].", "S", "1"});
    p.addOption(
        {"threshold", "Steady/unsteady amplitude threshold [V] (default 20 noise SDs).", "V"});
    p.addOption({"modes", "Modes of the aeroelastic model.", "N", "2"});
    p.addOption(
        {"gauss", "Gauss points per direction and span segment of the rig's model.", "N", "8"});
    p.addOption(
        {"steps-per-second", "RK4 steps per second of the time marching (0: default).", "N", "0"});
    p.addOption({"gust-rms-deg",
                 "Shake the wing by a band-limited random gust of this RMS angle of attack [deg] "
                 "(off by default).",
                 "DEG"});
    p.addOption({"gust-band", "The gust's band LO:HI [Hz] (default 1:80).", "LO:HI"});
    p.addOption(
        {"gust-seed", "Seed of the gust (each run adds its speed in cm/s; default 1).", "N"});
    p.addOption({"tap-ns",
                 "Tap the tip with this impulse [N s] in every record (off by default): "
                 "a free decay.",
                 "J"});
    p.addOption({"tap-time", "When the tap falls, into the record [s] (default 0.1).", "S"});
    p.addOption({"tap-chord",
                 "Where the tap falls, chord fraction from the leading edge "
                 "(default 0.1).",
                 "P"});
    p.addOption({"model-options",
                 "The series' model options, a JSON object (docs/cli/report.md), e.g. "
                 "{\"cubic_stiffening\":true,\"modes\":2} to predict it with the stored K22^C.",
                 "JSON", "{}"});
    p.addOption({"name", "Series name (default 'SIMULATED CODE root angle DEG deg').", "NAME", ""});
}

// The rig's perturbations as stated in the JSON (null when off).
QJsonValue gustJson(const db::SeriesRigOptions& o) {
    if (!o.turbulence) return QJsonValue();
    const auto& t = *o.turbulence;
    return QJsonObject{{"rms_deg", units::radToDeg(t.rmsAngleRad)},
                       {"min_frequency_hz", t.minFrequencyHz},
                       {"max_frequency_hz", t.maxFrequencyHz},
                       {"components", t.components},
                       {"seed", double(t.seed)}};
}
QJsonValue tapJson(const db::SeriesRigOptions& o) {
    if (!(o.tapImpulseNs > 0)) return QJsonValue();
    return QJsonObject{{"impulse_ns", o.tapImpulseNs},
                       {"time_s", o.tapTimeS},
                       {"chord_position", o.tapChordPosition}};
}

QJsonObject runJson(db::Connection& c, const db::SimulatedSeries& s, const db::SeriesRigOptions& o,
                    size_t i) {
    QJsonObject r{{"run_id", double(s.runIds[i])}, {"velocity_mps", o.velocities[i]}};
    r["aborted"] = std::count(s.abortedRunIds.begin(), s.abortedRunIds.end(), s.runIds[i]) > 0;
    const auto stored = db::RunRepository(c).find(s.runIds[i]);
    r["simulated"] = stored && stored->simulated;
    r["divergence_observed"] = stored && stored->divergenceObserved;
    r["notes"] = stored ? QString::fromStdString(stored->notes) : QString();
    const auto it = std::find_if(s.reduced.begin(), s.reduced.end(),
                                 [&](const db::ReducedRun& x) { return x.run.id == s.runIds[i]; });
    if (it != s.reduced.end()) {
        const auto& x = it->run;
        r["steady"] = !x.flutterObserved;
        r["frequency_hz"] = x.frequency ? QJsonValue(*x.frequency) : QJsonValue();
        r["tip_deflection_mean_m"] = *x.tipDeflectionMean;
        r["tip_deflection_amplitude_m"] = *x.tipDeflectionAmplitude;
        r["tip_twist_mean_deg"] = units::radToDeg(*x.tipTwistMean);
        r["tip_twist_amplitude_deg"] = units::radToDeg(*x.tipTwistAmplitude);
        r["bending_calibration_id"] = double(x.bendingCalibrationId);
        r["torsion_calibration_id"] = double(x.torsionCalibrationId);
    }
    return r;
}

int runSeries(const QStringList& args) {
    QCommandLineParser p;
    addSeriesOptions(p);
    if (!parseArgs(p, args,
                   "Simulate a constant-root-angle series of wind-tunnel runs by aeroelastic time "
                   "marching, store runs and time histories (simulated = true) and reduce them "
                   "through the calibration in force (if any)."))
        return 0;
    const std::string code = simulatedSpecimen(p);
    const db::SeriesRigOptions o = seriesOptions(p);
    db::Database d(p.value("db").toStdString());
    const auto s = db::simulateSeries(d.connection(), code, o);
    const auto series = db::SeriesRepository(d.connection()).find(s.seriesId);
    const QString notes = series ? QString::fromStdString(series->notes) : QString();
    if (p.isSet("json")) {
        QJsonArray runs;
        for (size_t i = 0; i < s.runIds.size(); ++i) runs.append(runJson(d.connection(), s, o, i));
        printJson(QJsonObject{{"specimen", QString::fromStdString(code)},
                              {"simulated", true},
                              {"series_id", double(s.seriesId)},
                              {"series_notes", notes},
                              {"response_model", QString::fromStdString(s.responseModel)},
                              {"gust", gustJson(o)},
                              {"tap", tapJson(o)},
                              {"reduced", !s.reduced.empty()},
                              {"amplitude_threshold_v", s.amplitudeThresholdV},
                              {"runs", runs}});
        return 0;
    }
    QTextStream out(stdout);
    out << "SIMULATED series " << s.seriesId << " (" << s.runIds.size()
        << " runs), response model: " << QString::fromStdString(s.responseModel) << "\n";
    if (o.turbulence)
        out << "  gust seed " << o.turbulence->seed << " (each run adds its speed in cm/s)\n";
    if (s.reduced.empty()) out << "  no calibration in force: runs stored unreduced\n";
    for (const auto& rr : s.reduced)
        out << "  U = " << rr.run.velocity
            << " m/s: " << (rr.run.flutterObserved ? "unsteady" : "steady") << ", twist "
            << units::radToDeg(*rr.run.tipTwistMean) << " deg mean, "
            << units::radToDeg(*rr.run.tipTwistAmplitude) << " deg amplitude\n";
    return 0;
}

RegisterCommand reg{
    {"simulate", "series", "simulated constant-root-angle series of runs", false, &runSeries}};

}  // namespace
}  // namespace flutter::app
