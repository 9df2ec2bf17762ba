// flutterlab db migrate --db FILE: to the latest schema, one transaction per step
// (docs/cli/db.md).
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/DbOptions.h"
#include "db/Database.h"

#include <QJsonObject>
#include <QTextStream>

namespace flutter::app {
namespace {

int runMigrate(const QStringList& args) {
    QCommandLineParser p;
    addDbOption(p);
    if (!parseArgs(p, args, "Migrate a database to the latest schema (one transaction per step)."))
        return 0;
    db::OpenOptions o;
    o.create = false;
    o.recoverInterrupted = false;
    db::Database d(requireDb(p).toStdString(), o);
    const int from = d.migratedFrom(), to = d.schemaVersion();
    if (p.isSet("json"))
        printJson(
            QJsonObject{{"from_version", from}, {"to_version", to}, {"migrated", from != to}});
    else
        QTextStream(stdout) << (from == to
                                    ? "already at schema version " + QString::number(to)
                                    : "migrated from schema version " + QString::number(from) +
                                          " to " + QString::number(to))
                            << "\n";
    return 0;
}

RegisterCommand reg{
    {"db", "migrate", "migrate a database to the latest schema", false, &runMigrate}};

}  // namespace
}  // namespace flutter::app
