// flutterlab report --db FILE (--series NAME | --specimen CODE) --format pdf|html|csv --out PATH
// (docs/cli/report.md). Renders plots: registered with rendersPlots so main.cpp selects the
// offscreen platform before the application exists.
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/DbOptions.h"
#include "core/common/Error.h"
#include "db/Database.h"
#include "db/DatabaseCopy.h"
#include "db/ServerTarget.h"
#include "ui/report/ReportComposer.h"

#include <QCommandLineParser>
#include <QFileInfo>
#include <QHash>
#include <QJsonArray>
#include <QTextStream>

namespace flutter::app {
namespace {

int runReport(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"db", "The database file (opened read-only: never created or migrated).", "FILE"});
    p.addOption({"series", "Report on this test series.", "NAME"});
    p.addOption({"specimen", "Report on this specimen and all its tests.", "CODE"});
    p.addOption({"format", "pdf, html or csv (csv: one file per table, named from --out).",
                 "FORMAT", "pdf"});
    p.addOption({"out", "Output file.", "PATH"});
    p.addOption({"date", "Date shown in the report (default: today, UTC).", "YYYY-MM-DD"});
    if (!parseArgs(p, args, "Write a correlation report of a series or a specimen.")) return 0;
    // Qt's PDF engine keeps its embedded fonts in a QHash: with the per-process random seed
    // the font objects (and their subset tags) come out in another order in every process, so
    // the same report gave other bytes. A fixed seed, set before any PDF engine exists, makes
    // the bytes reproducible across runs (this process only writes reports).
    qSetGlobalQHashSeed(0);
    if (!p.isSet("db")) throw UsageError("--db FILE is required");
    if (!p.isSet("out")) throw UsageError("--out PATH is required");
    if (p.isSet("series") == p.isSet("specimen"))
        throw UsageError("give exactly one of --series NAME, --specimen CODE");
    const auto format = ui::reportFormatFromString(p.value("format"));
    if (!format)
        throw UsageError("--format must be pdf, html or csv, not '" +
                         p.value("format").toStdString() + "'");
    const QString path = p.value("db");
    requireExistingDbFile(path);
    const QString date = reportDate(p);

    ui::ReportContext ctx;
    ctx.date = date;
    const bool server = db::isServerTarget(path.toStdString());
    if (!server) {  // a server database is named and hashed by the report (db::describe)
        ctx.databaseLabel = QFileInfo(path).fileName();
        ctx.databaseSha256 = ui::sha256OfFile(path);  // the file as given, before opening it
    }
    db::OpenOptions o;
    o.readOnly = true;  // a report only reads: never migrates, works in a read-only folder
    db::Database database(path.toStdString(), o);
    if (server) ctx.databaseSha256 = QString::fromStdString(db::recordsHash(database.connection()));
    const ui::ReportSelection sel{p.isSet("series") ? ui::ReportScope::Series
                                                    : ui::ReportScope::Specimen,
                                  p.isSet("series") ? p.value("series") : p.value("specimen")};
    QStringList files;
    QString error;
    if (!ui::writeReport(database, sel, *format, p.value("out"), ctx, {}, &files, &error))
        throw std::runtime_error(error.toStdString());
    if (p.isSet("json")) {
        QJsonArray a;
        for (const auto& f : files) a.append(QFileInfo(f).absoluteFilePath());
        printJson(QJsonObject{
            {"database", server ? QString::fromStdString(db::printableTarget(path.toStdString()))
                                : QFileInfo(path).absoluteFilePath()},
            {server ? "records_sha256" : "database_sha256", ctx.databaseSha256},
            {"scope", sel.scope == ui::ReportScope::Series ? "series" : "specimen"},
            {"name", sel.name},
            {"format", ui::toString(*format)},
            {"date", date},
            {"files", a}});
    } else {
        QTextStream out(stdout);
        for (const auto& f : files) out << f << "\n";
    }
    return 0;
}

RegisterCommand reg{
    {"report", "", "write a correlation report (pdf, html, csv)", true, &runReport}};

}  // namespace
}  // namespace flutter::app
