// flutterlab db check --db FILE: refusal checks, integrity, foreign keys, row counts; never
// writes (docs/cli/db.md).
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/DbOptions.h"
#include "db/Database.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QTextStream>

namespace flutter::app {
namespace {

int runCheck(const QStringList& args) {
    QCommandLineParser p;
    addDbOption(p);
    if (!parseArgs(p, args,
                   "Check a database: refusal checks, integrity_check, foreign keys, row counts."))
        return 0;
    const auto r = db::checkDatabase(requireDb(p).toStdString());
    if (p.isSet("json")) {
        QJsonObject tables;
        for (const auto& [name, n] : r.rowCounts)
            tables[QString::fromStdString(name)] = static_cast<double>(n);
        QJsonArray invalid;
        for (const auto& [record, rule] : r.invalidRecords)
            invalid.append(QJsonObject{{"record", QString::fromStdString(record)},
                                       {"rule", QString::fromStdString(rule)}});
        printJson(QJsonObject{{"ok", r.ok},
                              {"invalid_records", invalid},
                              {"schema_version", r.schemaVersion},
                              {"latest_schema_version", r.latestVersion},
                              {"integrity", QString::fromStdString(r.integrity)},
                              {"foreign_key_violations", r.foreignKeyViolations},
                              {"tables", tables}});
    } else {
        QTextStream o(stdout);
        o << (r.ok ? "ok" : "PROBLEMS") << ": schema version " << r.schemaVersion << " (latest "
          << r.latestVersion << "), integrity " << QString::fromStdString(r.integrity) << ", "
          << r.foreignKeyViolations << " foreign-key violations\n";
        for (const auto& [name, n] : r.rowCounts)
            o << "  " << QString::fromStdString(name).leftJustified(22) << n << "\n";
        if (!r.invalidRecords.empty())
            o << r.invalidRecords.size() << " stored records break a rule (docs/database.md,"
              << " \"Validation\"); an edit must make them valid:\n";
        for (const auto& [record, rule] : r.invalidRecords)
            o << "  " << QString::fromStdString(record) << ": " << QString::fromStdString(rule)
              << "\n";
        if (r.schemaVersion < r.latestVersion)
            o << "run `flutterlab db migrate --db FILE` to upgrade\n";
    }
    return r.ok ? 0 : 1;
}

RegisterCommand reg{{"db", "check", "check a database (integrity, foreign keys, schema version)",
                     false, &runCheck}};

}  // namespace
}  // namespace flutter::app
