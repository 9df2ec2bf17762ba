// writeReport: compose + render in one call (CLI `report`, `demo`, and the GUI's Export ▸ Report).
#include "core/common/Error.h"
#include "ui/report/ReportComposer.h"
#include "ui/report/ReportCsv.h"
#include "ui/report/ReportHtml.h"
#include "ui/report/ReportPdf.h"

#include <QDate>
#include <exception>

namespace flutter::ui {

std::optional<ReportFormat> reportFormatFromString(const QString& text) {
    const QString t = text.trimmed().toLower();
    if (t == "pdf") return ReportFormat::Pdf;
    if (t == "html") return ReportFormat::Html;
    if (t == "csv") return ReportFormat::Csv;
    return std::nullopt;
}

QString toString(ReportFormat f) {
    switch (f) {
    case ReportFormat::Pdf: return "pdf";
    case ReportFormat::Html: return "html";
    case ReportFormat::Csv: return "csv";
    }
    return {};
}

bool writeReport(db::Database& db, const ReportSelection& selection, ReportFormat format,
                 const QString& path, const ReportContext& context,
                 const ProgressCallback& progress, QStringList* files, QString* error) {
    auto fail = [&](const QString& why) {
        if (error) *error = why;
        return false;
    };
    try {
        // Composition takes most of the time (the analyses): 0..0.9; rendering 0.9..1.
        auto composeProgress = [&](double f, const std::string& m) {
            return !progress || progress(0.9 * f, m);
        };
        const ReportDocument doc = composeReport(db, selection, context, composeProgress);
        if (progress && !progress(0.9, "rendering " + toString(format).toStdString()))
            throw Cancelled();
        QString err;
        QStringList written;
        switch (format) {
        case ReportFormat::Pdf: {
            ReportPdfOptions o;
            // The PDF's creation date is the report's date (reproducible), when it parses.
            const QDate d = QDate::fromString(context.date.left(10), Qt::ISODate);
            if (d.isValid()) o.creationDate = d.toString("yyyyMMdd") + "000000";
            if (!writeReportPdf(doc, path, &err, o)) return fail(err);
            written << path;
            break;
        }
        case ReportFormat::Html:
            if (!writeReportHtml(doc, path, &err)) return fail(err);
            written << path;
            break;
        case ReportFormat::Csv:
            written = writeReportCsv(doc, path, &err);
            if (written.isEmpty()) return fail(err.isEmpty() ? "the report has no table" : err);
            break;
        }
        if (progress) progress(1.0, "written");
        if (files) *files = written;
        return true;
    } catch (const Cancelled& e) {
        return fail(e.what());
    } catch (const std::exception& e) {
        return fail(QString::fromStdString(e.what()));
    }
}

}  // namespace flutter::ui
