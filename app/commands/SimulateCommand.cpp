// flutterlab simulate static|vibration|series --db FILE --specimen CODE ...: the simulated test
// rig (never data; everything it stores is marked simulated). Keys: docs/cli/acquisition.md.
#include "app/CliSupport.h"
#include "app/CommandRegistry.h"
#include "core/common/Units.h"
#include "db/Database.h"
#include "db/RunRepository.h"
#include "db/SimulatedCampaign.h"
#include "db/VibrationRepository.h"

#include <QCommandLineParser>
#include <QJsonArray>
#include <QTextStream>
#include <algorithm>

namespace flutter::app {
namespace {

void addCommon(QCommandLineParser& p) {
    p.addOption({"db", "The FlutterLab database file (the specimen must be stored).", "FILE"});
    p.addOption({"specimen", "Specimen code, e.g. W-0290.", "CODE"});
    p.addOption({"seed", "Seed of the simulated noise.", "N"});
}

std::string requireCommon(const QCommandLineParser& p) {
    for (const char* o : {"db", "specimen"})
        if (!p.isSet(o)) throw UsageError(std::string("--") + o + " is required");
    return p.value("specimen").toStdString();
}

unsigned seedOf(const QCommandLineParser& p, unsigned fallback) {
    const int s = optionalInt(p, "seed", int(fallback));
    if (s < 0) throw UsageError("--seed must be >= 0");
    return unsigned(s);
}

QJsonArray pointsJson(const lab::StaticTest& t) {
    QJsonArray a;
    for (const auto& pt : t.points)
        a.append(QJsonObject{{"sequence", pt.sequence},
                             {"load_n", pt.load ? *pt.load : 0.0},
                             {"weights_kg", pt.weights ? *pt.weights : 0.0},
                             {"deflection_m", pt.deflection ? *pt.deflection : 0.0},
                             {"twist_deg", pt.twist ? units::radToDeg(*pt.twist) : 0.0},
                             {"bending_output_v", pt.bendingOutput},
                             {"torsion_output_v", pt.torsionOutput}});
    return a;
}

int runStatic(const QStringList& args) {
    QCommandLineParser p;
    addCommon(p);
    p.addOption({"number", "Test number in the labels ('SIMULATED force N').", "N", "1"});
    if (!parseArgs(p, args,
                   "Simulate a force test and a couple (moment) test in 5 g steps and store them "
                   "(labelled SIMULATED)."))
        return 0;
    const std::string code = requireCommon(p);
    db::Database d(p.value("db").toStdString());
    const auto rig = db::rigSetup(d.connection(), code);
    const auto s =
        db::simulateStaticTests(d.connection(), code, seedOf(p, 1), optionalInt(p, "number", 1));
    if (p.isSet("json")) {
        printJson(QJsonObject{{"specimen", QString::fromStdString(code)},
                              {"simulated", s.force.simulated && s.moment.simulated},
                              {"force_test_id", double(s.forceTestId)},
                              {"moment_test_id", double(s.momentTestId)},
                              {"force_points", pointsJson(s.force)},
                              {"moment_points", pointsJson(s.moment)},
                              {"rig_cubic_torsion_n_per_m3", rig.cubicTorsion},
                              {"bending_strain_per_m", rig.instrument.bendingStrainPerM},
                              {"torsion_strain_per_rad", rig.instrument.torsionStrainPerRad}});
        return 0;
    }
    QTextStream(stdout) << "SIMULATED static tests of " << QString::fromStdString(code)
                        << ": force test " << s.forceTestId << " (" << s.force.points.size()
                        << " points), moment test " << s.momentTestId << " ("
                        << s.moment.points.size() << " points)\n";
    return 0;
}

int runVibration(const QStringList& args) {
    QCommandLineParser p;
    addCommon(p);
    p.addOption({"scatter", "Relative SD of the frequency scatter.", "F", "0.01"});
    if (!parseArgs(p, args,
                   "Simulate a vibration test (model frequencies with scatter) and store it."))
        return 0;
    const std::string code = requireCommon(p);
    db::Database d(p.value("db").toStdString());
    const auto id = db::simulateVibration(d.connection(), code, optionalDouble(p, "scatter", 0.01),
                                          seedOf(p, 2));
    const auto t = *db::VibrationRepository(d.connection()).find(id);  // as stored
    QJsonArray modes;
    for (const auto& m : t.modes) {
        QJsonArray shape;
        for (const auto& sp : m.shapePoints) shape.append(QJsonArray{sp.x, sp.y, sp.amplitude});
        modes.append(QJsonObject{{"label", QString::fromStdString(m.label)},
                                 {"frequency_hz", m.frequency},
                                 {"shape_points", shape}});
    }
    if (p.isSet("json")) {
        printJson(QJsonObject{{"specimen", QString::fromStdString(code)},
                              {"simulated", t.simulated},
                              {"vibration_test_id", double(id)},
                              {"modes", modes}});
        return 0;
    }
    QTextStream o(stdout);
    o << "SIMULATED vibration test " << id << " of " << QString::fromStdString(code) << ":";
    for (const auto& m : t.modes) o << " " << m.frequency << " Hz";
    o << "\n";
    return 0;
}

int runSeries(const QStringList& args) {
    QCommandLineParser p;
    addCommon(p);
    p.addOption(
        {"root-angle-deg", "Root angle of the constant-root-angle series [deg].", "DEG", "2"});
    p.addOption({"velocities", "Tunnel speeds A:B:STEP or one value [m/s].", "RANGE"});
    p.addOption({"duration", "Record length per run [s].", "S", "1"});
    p.addOption({"sample-rate", "Sample rate of the records [Hz].", "HZ", "400"});
    p.addOption({"settle", "Marched before each record starts [s].", "S", "1"});
    p.addOption(
        {"threshold", "Steady/unsteady amplitude threshold [V] (default 20 noise SDs).", "V"});
    p.addOption({"modes", "Modes of the aeroelastic model.", "N", "2"});
    p.addOption({"name", "Series name (default 'SIMULATED CODE root angle DEG deg').", "NAME", ""});
    if (!parseArgs(p, args,
                   "Simulate a constant-root-angle series of wind-tunnel runs by aeroelastic time "
                   "marching, store runs and time histories (simulated = true) and reduce them "
                   "through the calibration in force (if any)."))
        return 0;
    const std::string code = requireCommon(p);
    if (!p.isSet("velocities")) throw UsageError("--velocities is required");
    db::SeriesRigOptions o;
    o.velocities = parseRange(p.value("velocities"), "velocities");
    o.rootAngleRad = units::degToRad(optionalDouble(p, "root-angle-deg", 2));
    o.durationS = optionalDouble(p, "duration", 1);
    o.sampleRateHz = optionalDouble(p, "sample-rate", 400);
    o.settleS = optionalDouble(p, "settle", 1);
    o.amplitudeThresholdV = optionalDouble(p, "threshold", -1);
    o.modes = optionalInt(p, "modes", 2);
    o.name = p.value("name").toStdString();
    o.seed = seedOf(p, 3);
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

RegisterCommand regStatic{
    {"simulate", "static", "simulated force and moment tests (5 g steps)", false, &runStatic}};
RegisterCommand regVib{{"simulate", "vibration", "simulated vibration test", false, &runVibration}};
RegisterCommand regSeries{
    {"simulate", "series", "simulated constant-root-angle series of runs", false, &runSeries}};

}  // namespace
}  // namespace flutter::app
