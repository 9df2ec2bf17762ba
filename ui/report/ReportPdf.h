#pragma once
// PDF of a report: QPdfWriter + QTextDocument laid out on A4 pages, plots drawn as
// vector graphics by QwtPlotRenderer (through PlotTextObject), text selectable, "page i of n"
// footers. Deterministic: the PDF's creation date is the one given (default 2000-01-01), never
// the clock, so the same document gives the same bytes. A character DejaVu Sans lacks (an
// emoji) is written as its code point, "[U+1F600]" (VisibleText.h), never dropped.
#include "ui/report/ReportDocument.h"

#include <QByteArray>
#include <QSizeF>

namespace flutter::ui {

struct ReportPdfOptions {
    QSizeF plotSizeMm{160.0, 100.0};
    int dpi = 300;  // device resolution of the layout
    double marginMm = 20.0;
    QString creationDate = "20000101000000";  // yyyyMMddHHmmss written into the PDF Info
};

QByteArray renderReportPdf(const ReportDocument& doc, const ReportPdfOptions& options = {});
bool writeReportPdf(const ReportDocument& doc, const QString& path, QString* error = nullptr,
                    const ReportPdfOptions& options = {});

}  // namespace flutter::ui
