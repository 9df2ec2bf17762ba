// flutterlab db export --db FILE [--out DIR] [--specimen CODE]: one CSV per entity, one frame
// CSV per airfoil frame, one JSON document per specimen (docs/cli/db.md).
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/DbOptions.h"
#include "db/Database.h"
#include "db/ExportFolder.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonObject>
#include <QTextStream>
#include <optional>

namespace flutter::app {
namespace {

int runExport(const QStringList& args) {
    QCommandLineParser p;
    addDbOption(p);
    p.addOption({"out", "Output folder: new or empty; written whole or not at all.", "DIR",
                 "flutterlab-export"});
    p.addOption({"specimen", "Export only this specimen's JSON document.", "CODE"});
    if (!parseArgs(p, args,
                   "Export a database: one CSV per entity, one frame CSV per airfoil frame and one "
                   "JSON document per specimen with all its tests."))
        return 0;
    db::OpenOptions o;
    o.readOnly = true;  // only reads: works on a read-only file and folder, never migrates
    db::Database d(requireDb(p).toStdString(), o);
    const std::optional<std::string> only =
        p.isSet("specimen") ? std::optional<std::string>(p.value("specimen").toStdString())
                            : std::nullopt;
    const auto written = db::exportFolder(d.connection(), p.value("out").toStdString(), only);
    QJsonArray files;
    for (const auto& f : written) files.append(QString::fromStdString(f));
    if (p.isSet("json")) {
        printJson(QJsonObject{{"out_dir", QDir(p.value("out")).absolutePath()}, {"files", files}});
    } else {
        QTextStream o2(stdout);
        for (const auto& f : files) o2 << f.toString() << "\n";
    }
    return 0;
}

RegisterCommand reg{{"db", "export", "export a database as CSV and JSON files", false, &runExport}};

}  // namespace
}  // namespace flutter::app
