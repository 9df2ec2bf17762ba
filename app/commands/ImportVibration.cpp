// flutterlab import vibration --db FILE CSV: vibration tests, one row per mode (the CSV of
// db/VibrationCsv.h, docs/cli/acquisition.md), all or nothing.
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/ImportOptions.h"
#include "core/common/Error.h"
#include "db/Database.h"
#include "db/VibrationCsv.h"
#include "db/VibrationRepository.h"

#include <QTextStream>

namespace flutter::app {
namespace {

int run(const QStringList& args) {
    QCommandLineParser p;
    addImportOptions(p, "CSV: specimen,date,method,mode,frequency_hz,damping_ratio,notes.");
    if (!parseArgs(p, args, "Import vibration tests (one row per mode), all or nothing.")) return 0;
    const ImportFiles f = importFiles(p);
    db::Database d(f.db);
    const auto ids = db::importVibrationCsvFile(d.connection(), f.file);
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
                              {"db", QString::fromStdString(f.db)},
                              {"file", QString::fromStdString(f.file)}});
    else
        QTextStream(stdout) << "imported " << ids.size() << " vibration test(s)\n";
    return 0;
}

RegisterCommand reg{
    {"import", "vibration", "vibration tests, one row per mode (CSV)", false, &run}};

}  // namespace
}  // namespace flutter::app
