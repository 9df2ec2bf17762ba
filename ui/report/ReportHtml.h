#pragma once
// Self-contained HTML of a report: one file, CSS inline, plots as inline SVG drawn
// by the same PlotBuilder/PlotExporter as the screen, every user string escaped.
#include "ui/plots/PlotExporter.h"
#include "ui/report/ReportDocument.h"

#include <QByteArray>

namespace flutter::ui {

// & < > " ' escaped as entities (QString::toHtmlEscaped leaves ' alone).
QString htmlEscape(const QString& text);

QByteArray renderReportHtml(const ReportDocument& doc, const PlotExportOptions& plotOptions = {});
bool writeReportHtml(const ReportDocument& doc, const QString& path, QString* error = nullptr,
                     const PlotExportOptions& plotOptions = {});

}  // namespace flutter::ui
