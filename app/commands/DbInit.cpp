// flutterlab db init --db URI: creates the FlutterLab schema in an empty PostgreSQL database
// (a file needs no init: it is created on opening) (docs/database.md, "PostgreSQL").
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/DbOptions.h"
#include "core/common/Error.h"
#include "db/Database.h"
#include "db/DatabaseCopy.h"
#include "db/ServerTarget.h"

#include <QJsonObject>
#include <QTextStream>

namespace flutter::app {
namespace {

int runInit(const QStringList& args) {
    QCommandLineParser p;
    addDbOption(p);
    if (!parseArgs(p, args,
                   "Create the FlutterLab schema in an empty PostgreSQL database (--db a libpq "
                   "URI or key=value string; a password only through ~/.pgpass, PGPASSWORD or a "
                   "service file). An existing FlutterLab database is migrated to the latest "
                   "schema; any other database is refused."))
        return 0;
    const std::string target = requireDb(p).toStdString();
    if (!db::isServerTarget(target))
        throw InputError("--db", target,
                         "must be a PostgreSQL connection string (postgresql://HOST/DB or "
                         "host=HOST dbname=DB): a database file is created on opening, by any "
                         "command");
    db::OpenOptions o;
    o.initServer = true;
    o.recoverInterrupted = false;
    db::Database d(target, o);
    const auto desc = db::describe(d);
    const int from = d.migratedFrom();
    if (p.isSet("json")) {
        printJson(QJsonObject{{"database", QString::fromStdString(desc.location)},
                              {"host", QString::fromStdString(desc.host)},
                              {"port", QString::fromStdString(desc.port)},
                              {"dbname", QString::fromStdString(desc.database)},
                              {"from_version", from},
                              {"schema_version", desc.schemaVersion},
                              {"created", from == 0}});
    } else {
        QTextStream(stdout) << QString::fromStdString(desc.summary())
                            << (from == 0                    ? ": created"
                                : from == desc.schemaVersion ? ": already initialised"
                                                             : ": migrated")
                            << "\n";
    }
    return 0;
}

RegisterCommand reg{
    {"db", "init", "create the FlutterLab schema in an empty server database", false, &runInit}};

}  // namespace
}  // namespace flutter::app
