#include "app/commands/DbOptions.h"

#include "app/CliOptions.h"
#include "core/common/Error.h"

#include <QFileInfo>

namespace flutter::app {

void addDbOption(QCommandLineParser& p) {
    p.addOption({"db", "The FlutterLab database file.", "FILE"});
}

QString requireDb(const QCommandLineParser& p) {
    if (!p.isSet("db")) throw UsageError("--db FILE is required");
    return p.value("db");
}

void requireExistingDbFile(const QString& path) {
    if (!QFileInfo(path).isFile())
        throw InputError("--db", path.toStdString(), "must be an existing database file");
}

}  // namespace flutter::app
