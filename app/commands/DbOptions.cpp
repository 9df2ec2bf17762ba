#include "app/commands/DbOptions.h"

#include "app/CliOptions.h"

namespace flutter::app {

void addDbOption(QCommandLineParser& p) {
    p.addOption({"db", "The FlutterLab database file.", "FILE"});
}

QString requireDb(const QCommandLineParser& p) {
    if (!p.isSet("db")) throw UsageError("--db FILE is required");
    return p.value("db");
}

}  // namespace flutter::app
