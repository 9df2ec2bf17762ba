// flutterlab db export --db FILE [--out DIR] [--specimen CODE]: one CSV per entity, one frame
// CSV per airfoil frame, one JSON document per specimen (docs/cli/db.md).
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"
#include "app/commands/DbOptions.h"
#include "db/AirfoilRepository.h"
#include "db/Database.h"
#include "db/LabCsv.h"
#include "db/SpecimenJson.h"
#include "db/SpecimenRepository.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonObject>
#include <QTextStream>

namespace flutter::app {
namespace {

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

RegisterCommand reg{{"db", "export", "export a database as CSV and JSON files", false, &runExport}};

}  // namespace
}  // namespace flutter::app
