// flutterlab import specimen --db FILE FILE.json: a whole specimen with its tests, as `flutterlab
// db export` writes it (docs/cli/db.md), all or nothing.
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/ImportOptions.h"
#include "core/common/Error.h"
#include "db/Database.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenJson.h"
#include "db/StaticTestRepository.h"
#include "db/VibrationRepository.h"

#include <QFile>

namespace flutter::app {
namespace {

// The simulated records a specimen's document brought: static and vibration tests, series, runs.
int simulatedRecords(db::Connection& c, const std::string& code) {
    int simulated = 0;
    for (const auto& t : db::StaticTestRepository(c).forSpecimen(code)) simulated += t.simulated;
    for (const auto& t : db::VibrationRepository(c).forSpecimen(code)) simulated += t.simulated;
    for (const auto& s : db::SeriesRepository(c).forSpecimen(code)) {
        simulated += s.simulated;
        for (const auto& r : db::RunRepository(c).forSeries(s.id)) simulated += r.simulated;
    }
    return simulated;
}

int run(const QStringList& args) {
    QCommandLineParser p;
    addImportOptions(p, "The specimen JSON document.");
    if (!parseArgs(p, args,
                   "Import a specimen JSON document (from `flutterlab db export`) into a database: "
                   "every record is validated first and the whole file is written in one "
                   "transaction (all or nothing)."))
        return 0;
    const ImportFiles f = importFiles(p);
    QFile in(QString::fromStdString(f.file));
    if (!in.open(QIODevice::ReadOnly)) throw InputError("JSON file", f.file, "cannot be opened");
    const QByteArray bytes = in.readAll();
    db::Database d(f.db);
    const std::string code = db::importSpecimenJson(d.connection(), bytes.toStdString());
    printImported(p, f, "specimen", 1, simulatedRecords(d.connection(), code));
    return 0;
}

RegisterCommand reg{{"import", "specimen", "a whole specimen with its tests (JSON)", false, &run}};

}  // namespace
}  // namespace flutter::app
