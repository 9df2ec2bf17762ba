#pragma once
// CSV of every report table: one RFC-4180 file per table, header row first, CRLF
// line ends, UTF-8 without BOM. Byte-identical for the same document.
#include "ui/report/ReportDocument.h"

#include <QByteArray>

namespace flutter::ui {

QByteArray tableToCsv(const ReportTable& table);

// File name of table number index (1-based) for a report written as base (e.g. "out/report.csv"
// -> "out/report-02-natural-frequencies.csv"): the caption reduced to [a-z0-9-].
QString csvPathForTable(const QString& base, int index, const ReportTable& table);

// Writes every table atomically; returns the paths written (empty with error set on failure, or
// when the document has no table).
QStringList writeReportCsv(const ReportDocument& doc, const QString& base,
                           QString* error = nullptr);

}  // namespace flutter::ui
