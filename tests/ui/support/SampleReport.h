#pragma once
// A sample correlation report exercising every block kind (synthetic numbers, not measured
// data): used by the report renderer tests.
#include "ui/report/ReportDocument.h"

namespace flutter::ui::test {

inline const QString kNastySpecimen =
    QStringLiteral("<b>\"O'Brien\" & co<b>");  // no "/": a code names files

// Specimen named kNastySpecimen; frequency table with one non-converged prediction; a flutter
// table; one plot; notes.
ReportDocument sampleReport();

// A report for a series with no runs: empty tables and an empty plot.
ReportDocument emptySeriesReport();

}  // namespace flutter::ui::test
