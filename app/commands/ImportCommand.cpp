// flutterlab import <entity> --db FILE FILE: see docs/cli/db.md.
#include "app/CliSupport.h"
#include "app/CommandRegistry.h"
#include "core/common/Error.h"
#include "db/Database.h"
#include "db/LabCsv.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenJson.h"
#include "db/StaticTestRepository.h"
#include "db/VibrationRepository.h"

#include <QCommandLineParser>
#include <QFile>
#include <QJsonObject>
#include <QTextStream>

namespace flutter::app {
namespace {

struct Parsed {
    std::string db, file;
    bool json = false;
};

// Returns false for --help.
bool parse(const QStringList& args, const QString& what, Parsed& out) {
    QCommandLineParser p;
    p.addOption({"db", "The FlutterLab database file (created when missing).", "FILE"});
    p.addPositionalArgument("FILE", "The file to import.");
    if (!parseArgs(p, args,
                   "Import " + what +
                       " into a database: every record is validated first and the whole "
                       "file is written in one transaction (all or nothing)."))
        return false;
    if (!p.isSet("db")) throw UsageError("--db FILE is required");
    if (p.positionalArguments().size() != 1) throw UsageError("exactly one input FILE is required");
    out.db = p.value("db").toStdString();
    out.file = p.positionalArguments().front().toStdString();
    out.json = p.isSet("json");
    return true;
}

void report(const Parsed& a, const std::string& entity, int records, int simulated = 0) {
    if (a.json)
        printJson(QJsonObject{{"entity", QString::fromStdString(entity)},
                              {"records", records},
                              {"simulated", simulated > 0},
                              {"simulated_records", simulated},
                              {"db", QString::fromStdString(a.db)},
                              {"file", QString::fromStdString(a.file)}});
    else
        QTextStream(stdout) << "imported " << records << " " << QString::fromStdString(entity)
                            << " record(s) from " << QString::fromStdString(a.file) << "\n";
}

int importEntity(db::CsvEntity e, const QStringList& args) {
    Parsed a;
    if (!parse(args, QString::fromStdString(db::toString(e)) + " CSV", a)) return 0;
    db::Database d(a.db);
    const auto r = db::importCsvFile(d.connection(), e, a.file);
    report(a, db::toString(e), r.records, r.simulated);
    return 0;
}

int importSpecimenJson(const QStringList& args) {
    Parsed a;
    if (!parse(args, "a specimen JSON document (from `flutterlab db export`)", a)) return 0;
    QFile f(QString::fromStdString(a.file));
    if (!f.open(QIODevice::ReadOnly)) throw InputError("JSON file", a.file, "cannot be opened");
    const QByteArray bytes = f.readAll();
    db::Database d(a.db);
    const std::string code = db::importSpecimenJson(d.connection(), bytes.toStdString());
    // Simulated records the document brought: static and vibration tests, series, runs.
    auto& c = d.connection();
    int simulated = 0;
    for (const auto& t : db::StaticTestRepository(c).forSpecimen(code)) simulated += t.simulated;
    for (const auto& t : db::VibrationRepository(c).forSpecimen(code)) simulated += t.simulated;
    for (const auto& s : db::SeriesRepository(c).forSpecimen(code)) {
        simulated += s.simulated;
        for (const auto& r : db::RunRepository(c).forSeries(s.id)) simulated += r.simulated;
    }
    report(a, "specimen", 1, simulated);
    return 0;
}

#define FLUTTERLAB_IMPORT(var, entity, name, summary)                                              \
    int run_##var(const QStringList& args) { return importEntity(db::CsvEntity::entity, args); }   \
    RegisterCommand reg_##var{{"import", name, summary, false, &run_##var}};

FLUTTERLAB_IMPORT(materials, Materials, "materials", "ply and isotropic materials (CSV)")
FLUTTERLAB_IMPORT(specimens, Specimens, "specimens", "specimens (CSV)")
FLUTTERLAB_IMPORT(gauges, Gauges, "gauges", "strain gauges (CSV)")
FLUTTERLAB_IMPORT(static_points, StaticPoints, "static-points",
                  "static tests and their points (CSV)")
FLUTTERLAB_IMPORT(runs, Runs, "runs", "test series and wind-tunnel runs (CSV)")
FLUTTERLAB_IMPORT(frame, Frame, "frame", "one 2-D airfoil frame (NASA TM-84245 frame CSV)")
FLUTTERLAB_IMPORT(
    mode_shapes, ModeShapes, "mode-shapes",
    "measured mode-shape points of stored vibration tests (CSV: test, mode, x_mm, y_mm, amplitude)")
#undef FLUTTERLAB_IMPORT

RegisterCommand regSpecimen{
    {"import", "specimen", "a whole specimen with its tests (JSON)", false, &importSpecimenJson}};

}  // namespace
}  // namespace flutter::app
