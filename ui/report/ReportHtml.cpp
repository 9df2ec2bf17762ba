#include "ui/report/ReportHtml.h"

#include "ui/common/AtomicFile.h"
#include "ui/plots/PlotBuilder.h"

#include <qwt_plot.h>

namespace flutter::ui {
namespace {

const char* kStyle =
    "body{font-family:sans-serif;max-width:60em;margin:2em auto;color:#111}"
    "h1{font-size:1.6em}h2{font-size:1.25em;border-bottom:1px solid #999;margin-top:1.6em}"
    "table{border-collapse:collapse;margin:0.6em 0}"
    "th,td{border:1px solid #999;padding:0.2em 0.6em;text-align:left}"
    "th{background:#eee}td.missing{color:#a02000;font-style:italic}"
    "caption{caption-side:top;text-align:left;font-weight:bold;padding:0.3em 0}"
    "figure{margin:1em 0}figcaption{font-style:italic}"
    "table.titleblock td:first-child{font-weight:bold}";

// The <svg> element of a plot, without the XML declaration (not allowed inside HTML).
QString inlineSvg(const PlotSpec& spec, const PlotExportOptions& options) {
    auto plot = PlotBuilder::build(spec);
    const QString svg = QString::fromUtf8(renderPlot(*plot, PlotFormat::Svg, options));
    const int start = svg.indexOf("<svg");
    // QSvgGenerator escapes text with QString::toHtmlEscaped, which leaves ' as is; escape it
    // too so every user string in the page is escaped the same way (valid in text and in
    // attribute values alike).
    return start < 0 ? QString() : svg.mid(start).trimmed().replace('\'', "&#39;");
}

QString cell(const QString& tag, const QString& text) {
    const bool missing = tag == "td" && text.startsWith("n/a");
    return QString("<%1%2>%3</%1>").arg(tag, missing ? " class=\"missing\"" : "", htmlEscape(text));
}

QString table(const ReportTable& t) {
    QString out = "<table>\n";
    if (!t.caption.isEmpty()) out += "<caption>" + htmlEscape(t.caption) + "</caption>\n";
    out += "<tr>";
    for (const auto& h : t.headers) out += cell("th", h);
    out += "</tr>\n";
    if (t.rows.empty())
        out += QString("<tr><td colspan=\"%1\" class=\"missing\">%2</td></tr>\n")
                   .arg(std::max(1, static_cast<int>(t.headers.size())))
                   .arg(htmlEscape(t.emptyText));
    for (const auto& r : t.rows) {
        out += "<tr>";
        for (const auto& c : r) out += cell("td", c);
        out += "</tr>\n";
    }
    return out + "</table>\n";
}

}  // namespace

QString htmlEscape(const QString& text) {
    QString out;
    out.reserve(text.size() + text.size() / 8);
    for (const QChar c : text) {
        switch (c.unicode()) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&#39;"; break;
        default: out += c;
        }
    }
    return out;
}

QByteArray renderReportHtml(const ReportDocument& doc, const PlotExportOptions& plotOptions) {
    QString h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                htmlEscape(doc.title) + "</title>\n<style>" + kStyle +
                "</style>\n</head>\n<body>\n";
    h += "<h1>" + htmlEscape(doc.title) + "</h1>\n";
    if (!doc.titleBlock.empty()) {
        h += "<table class=\"titleblock\">\n";
        for (const auto& [k, v] : doc.titleBlock)
            h += "<tr>" + cell("td", k) + cell("td", v) + "</tr>\n";
        h += "</table>\n";
    }
    for (const auto& s : doc.sections) {
        h += "<h2>" + htmlEscape(s.heading) + "</h2>\n";
        for (const auto& b : s.blocks) {
            if (const auto* p = std::get_if<ReportParagraph>(&b))
                h += "<p>" + htmlEscape(p->text) + "</p>\n";
            else if (const auto* t = std::get_if<ReportTable>(&b))
                h += table(*t);
            else if (const auto* pl = std::get_if<ReportPlot>(&b)) {
                h += "<figure>\n" + inlineSvg(pl->spec, plotOptions) + "\n";
                if (pl->spec.isEmpty())
                    h += "<p class=\"missing\">" + htmlEscape(pl->spec.emptyText) + "</p>\n";
                if (!pl->caption.isEmpty())
                    h += "<figcaption>" + htmlEscape(pl->caption) + "</figcaption>\n";
                h += "</figure>\n";
            }
        }
    }
    h += "<h2>Notes</h2>\n";
    if (doc.notes.isEmpty())
        h += "<p>None.</p>\n";
    else {
        h += "<ul>\n";
        for (const auto& n : doc.notes) h += "<li>" + htmlEscape(n) + "</li>\n";
        h += "</ul>\n";
    }
    h += "</body>\n</html>\n";
    return h.toUtf8();
}

bool writeReportHtml(const ReportDocument& doc, const QString& path, QString* error,
                     const PlotExportOptions& plotOptions) {
    return writeFileAtomically(path, renderReportHtml(doc, plotOptions), error);
}

}  // namespace flutter::ui
