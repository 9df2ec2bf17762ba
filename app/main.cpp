// flutterlab: without arguments the desktop application; `flutterlab FILE.flab` or
// `flutterlab --db FILE.flab` the desktop application on that database; otherwise a subcommand
// (see docs/cli.md). Subcommands never need a display: one that renders plots selects the
// offscreen platform before the application object exists.
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "db/ServerTarget.h"
#include "flutterlab/Version.h"
#include "ui/LabWindow.h"

#ifdef FLUTTERLAB_HAVE_DAQ
#include "daq/SigrokDevices.h"
#endif

#include <QApplication>
#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonObject>
#include <QTextStream>
#include <cstdio>
#include <cstdlib>
#include <memory>

using namespace flutter::app;

namespace {

// A command's one-line summary, with its aliases (CommandRegistry's table) noted.
QString summaryLine(const CommandSpec& c) {
    const QStringList aliases = aliasesOf(c);
    return aliases.isEmpty() ? c.summary : c.summary + " (alias: " + aliases.join(", ") + ")";
}

void printTopHelp() {
    QTextStream out(stdout);
    out << "Usage: flutterlab [COMMAND [SUBCOMMAND]] [OPTIONS]\n\n"
           "FlutterLab: aeroelastic test lab notebook and analysis (Dunn 1989 model).\n"
           "Without a command, starts the desktop application.\n\n"
           "Commands:\n";
    for (const auto& g : commandGroups()) {
        out << "  " << QString(g.name).leftJustified(11) << g.summary << "\n";
        for (const auto* c : CommandRegistry::instance().inGroup(g.name))
            if (!c->name.isEmpty())
                out << "      " << QString(c->name).leftJustified(18) << summaryLine(*c) << "\n";
    }
    out << "\nflutterlab FILE.flab (or --db FILE.flab) opens that database in the desktop "
           "application;\na PostgreSQL connection string (postgresql://host/db, or \"host=... "
           "dbname=...\") opens a server database.\n"
           "\nOptions:\n  --help       this text (COMMAND --help for a command's options)\n"
           "  --version    version and git hash (--json for JSON)\n\n"
           "Exit codes: 0 ok, 1 analysis did not converge or data invalid, 2 usage error.\n";
}

void printGroupHelp(const QString& group) {
    QTextStream out(stdout);
    out << "Usage: flutterlab " << group << " SUBCOMMAND [OPTIONS]\n\nSubcommands:\n";
    for (const auto* c : CommandRegistry::instance().inGroup(group))
        out << "  " << QString(c->name).leftJustified(18) << summaryLine(*c) << "\n";
    out << "\nflutterlab " << group << " SUBCOMMAND --help shows a subcommand's options.\n";
}

bool hasDisplay() {
    return !qEnvironmentVariableIsEmpty("DISPLAY") ||
           !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") ||
           !qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM");
}

// The GUI on `database` (empty: the last database, else the demo one, built on first start).
int runGui(int argc, char** argv, const QString& database = {}) {
    if (!hasDisplay()) {
        std::fprintf(stderr, "flutterlab: no display (DISPLAY unset). Use a subcommand, e.g. "
                             "`flutterlab demo --out DIR`, or ./scripts/run --headless.\n");
        return 2;
    }
    QApplication app(argc, argv);
    QApplication::setOrganizationName("FlutterLab");
    QApplication::setApplicationName("FlutterLab");
    flutter::ui::LabWindow w;
    if (database.isEmpty()) {
        w.show();
        w.openInitialDatabase();  // the last database, else the demo one (built on first start)
        return app.exec();
    }
    QString error;
    if (!w.openDatabase(database, false, &error)) {  // no window on a file that is no database
        std::fprintf(stderr, "flutterlab: cannot open the database '%s': %s\n",
                     flutter::db::printableTarget(database.toStdString()).c_str(),
                     qPrintable(error));
        return 2;
    }
    w.show();
    return app.exec();
}

// A database named on the command line must exist: the GUI never creates one from a typo.
int refuseMissingDatabase(const QString& path) {
    std::fprintf(stderr,
                 "flutterlab: no database file '%s'. Create one with File > New database... in "
                 "the application, or build the demo database there with `flutterlab db demo "
                 "--db %s`.\n",
                 qPrintable(path), qPrintable(path));
    return 2;
}

// Words that name a file rather than a command: a path separator or a file suffix.
bool looksLikePath(const QString& arg) {
    return arg.contains('/') || arg.contains('\\') || !QFileInfo(arg).suffix().isEmpty();
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) return runGui(argc, argv);
    const QString first = QString::fromLocal8Bit(argv[1]);
    if (first == "--help" || first == "-h" || first == "help") {
        QCoreApplication app(argc, argv);
        printTopHelp();
        return 0;
    }
    if (first == "--version" || first == "-v") {
        QCoreApplication app(argc, argv);
        const bool json = argc > 2 && QString(argv[2]) == "--json";
#ifdef FLUTTERLAB_HAVE_DAQ
        const QString acquisition = QString::fromStdString(flutter::daq::sigrokVersion());
#else
        const QString acquisition;  // built without libsigrok: no `flutterlab acquire`
#endif
        if (json)
            printJson(QJsonObject{
                {"version", flutter::kVersion},
                {"git_hash", flutter::kGitHash},
                {"acquisition", !acquisition.isEmpty()},
                {"libsigrok", acquisition.isEmpty() ? QJsonValue() : QJsonValue(acquisition)}});
        else
            QTextStream(stdout) << "flutterlab " << flutter::kVersion << " (git "
                                << flutter::kGitHash << "); acquisition: "
                                << (acquisition.isEmpty() ? "not built in (no libsigrok)"
                                                          : acquisition)
                                << "\n";
        return 0;
    }
    if (first == "--db") {  // flutterlab --db FILE: the GUI on FILE
        if (argc < 3) {
            std::fprintf(stderr, "flutterlab --db: expected one database file, e.g. "
                                 "`flutterlab --db lab.flab`\n");
            return 2;
        }
        const QString path = QString::fromLocal8Bit(argv[2]);
        return flutter::db::isOpenableTarget(path.toStdString()) ? runGui(argc, argv, path)
                                                                 : refuseMissingDatabase(path);
    }
    bool knownGroup = false;
    for (const auto& g : commandGroups()) knownGroup |= (first == g.name);
    if (!knownGroup && flutter::db::isOpenableTarget(first.toStdString()))
        return runGui(argc, argv, first);
    if (!knownGroup && looksLikePath(first)) return refuseMissingDatabase(first);
    if (!knownGroup) {
        std::fprintf(stderr, "flutterlab: unknown command '%s' (flutterlab --help lists them)\n",
                     argv[1]);
        return 2;
    }
    auto& reg = CommandRegistry::instance();
    const CommandSpec* spec = reg.find(first, "");
    int consumed = 2;
    if (!spec) {
        const QString second = argc > 2 ? QString::fromLocal8Bit(argv[2]) : QString();
        if (reg.inGroup(first).empty()) {
            std::fprintf(stderr, "flutterlab %s: not available in this build yet\n", argv[1]);
            return 1;
        }
        if (second.isEmpty() || second == "--help" || second == "-h") {
            QCoreApplication app(argc, argv);
            printGroupHelp(first);
            return second.isEmpty() ? 2 : 0;
        }
        spec = reg.find(first, second);
        if (!spec) {
            std::fprintf(stderr, "flutterlab %s: unknown subcommand '%s' (flutterlab %s --help)\n",
                         argv[1], argv[2], argv[1]);
            return 2;
        }
        consumed = 3;
    }
    QStringList args;
    args << (QString("flutterlab ") + first + (spec->name.isEmpty() ? "" : " " + spec->name));
    for (int i = consumed; i < argc; ++i) args << QString::fromLocal8Bit(argv[i]);

    std::unique_ptr<QCoreApplication> app;
    if (spec->rendersPlots) {
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
        app = std::make_unique<QApplication>(argc, argv);
    } else {
        app = std::make_unique<QCoreApplication>(argc, argv);
    }
    return guarded([&] { return spec->run(args); });
}
