#include "app/commands/DbOptions.h"

#include "app/CliOptions.h"
#include "core/common/Error.h"
#include "db/ServerTarget.h"

#include <QFileInfo>

namespace flutter::app {

void addDbOption(QCommandLineParser& p) {
    p.addOption({"db",
                 "The FlutterLab database: a file, or a PostgreSQL server database as a libpq "
                 "URI (postgresql://HOST/DB) or key=value string (host=HOST dbname=DB); a "
                 "password only through ~/.pgpass, PGPASSWORD or a service file.",
                 "DB"});
}

QString requireDb(const QCommandLineParser& p) {
    if (!p.isSet("db")) throw UsageError("--db FILE is required");
    return p.value("db");
}

void requireExistingDbFile(const QString& path) {
    if (db::isServerTarget(path.toStdString())) return;  // the opening checks a server database
    if (!QFileInfo(path).isFile())
        throw InputError("--db", path.toStdString(), "must be an existing database file");
}

}  // namespace flutter::app
