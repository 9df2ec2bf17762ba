#include "app/commands/ImportOptions.h"

#include "app/CliOptions.h"
#include "db/Database.h"

#include <QJsonObject>
#include <QTextStream>

namespace flutter::app {

void addImportOptions(QCommandLineParser& p, const QString& fileHelp, const QString& dbHelp) {
    p.addOption({"db", dbHelp, "FILE"});
    p.addPositionalArgument("FILE", fileHelp);
}

ImportFiles importFiles(const QCommandLineParser& p) {
    if (!p.isSet("db")) throw UsageError("--db FILE is required");
    if (p.positionalArguments().size() != 1) throw UsageError("exactly one input FILE is required");
    return {p.value("db").toStdString(), p.positionalArguments().front().toStdString()};
}

void printImported(const QCommandLineParser& p, const ImportFiles& f, const std::string& entity,
                   int records, int simulated) {
    if (p.isSet("json"))
        printJson(QJsonObject{{"entity", QString::fromStdString(entity)},
                              {"records", records},
                              {"simulated", simulated > 0},
                              {"simulated_records", simulated},
                              {"db", QString::fromStdString(f.db)},
                              {"file", QString::fromStdString(f.file)}});
    else
        QTextStream(stdout) << "imported " << records << " " << QString::fromStdString(entity)
                            << " record(s) from " << QString::fromStdString(f.file) << "\n";
}

int importCsvEntity(db::CsvEntity e, const QString& what, const QStringList& args) {
    QCommandLineParser p;
    addImportOptions(p, "The CSV file (headers in docs/database.md).");
    if (!parseArgs(p, args,
                   "Import " + what +
                       " into a database: every record is validated first and the whole "
                       "file is written in one transaction (all or nothing)."))
        return 0;
    const ImportFiles f = importFiles(p);
    db::Database d(f.db);
    const auto r = db::importCsvFile(d.connection(), e, f.file);
    printImported(p, f, db::toString(e), r.records, r.simulated);
    return 0;
}

}  // namespace flutter::app
