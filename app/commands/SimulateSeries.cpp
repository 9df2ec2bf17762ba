// flutterlab simulate series --db FILE --specimen CODE --velocities A:B:STEP: a simulated
// constant-root-angle series of wind-tunnel runs by aeroelastic time marching, stored marked
// simulated and reduced through the calibration in force (docs/cli/acquisition.md).
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/SimulateOptions.h"
#include "core/common/Units.h"
#include "db/Database.h"
#include "db/RunRepository.h"
#include "db/SimulatedCampaign.h"

#include <QJsonArray>
#include <QTextStream>
#include <algorithm>

namespace flutter::app {
namespace {

// The rig's series options from the command line.
db::SeriesRigOptions seriesOptions(const QCommandLineParser& p) {
    if (!p.isSet("velocities")) throw UsageError("--velocities is required");
    db::SeriesRigOptions o;
    o.velocities = parseRange(p.value("velocities"), "velocities");
    o.rootAngleRad = units::degToRad(optionalDouble(p, "root-angle-deg", 2));
    o.durationS = optionalDouble(p, "duration", 1);
    o.sampleRateHz = optionalDouble(p, "sample-rate", 400);
    o.settleS = optionalDouble(p, "settle", 1);
    o.amplitudeThresholdV = optionalDouble(p, "threshold", -1);
    o.modes = optionalInt(p, "modes", 2);
    o.gaussPoints = optionalInt(p, "gauss", o.gaussPoints);
    o.modelOptionsJson = p.value("model-options").toStdString();
    o.name = p.value("name").toStdString();
    o.seed = seedOf(p, 3);
    return o;
}

int runSeries(const QStringList& args) {
    QCommandLineParser p;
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
    p.addOption({"model-options",
                 "The series' model options, a JSON object (docs/cli/report.md), e.g. "
                 "{\"cubic_stiffening\":true,\"modes\":2} to predict it with the stored K22^C.",
                 "JSON", "{}"});
    p.addOption({"name", "Series name (default 'SIMULATED CODE root angle DEG deg').", "NAME", ""});
    if (!parseArgs(p, args,
                   "Simulate a constant-root-angle series of wind-tunnel runs by aeroelastic time "
                   "marching, store runs and time histories (simulated = true) and reduce them "
                   "through the calibration in force (if any)."))
        return 0;
    const std::string code = simulatedSpecimen(p);
    const db::SeriesRigOptions o = seriesOptions(p);
    db::Database d(p.value("db").toStdString());
    const auto s = db::simulateSeries(d.connection(), code, o);
    QJsonArray runs;
    for (size_t i = 0; i < s.runIds.size(); ++i) {
        QJsonObject r{{"run_id", double(s.runIds[i])}, {"velocity_mps", o.velocities[i]}};
        const bool aborted =
            std::count(s.abortedRunIds.begin(), s.abortedRunIds.end(), s.runIds[i]) > 0;
        r["aborted"] = aborted;
        const auto stored = db::RunRepository(d.connection()).find(s.runIds[i]);
        r["simulated"] = stored && stored->simulated;
        r["divergence_observed"] = stored && stored->divergenceObserved;
        const auto it =
            std::find_if(s.reduced.begin(), s.reduced.end(),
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
        runs.append(r);
    }
    if (p.isSet("json")) {
        printJson(QJsonObject{{"specimen", QString::fromStdString(code)},
                              {"simulated", true},
                              {"series_id", double(s.seriesId)},
                              {"response_model", QString::fromStdString(s.responseModel)},
                              {"reduced", !s.reduced.empty()},
                              {"amplitude_threshold_v", s.amplitudeThresholdV},
                              {"runs", runs}});
        return 0;
    }
    QTextStream out(stdout);
    out << "SIMULATED series " << s.seriesId << " (" << s.runIds.size()
        << " runs), response model: " << QString::fromStdString(s.responseModel) << "\n";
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
