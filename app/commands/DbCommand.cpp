// flutterlab db check|migrate|export --db FILE: see docs/cli/db.md.
#include "app/CliSupport.h"
#include "app/CommandRegistry.h"
#include "db/AirfoilRepository.h"
#include "db/Database.h"
#include "db/DemoDatabase.h"
#include "db/LabCsv.h"
#include "db/Migrations.h"
#include "db/SpecimenJson.h"
#include "db/SpecimenRepository.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
#include <QTextStream>

namespace flutter::app {
namespace {

QString requireDb(const QCommandLineParser& p) {
    if (!p.isSet("db")) throw UsageError("--db FILE is required");
    return p.value("db");
}

void addDbOption(QCommandLineParser& p) {
    p.addOption({"db", "The FlutterLab database file.", "FILE"});
}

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

int runMigrate(const QStringList& args) {
    QCommandLineParser p;
    addDbOption(p);
    if (!parseArgs(p, args, "Migrate a database to the latest schema (one transaction per step)."))
        return 0;
    db::OpenOptions o;
    o.create = false;
    o.recoverInterrupted = false;
    db::Database d(requireDb(p).toStdString(), o);
    const int from = d.migratedFrom(), to = d.schemaVersion();
    if (p.isSet("json"))
        printJson(
            QJsonObject{{"from_version", from}, {"to_version", to}, {"migrated", from != to}});
    else
        QTextStream(stdout) << (from == to
                                    ? "already at schema version " + QString::number(to)
                                    : "migrated from schema version " + QString::number(from) +
                                          " to " + QString::number(to))
                            << "\n";
    return 0;
}

QString safeName(const std::string& s) {
    QString out;
    for (QChar ch : QString::fromStdString(s))
        out += (ch.isLetterOrNumber() && ch.unicode() < 128) || ch == '-' || ch == '+' ||
                       ch == '_' || ch == '.'
                   ? ch
                   : '_';
    return out;
}

void writeFile(const QString& path, const std::string& text, QJsonArray& files) {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate))
        throw std::runtime_error(("cannot write " + path).toStdString());
    f.write(text.data(), static_cast<qint64>(text.size()));
    files.append(path);
}

int runExport(const QStringList& args) {
    QCommandLineParser p;
    addDbOption(p);
    p.addOption({"out", "Output folder (created if missing).", "DIR", "flutterlab-export"});
    p.addOption({"specimen", "Export only this specimen's JSON document.", "CODE"});
    if (!parseArgs(p, args,
                   "Export a database: one CSV per entity, one frame CSV per airfoil frame and one "
                   "JSON document per specimen with all its tests."))
        return 0;
    db::OpenOptions o;
    o.create = false;
    o.migrate = false;
    o.recoverInterrupted = false;
    db::Database d(requireDb(p).toStdString(), o);
    auto& c = d.connection();
    const QString out = p.value("out");
    if (!QDir().mkpath(out))
        throw std::runtime_error(("cannot create folder " + out).toStdString());
    const QDir dir(out);
    QJsonArray files;
    if (p.isSet("specimen")) {
        const std::string code = p.value("specimen").toStdString();
        writeFile(dir.filePath("specimen_" + safeName(code) + ".json"),
                  db::exportSpecimenJson(c, code), files);
    } else {
        for (auto e : db::allCsvEntities())
            if (e != db::CsvEntity::Frame)
                writeFile(dir.filePath(QString::fromStdString(db::toString(e)) + ".csv"),
                          db::exportCsv(c, e), files);
        for (const auto& name : db::AirfoilRepository(c).frameNames())
            writeFile(dir.filePath("frame_" + safeName(name) + ".csv"), db::exportFrameCsv(c, name),
                      files);
        for (const auto& s : db::SpecimenRepository(c).all())
            writeFile(dir.filePath("specimen_" + safeName(s.code) + ".json"),
                      db::exportSpecimenJson(c, s.code), files);
    }
    if (p.isSet("json")) {
        printJson(QJsonObject{{"out_dir", dir.absolutePath()}, {"files", files}});
    } else {
        QTextStream o2(stdout);
        for (const auto& f : files) o2 << f.toString() << "\n";
    }
    return 0;
}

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

RegisterCommand regDemo{
    {"db", "demo", "build the demo database (bundled specimens, NASA frames)", false, &runDemoDb}};
RegisterCommand regCheck{{"db", "check",
                          "check a database (integrity, foreign keys, schema version)", false,
                          &runCheck}};
RegisterCommand regMigrate{
    {"db", "migrate", "migrate a database to the latest schema", false, &runMigrate}};
RegisterCommand regExport{
    {"db", "export", "export a database as CSV and JSON files", false, &runExport}};

}  // namespace
}  // namespace flutter::app
