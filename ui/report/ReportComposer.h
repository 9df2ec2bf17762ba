#pragma once
// Correlation reports composed from the lab database (docs/ui/plots-and-reports.md): one per test
// series or per specimen (all its tests). Reads the specimen, its materials, static tests,
// calibration versions, vibration tests and series with their runs through the db repositories,
// runs the predictions (core/structure, core/aeroelastic through core/correlation) and fills a
// ReportDocument; the renderers (ReportPdf, ReportHtml, ReportCsv) turn it into files.
//
// Reproducible: nothing comes from the clock or the environment. The date is passed in
// (ReportContext::date); the same database and context give the same document.
#include "core/numerics/SolverStatus.h"
#include "ui/report/ReportDocument.h"

#include <QString>
#include <QStringList>
#include <optional>

namespace flutter::db {
class Database;
}

namespace flutter::ui {

enum class ReportScope { Series, Specimen };

struct ReportSelection {
    ReportScope scope = ReportScope::Specimen;
    QString name;  // series name or specimen code
};

struct ReportContext {
    QString date;  // shown in the title block, e.g. "2024-05-01" (required)
    // shown as the database; empty: the file's path, or the server database's description
    // (db::describe: host, database, schema version; never a password)
    QString databaseLabel;
    // hex; empty: the file's SHA-256, or for a server database the SHA-256 of its records'
    // canonical export (db::recordsHash, shown as "Records SHA-256")
    QString databaseSha256;
};

// The document for selection. Throws InputError when the series/specimen is not in the
// database (field "series" / "specimen") or the date is empty; Cancelled when progress asks.
ReportDocument composeReport(db::Database& db, const ReportSelection& selection,
                             const ReportContext& context, const ProgressCallback& progress = {});

enum class ReportFormat { Pdf, Html, Csv };
std::optional<ReportFormat> reportFormatFromString(const QString& text);  // "pdf" | "html" | "csv"
QString toString(ReportFormat format);

// Composes and writes the report at path (atomically; CSV: one file per table named from path,
// see writeReportCsv). The GUI's Export ▸ Report calls this in a background thread with its
// own Database connection (one per thread) and a progress callback. Returns false with error
// set on failure (also for bad input or cancellation); files receives the paths written.
bool writeReport(db::Database& db, const ReportSelection& selection, ReportFormat format,
                 const QString& path, const ReportContext& context,
                 const ProgressCallback& progress = {}, QStringList* files = nullptr,
                 QString* error = nullptr);

// Lower-case hex SHA-256 of a file's bytes (QCryptographicHash); empty when unreadable.
QString sha256OfFile(const QString& path);

}  // namespace flutter::ui
