// flutterlab simulate vibration --db FILE --specimen CODE: a simulated vibration test (the model's
// frequencies with scatter, noisy mode shapes), stored marked simulated (docs/cli/acquisition.md).
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/SimulateOptions.h"
#include "db/Database.h"
#include "db/SimulatedCampaign.h"
#include "db/VibrationRepository.h"

#include <QJsonArray>
#include <QTextStream>

namespace flutter::app {
namespace {

int runVibration(const QStringList& args) {
    QCommandLineParser p;
    addSimulateOptions(p);
    p.addOption({"scatter", "Relative SD of the frequency scatter.", "F", "0.01"});
    if (!parseArgs(p, args,
                   "Simulate a vibration test (model frequencies with scatter) and store it."))
        return 0;
    const std::string code = simulatedSpecimen(p);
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

RegisterCommand reg{{"simulate", "vibration", "simulated vibration test", false, &runVibration}};

}  // namespace
}  // namespace flutter::app
