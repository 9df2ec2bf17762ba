#pragma once
// The one parser of the `import` commands: --db FILE and one input FILE, then the command's own
// options (docs/cli/db.md, docs/cli/acquisition.md). Every import validates every record first
// and writes the whole file in one transaction (all or nothing).
#include "db/LabCsv.h"

#include <QCommandLineParser>
#include <QString>
#include <QStringList>
#include <string>

namespace flutter::app {

inline const char* const kImportDbHelp = "The FlutterLab database file (created when missing).";

// Adds --db (described by dbHelp) and the positional input FILE (described by fileHelp).
void addImportOptions(QCommandLineParser& p, const QString& fileHelp,
                      const QString& dbHelp = kImportDbHelp);

// The database and the input file given; UsageError when --db or the one FILE is missing.
struct ImportFiles {
    std::string db, file;
};
ImportFiles importFiles(const QCommandLineParser& p);

// The JSON (or text) every record import prints: entity, records, simulated (any of them),
// simulated_records, db, file.
void printImported(const QCommandLineParser& p, const ImportFiles& f, const std::string& entity,
                   int records, int simulated);

// A whole `import ENTITY --db FILE CSV` command of one of db/LabCsv.h's entities; `what`
// describes the file for --help.
int importCsvEntity(db::CsvEntity e, const QString& what, const QStringList& args);

}  // namespace flutter::app
