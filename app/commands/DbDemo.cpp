// flutterlab db demo [--db FILE] [--frames-dir DIR]: (re)builds the demo database from the
// bundled data and the NASA frames (docs/cli/db.md).
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "db/DemoDatabase.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QTextStream>

namespace flutter::app {
namespace {

int runDemoDb(const QStringList& args) {
    QCommandLineParser p;
    p.addOption(
        {"db",
         "Where to build it (default: $FLUTTERLAB_DEMO_DB, $XDG_DATA_HOME/FlutterLab/demo.flab or "
         "~/.local/share/FlutterLab/demo.flab).",
         "FILE"});
    p.addOption({"frames-dir",
                 "Folder of the NASA TM-84245 frame_*.csv files (default: $FLUTTERLAB_FRAMES_DIR).",
                 "DIR"});
    if (!parseArgs(p, args,
                   "(Re)build the demo database from the bundled data and the NASA frames."))
        return 0;
    const std::string path =
        p.isSet("db") ? p.value("db").toStdString() : db::defaultDemoDatabasePath();
    const std::string frames =
        p.isSet("frames-dir") ? p.value("frames-dir").toStdString() : db::defaultFramesDir();
    std::vector<std::string> notes;
    db::buildDemoDatabase(path, frames, &notes);
    if (p.isSet("json")) {
        QJsonArray n;
        for (const auto& s : notes) n.append(QString::fromStdString(s));
        printJson(QJsonObject{{"db", QString::fromStdString(path)}, {"notes", n}});
    } else {
        QTextStream o(stdout);
        o << QString::fromStdString(path) << "\n";
        for (const auto& s : notes) o << "  " << QString::fromStdString(s) << "\n";
    }
    return 0;
}

RegisterCommand reg{
    {"db", "demo", "build the demo database (bundled specimens, NASA frames)", false, &runDemoDb}};

}  // namespace
}  // namespace flutter::app
