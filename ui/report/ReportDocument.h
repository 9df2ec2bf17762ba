#pragma once
// A plain description of a correlation report: title block, sections of paragraphs,
// tables and plots, and a notes list. Renderers (ReportPdf, ReportHtml, ReportCsv) turn it into
// files; none of them adds anything not in the document (no clock, no environment), so the same
// document always gives the same output.
#include "ui/plots/PlotSpec.h"

#include <QString>
#include <QStringList>
#include <utility>
#include <variant>
#include <vector>

namespace flutter::ui {

struct ReportParagraph {
    QString text;
};

struct ReportTable {
    QString caption;
    QStringList headers;
    std::vector<QStringList> rows;  // each as long as headers
    QString emptyText = QStringLiteral("No data: this table has no rows.");
};

struct ReportPlot {
    PlotSpec spec;
    QString caption;
};

using ReportBlock = std::variant<ReportParagraph, ReportTable, ReportPlot>;

struct ReportSection {
    QString heading;
    std::vector<ReportBlock> blocks;

    ReportSection& paragraph(const QString& text);
    ReportSection& table(ReportTable t);
    ReportSection& plot(PlotSpec spec, const QString& caption = {});
};

struct ReportDocument {
    QString title;
    std::vector<std::pair<QString, QString>>
        titleBlock;  // key, value in order (pass the date here)
    std::vector<ReportSection> sections;
    QStringList notes;  // assumed data, simulated data, analyses that did not converge

    ReportSection& addSection(const QString& heading);
    std::vector<const ReportTable*> tables() const;  // in document order
    std::vector<const ReportPlot*> plots() const;
};

}  // namespace flutter::ui
