#pragma once
// Characters the PDF report cannot carry are written as their code point, "[U+1F600]", so a
// name with an emoji stays readable and searchable instead of turning into an empty box or
// nothing: a glyph DejaVu Sans (the font the PDF embeds) lacks, and any character outside the
// Basic Multilingual Plane (Qt 5's PDF writer draws those without their text, so pdftotext,
// search and copy read nothing). Applied to everything the PDF report draws (its text and its
// plots' text), the same on every machine whatever fonts it has installed, so the PDF stays
// deterministic. The HTML report keeps the characters as they are: it is text, and its
// reader's browser has its own fonts.
#include "ui/report/ReportDocument.h"

namespace flutter::ui {

// s with each printable character the PDF cannot carry replaced by "[U+XXXX]" (4 to 6 hex
// digits); whitespace and everything else unchanged.
QString visibleText(const QString& s);

// The same applied to every string of a plot / a report.
PlotSpec withVisibleText(PlotSpec spec);
ReportDocument withVisibleText(ReportDocument doc);

}  // namespace flutter::ui
