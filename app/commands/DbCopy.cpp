// flutterlab db copy --from A --to B: a whole notebook between any two backends, in one
// transaction on the target, keeping ids, calibration versions and time histories
// (docs/database.md, "Moving a lab").
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "core/common/Error.h"
#include "db/DatabaseCopy.h"
#include "db/ServerTarget.h"

#include <QJsonObject>
#include <QTextStream>

namespace flutter::app {
namespace {

int runCopy(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"from", "The database to copy: a file or a PostgreSQL connection string.", "DB"});
    p.addOption({"to",
                 "The new database: an absent file, or an empty (or just initialised) "
                 "PostgreSQL database.",
                 "DB"});
    if (!parseArgs(p, args,
                   "Copy a whole notebook between any two backends (SQLite file, PostgreSQL "
                   "server) in one transaction on the target, keeping ids, calibration "
                   "versions and time histories."))
        return 0;
    if (!p.isSet("from") || !p.isSet("to")) throw UsageError("--from DB and --to DB are required");
    const std::string from = p.value("from").toStdString(), to = p.value("to").toStdString();
    const auto report = db::copyDatabase(from, to);
    QJsonObject tables;
    std::int64_t rows = 0;
    for (const auto& [t, n] : report.rowCounts) {
        tables.insert(QString::fromStdString(t), static_cast<qint64>(n));
        rows += n;
    }
    if (p.isSet("json")) {
        printJson(QJsonObject{{"from", QString::fromStdString(db::printableTarget(from))},
                              {"to", QString::fromStdString(db::printableTarget(to))},
                              {"rows", static_cast<qint64>(rows)},
                              {"tables", tables}});
    } else {
        QTextStream(stdout) << "copied " << rows << " rows from "
                            << QString::fromStdString(db::printableTarget(from)) << " to "
                            << QString::fromStdString(db::printableTarget(to)) << "\n";
    }
    return 0;
}

RegisterCommand reg{
    {"db", "copy", "copy a whole notebook between any two backends", false, &runCopy}};

}  // namespace
}  // namespace flutter::app
