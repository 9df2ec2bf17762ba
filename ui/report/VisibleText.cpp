#include "ui/report/VisibleText.h"

#include "ui/plots/PlotBuilder.h"

#include <QRawFont>
#include <QVector>
#include <variant>

namespace flutter::ui {

QString visibleText(const QString& s) {
    static const QRawFont font = QRawFont::fromFont(withoutLigatures(QFont("DejaVu Sans")));
    bool plain = true;
    for (const QChar c : s) plain = plain && c.unicode() < 0x80;
    if (plain) return s;  // ASCII: always in the font
    QString out;
    for (const uint c : s.toUcs4()) {
        // Outside the Basic Multilingual Plane Qt 5's PDF writer may draw a glyph (DejaVu Sans
        // has the emoticons) but writes no text for it: pdftotext, search and copy read nothing.
        const bool carried = c <= 0xFFFF && font.supportsCharacter(c);
        if (!QChar::isPrint(c) || QChar::isSpace(c) || carried)
            out += QString::fromUcs4(&c, 1);
        else
            out += QString("[U+%1]").arg(c, 4, 16, QChar('0')).toUpper();
    }
    return out;
}

PlotSpec withVisibleText(PlotSpec spec) {
    spec.title = visibleText(spec.title);
    for (PlotAxis* a : {&spec.x, &spec.y}) {
        a->title = visibleText(a->title);
        a->unit = visibleText(a->unit);
    }
    for (auto& e : spec.experiments) e.name = visibleText(e.name);
    for (auto& p : spec.predictions) p.name = visibleText(p.name);
    for (auto& b : spec.badges) b = visibleText(b);
    spec.emptyText = visibleText(spec.emptyText);
    return spec;
}

namespace {

struct Visible {
    void operator()(ReportParagraph& p) const { p.text = visibleText(p.text); }
    void operator()(ReportTable& t) const {
        t.caption = visibleText(t.caption);
        for (auto& h : t.headers) h = visibleText(h);
        for (auto& row : t.rows)
            for (auto& cell : row) cell = visibleText(cell);
        t.emptyText = visibleText(t.emptyText);
    }
    void operator()(ReportPlot& p) const {
        p.spec = withVisibleText(std::move(p.spec));
        p.caption = visibleText(p.caption);
    }
};

}  // namespace

ReportDocument withVisibleText(ReportDocument doc) {
    doc.title = visibleText(doc.title);
    for (auto& [k, v] : doc.titleBlock) k = visibleText(k), v = visibleText(v);
    for (auto& s : doc.sections) {
        s.heading = visibleText(s.heading);
        for (auto& b : s.blocks) std::visit(Visible{}, b);
    }
    for (auto& n : doc.notes) n = visibleText(n);
    return doc;
}

}  // namespace flutter::ui
