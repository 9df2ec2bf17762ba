#include "app/DemoOutputs.h"

#include "core/io/BundledResources.h"
#include "db/Database.h"
#include "db/DemoDatabase.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"
#include "db/VibrationRepository.h"
#include "ui/report/ReportComposer.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QSaveFile>
#include <QTextStream>
#include <stdexcept>

namespace flutter::app {

static QString writeText(const QString& path, const QByteArray& text) {
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(text) != text.size() || !f.commit())
        throw std::runtime_error(("cannot write " + path).toStdString());
    return path;
}

QString demoFramesDir(const QString& framesDir) {
    if (!framesDir.isEmpty()) return framesDir;
    // <src>/build/bin/flutterlab -> <src>
    const QString src = QDir(QCoreApplication::applicationDirPath() + "/../..").absolutePath();
    const QString d = QString::fromStdString(db::defaultFramesDir(src.toStdString()));
    return QFileInfo(d).isDir() ? QDir(d).absolutePath() : QString();
}

// A file-name part: letters, digits, '+', '-', '.', '_' kept, everything else '_'.
static QString fileSafe(const QString& name) {
    QString s;
    for (const QChar c : name)
        s += (c.isLetterOrNumber() || QString("+-._").contains(c)) ? c : QChar('_');
    return s;
}

QStringList writeDemoOutputs(const QString& outDir, const QString& framesDir, const QString& date,
                             QStringList* notes) {
    QStringList files;
    const QString dbPath = outDir + "/demo.flab";
    std::vector<std::string> buildNotes;
    db::buildDemoDatabase(dbPath.toStdString(), demoFramesDir(framesDir).toStdString(),
                          &buildNotes);
    if (notes)
        for (const auto& n : buildNotes) *notes << QString::fromStdString(n);
    files << dbPath;
    // The reference inputs, with their provenance columns, exactly as bundled.
    files << writeText(outDir + "/materials.csv",
                       QByteArray::fromStdString(bundled::materialsCsv()));
    files << writeText(outDir + "/specimens.csv",
                       QByteArray::fromStdString(bundled::specimensCsv()));

    ui::ReportContext ctx;
    ctx.date = date;
    ctx.databaseLabel = "demo.flab";
    ctx.databaseSha256 = ui::sha256OfFile(dbPath);
    db::OpenOptions o;
    o.create = false;
    db::Database database(dbPath.toStdString(), o);
    auto& c = database.connection();
    std::vector<ui::ReportSelection> selections;
    for (const auto& s : db::SpecimenRepository(c).all()) {
        const bool hasTests = !db::StaticTestRepository(c).forSpecimen(s.code).empty() ||
                              !db::VibrationRepository(c).forSpecimen(s.code).empty() ||
                              !db::SeriesRepository(c).forSpecimen(s.code).empty();
        if (hasTests)
            selections.push_back({ui::ReportScope::Specimen, QString::fromStdString(s.code)});
    }
    for (const auto& s : db::SeriesRepository(c).all())
        selections.push_back({ui::ReportScope::Series, QString::fromStdString(s.name)});
    QDir(outDir).mkpath("reports/csv");
    for (const auto& sel : selections) {
        const QString base =
            (sel.scope == ui::ReportScope::Series ? "series-" : "specimen-") + fileSafe(sel.name);
        for (auto format : {ui::ReportFormat::Pdf, ui::ReportFormat::Html, ui::ReportFormat::Csv}) {
            const QString path = format == ui::ReportFormat::Csv
                                     ? outDir + "/reports/csv/" + base + ".csv"
                                     : outDir + "/reports/" + base + "." + ui::toString(format);
            QStringList written;
            QString error;
            if (!ui::writeReport(database, sel, format, path, ctx, {}, &written, &error))
                throw std::runtime_error(("report " + sel.name + ": " + error).toStdString());
            files << written;
        }
    }
    return files;
}

}  // namespace flutter::app
