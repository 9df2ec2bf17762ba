// flutterlab demo --out DIR: builds the demo database into DIR and writes its correlation
// reports headless (see DemoOutputs.h, docs/cli/report.md). Renders plots: rendersPlots = true.
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/DemoOutputs.h"

#include <QCommandLineParser>
#include <QDir>
#include <QHash>
#include <QJsonArray>
#include <QTextStream>

namespace flutter::app {
namespace {

int runDemo(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"out", "Output folder (created if missing).", "DIR", "flutterlab-demo"});
    p.addOption({"frames-dir",
                 "Folder of the NASA TM-84245 frame CSVs (default: "
                 "$FLUTTERLAB_FRAMES_DIR or ../shared/data/mcalister).",
                 "DIR"});
    p.addOption({"date", "Date shown in the reports (default: today, UTC).", "YYYY-MM-DD"});
    if (!parseArgs(p, args, "Build the demo database and write its reports headless.")) return 0;
    // Qt's PDF engine keeps its embedded fonts in a QHash: with the per-process random seed
    // the font objects (and their subset tags) come out in another order in every process, so
    // the same report gave other bytes. A fixed seed, set before any PDF engine exists, makes
    // the bytes reproducible across runs (this process only writes reports).
    qSetGlobalQHashSeed(0);
    const QString date = reportDate(p);
    const QString out = p.value("out");
    if (!QDir().mkpath(out))
        throw std::runtime_error(("cannot create folder " + out).toStdString());
    QStringList notes;
    const QStringList files =
        writeDemoOutputs(QDir(out).absolutePath(), p.value("frames-dir"), date, &notes);
    if (p.isSet("json")) {
        QJsonArray a;
        for (const auto& f : files) a.append(f);
        printJson(QJsonObject{{"out_dir", QDir(out).absolutePath()},
                              {"files", a},
                              {"notes", QJsonArray::fromStringList(notes)}});
    } else {
        QTextStream o(stdout);
        for (const auto& f : files) o << f << "\n";
        for (const auto& n : notes) o << "note: " << n << "\n";
    }
    return 0;
}

RegisterCommand reg{{"demo", "", "build the demo database and write its reports", true, &runDemo}};

}  // namespace
}  // namespace flutter::app
