// flutterlab simulate static --db FILE --specimen CODE: a simulated force test and couple test in
// 5 g steps, stored marked simulated (docs/cli/acquisition.md).
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/SimulateOptions.h"
#include "core/common/Units.h"
#include "db/Database.h"
#include "db/SimulatedCampaign.h"

#include <QJsonArray>
#include <QTextStream>

namespace flutter::app {
namespace {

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
    addSimulateOptions(p);
    p.addOption({"number", "Test number in the labels ('SIMULATED force N').", "N", "1"});
    if (!parseArgs(p, args,
                   "Simulate a force test and a couple (moment) test in 5 g steps and store them "
                   "(labelled SIMULATED)."))
        return 0;
    const std::string code = simulatedSpecimen(p);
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

RegisterCommand reg{
    {"simulate", "static", "simulated force and moment tests (5 g steps)", false, &runStatic}};

}  // namespace
}  // namespace flutter::app
