#include "ui/report/ReportPdf.h"

#include "core/io/NumberText.h"
#include "ui/common/AtomicFile.h"
#include "ui/plots/PlotBuilder.h"
#include "ui/report/PdfDeterminism.h"
#include "ui/report/PlotTextObject.h"
#include "ui/report/VisibleText.h"

#include <QAbstractTextDocumentLayout>
#include <QBuffer>
#include <QFontMetricsF>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QTextBlock>
#include <QTextCursor>
#include <QTextDocument>
#include <QTextFrame>
#include <QTextLayout>
#include <QTextList>
#include <QTextTable>

namespace flutter::ui {
namespace {

constexpr double kFooterMm = 8.0;

QTextCharFormat textFormat(double points, bool bold = false, bool italic = false,
                           QColor colour = Qt::black) {
    QTextCharFormat f;
    f.setFont(withoutLigatures(QFont("DejaVu Sans")));
    f.setFontPointSize(points);
    f.setFontWeight(bold ? QFont::Bold : QFont::Normal);
    f.setFontItalic(italic);
    f.setForeground(colour);
    return f;
}

QTextBlockFormat blockFormat(double topMm, double bottomMm, double pxPerMm,
                             Qt::Alignment align = Qt::AlignLeft) {
    QTextBlockFormat b;
    b.setTopMargin(topMm * pxPerMm);
    b.setBottomMargin(bottomMm * pxPerMm);
    b.setAlignment(align);
    return b;
}

// Column widths from the content (the table is as wide as the text): each column at least its
// widest word (a word is never broken across lines), the rest of the width shared in proportion
// to how much more each column needs to hold its longest cell on one line.
QVector<QTextLength> columnWidths(const QStringList& headers, const std::vector<QStringList>& rows,
                                  int cols, double width, double padding, QPaintDevice* device) {
    const QFontMetricsF body(textFormat(8.5).font(), device),
        head(textFormat(8.5, true).font(), device);
    std::vector<double> minW(cols, 0), prefW(cols, 0);
    auto measure = [&](int c, const QString& text, const QFontMetricsF& fm) {
        for (const auto& w : text.split(' ', Qt::SkipEmptyParts))
            minW[c] = std::max(minW[c], fm.horizontalAdvance(w) + padding);
        prefW[c] = std::max(prefW[c], fm.horizontalAdvance(text) + padding);
    };
    for (int c = 0; c < headers.size() && c < cols; ++c) measure(c, headers[c], head);
    for (const auto& row : rows)
        for (int c = 0; c < row.size() && c < cols; ++c) measure(c, row[c], body);
    // Headers on one line where that fits ("Measured [N/m]", not "Measured [N/" over "m]").
    std::vector<double> withHeader = minW;
    double sumHeader = 0;
    for (int c = 0; c < cols; ++c) {
        if (c < headers.size())
            withHeader[c] = std::max(minW[c], head.horizontalAdvance(headers[c]) + padding);
        sumHeader += withHeader[c];
    }
    if (sumHeader <= width) minW = withHeader;
    // Narrow columns first: one whose longest cell fits in a fair share of the width left gets
    // it whole (a title block's keys stay on one line beside a long value), repeatedly.
    std::vector<double> w(cols, -1);
    double left = width;
    for (bool fixedOne = true; fixedOne;) {
        fixedOne = false;
        int open = 0;
        for (int c = 0; c < cols; ++c) open += w[c] < 0;
        for (int c = 0; c < cols && open > 0; ++c)
            if (w[c] < 0 && prefW[c] <= left / open) {
                w[c] = prefW[c], left -= prefW[c], fixedOne = true;
                break;
            }
    }
    double sumMin = 0, sumPref = 0, sumFixed = 0;
    for (int c = 0; c < cols; ++c)
        if (w[c] < 0)
            sumMin += minW[c], sumPref += prefW[c];
        else
            sumFixed += w[c];
    for (int c = 0; c < cols; ++c) {
        if (w[c] >= 0) {
            // Every column fitted whole: share the spare width alike.
            if (sumPref == 0 && sumFixed > 0) w[c] += (width - sumFixed) * w[c] / sumFixed;
            continue;
        }
        if (sumMin <= left)
            w[c] =
                minW[c] + (left - sumMin) * (prefW[c] - minW[c]) / std::max(1e-9, sumPref - sumMin);
        else  // even the words do not fit: scale them down (the widest words break)
            w[c] = minW[c] * left / sumMin;
    }
    QVector<QTextLength> out;
    for (int c = 0; c < cols; ++c)
        out.push_back(QTextLength(QTextLength::PercentageLength, 100.0 * w[c] / width));
    return out;
}

// A table cell that holds a decimal number (numtext's reading rule) is right-aligned.
bool numeric(const QString& cell) {
    return numtext::parseDouble(cell.trimmed().toStdString()).has_value();
}

class Writer {
public:
    Writer(QTextDocument& doc, PlotTextObject& plots, double pxPerMm, QPaintDevice* device,
           double width)
        : cursor_(&doc), plots_(plots), pxPerMm_(pxPerMm), device_(device), width_(width) {}

    // A heading (section title, table caption): kept on the page of what follows it.
    void heading(const QString& text, const QTextCharFormat& f, const QTextBlockFormat& b) {
        block(text, f, b);
        headings_.push_back(cursor_.block().blockNumber());
    }
    const std::vector<int>& headings() const { return headings_; }

    void block(const QString& text, const QTextCharFormat& f, const QTextBlockFormat& b) {
        if (!first_)
            cursor_.insertBlock(b, f);
        else {
            cursor_.setBlockFormat(b);
            cursor_.setBlockCharFormat(f);
        }
        first_ = false;
        cursor_.insertText(text, f);
    }

    void table(const QStringList& headers, const std::vector<QStringList>& rows,
               const QString& empty, bool headerRow) {
        block(QString(), textFormat(4), blockFormat(0, 0, pxPerMm_));
        int cols = std::max(1, static_cast<int>(headers.size()));
        for (const auto& row : rows) cols = std::max(cols, static_cast<int>(row.size()));
        const int nRows =
            static_cast<int>(rows.size()) + (headerRow ? 1 : 0) + (rows.empty() ? 1 : 0);
        QTextTableFormat tf;
        // Qt scales a table's border and padding from 96 dpi to the device (as CSS px): give
        // them in those units, so that 0.8 mm is 0.8 mm on paper.
        const double cssPerMm = 96.0 / 25.4;
        tf.setBorder(1.0);  // one CSS px, 0.26 mm (Qt drops a border under one px)
        tf.setBorderCollapse(true);
        tf.setBorderStyle(QTextFrameFormat::BorderStyle_Solid);
        tf.setBorderBrush(QColor(120, 120, 120));
        tf.setCellSpacing(0);
        tf.setCellPadding(0.8 * cssPerMm);
        tf.setHeaderRowCount(headerRow ? 1 : 0);
        tf.setWidth(QTextLength(QTextLength::PercentageLength, 100));
        if (!rows.empty())
            tf.setColumnWidthConstraints(
                columnWidths(headers, rows, cols, width_, 2.5 * pxPerMm_, device_));
        QTextTable* t = cursor_.insertTable(nRows, cols, tf);
        int r = 0;
        auto put = [&](int row, int col, const QString& text, const QTextCharFormat& f) {
            QTextCursor c = t->cellAt(row, col).firstCursorPosition();
            if (row >= (headerRow ? 1 : 0) && numeric(text)) {
                QTextBlockFormat right = c.blockFormat();
                right.setAlignment(Qt::AlignRight);
                c.setBlockFormat(right);
            }
            c.insertText(text, f);
        };
        if (headerRow) {
            for (int c = 0; c < headers.size(); ++c) put(0, c, headers[c], textFormat(8.5, true));
            r = 1;
        }
        if (rows.empty()) {
            t->mergeCells(r, 0, 1, cols);
            put(r, 0, empty, textFormat(8.5, false, true, QColor(160, 32, 0)));
        }
        for (const auto& row : rows) {
            for (int c = 0; c < row.size() && c < cols; ++c)
                put(r, c, row[c],
                    row[c].startsWith("n/a") ? textFormat(8.5, false, true, QColor(160, 32, 0))
                                             : textFormat(8.5));
            ++r;
        }
        cursor_.movePosition(QTextCursor::End);
    }

    void plot(const PlotSpec& spec) {
        block(QString(), textFormat(10), blockFormat(3, 1, pxPerMm_, Qt::AlignHCenter));
        plots_.insert(cursor_, spec);
    }

    void bullet(const QString& text) {
        block(text, textFormat(10), blockFormat(0.5, 0.5, pxPerMm_));
        if (!list_) {
            QTextListFormat lf;
            lf.setStyle(QTextListFormat::ListDisc);
            list_ = cursor_.createList(lf);
        } else {
            list_->add(cursor_.block());
        }
    }
    void endList() { list_ = nullptr; }

private:
    QTextCursor cursor_;
    PlotTextObject& plots_;
    double pxPerMm_;
    QPaintDevice* device_;
    double width_;
    std::vector<int> headings_;
    bool first_ = true;
    QTextList* list_ = nullptr;
};

void compose(Writer& w, const ReportDocument& doc, double pxPerMm) {
    w.block(doc.title, textFormat(18, true), blockFormat(0, 4, pxPerMm));
    if (!doc.titleBlock.empty()) {
        std::vector<QStringList> rows;
        for (const auto& [k, v] : doc.titleBlock) rows.push_back({k, v});
        w.table({}, rows, {}, false);
    }
    for (const auto& s : doc.sections) {
        w.heading(s.heading, textFormat(13, true), blockFormat(6, 2, pxPerMm));
        for (const auto& b : s.blocks) {
            if (const auto* p = std::get_if<ReportParagraph>(&b)) {
                w.block(p->text, textFormat(10), blockFormat(1, 1, pxPerMm));
            } else if (const auto* t = std::get_if<ReportTable>(&b)) {
                if (!t->caption.isEmpty())
                    w.heading(t->caption, textFormat(10, true), blockFormat(3, 1, pxPerMm));
                w.table(t->headers, t->rows, t->emptyText, true);
            } else if (const auto* pl = std::get_if<ReportPlot>(&b)) {
                w.plot(pl->spec);
                if (pl->spec.isEmpty())
                    w.block(pl->spec.emptyText, textFormat(9, false, true, QColor(160, 32, 0)),
                            blockFormat(0, 1, pxPerMm, Qt::AlignHCenter));
                if (!pl->caption.isEmpty())
                    w.block(pl->caption, textFormat(9, false, true),
                            blockFormat(0, 2, pxPerMm, Qt::AlignHCenter));
            }
        }
    }
    w.heading("Notes", textFormat(13, true), blockFormat(6, 2, pxPerMm));
    if (doc.notes.isEmpty()) w.block("None.", textFormat(10), blockFormat(1, 1, pxPerMm));
    for (const auto& n : doc.notes) w.bullet(n);
    w.endList();
}

// The page a block starts on: the top of its first line (blocks inside a table frame included).
int pageOf(const QTextBlock& b, double bodyHeight) {
    const QTextLayout* l = b.layout();
    QPointF origin = l ? l->position() : QPointF();
    for (QTextFrame* f = b.document()->frameAt(b.position()); f && f->parentFrame();
         f = f->parentFrame())
        origin += b.document()->documentLayout()->frameBoundingRect(f).topLeft();
    return static_cast<int>(origin.y() / bodyHeight);
}

// The first block after a heading that holds something (text, a plot, a table's first cell).
QTextBlock follower(const QTextBlock& heading) {
    for (QTextBlock b = heading.next(); b.isValid(); b = b.next())
        if (!b.text().isEmpty() || QTextCursor(b).currentTable()) return b;
    return {};
}

// A heading never ends a page alone: one that lies on an earlier page than what follows it
// starts a new page. Repeated until no heading moves (each pass can only push content down).
void keepHeadingsWithNext(QTextDocument& text, const std::vector<int>& headings,
                          double bodyHeight) {
    for (size_t pass = 0; pass <= headings.size(); ++pass) {
        bool moved = false;
        for (int n : headings) {
            QTextBlock h = text.findBlockByNumber(n);
            const QTextBlock next = follower(h);
            if (!next.isValid() || h.blockFormat().pageBreakPolicy() != QTextFormat::PageBreak_Auto)
                continue;
            if (pageOf(h, bodyHeight) >= pageOf(next, bodyHeight)) continue;
            QTextCursor c(h);
            QTextBlockFormat f = h.blockFormat();
            f.setPageBreakPolicy(QTextFormat::PageBreak_AlwaysBefore);
            c.setBlockFormat(f);
            moved = true;
            break;  // the layout below has moved: look again from the start
        }
        if (!moved) return;
    }
}

}  // namespace

QByteArray renderReportPdf(const ReportDocument& source, const ReportPdfOptions& o) {
    const ReportDocument doc = withVisibleText(source);  // no glyph the font lacks is dropped
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    {
        QPdfWriter writer(&buffer);
        writer.setCreator(QStringLiteral("FlutterLab"));
        writer.setTitle(doc.title);
        writer.setResolution(o.dpi);
        writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
                                         QMarginsF(o.marginMm, o.marginMm, o.marginMm, o.marginMm),
                                         QPageLayout::Millimeter));
        const double pxPerMm = o.dpi / 25.4;
        const double width = writer.width();
        const double bodyHeight = writer.height() - kFooterMm * pxPerMm;

        QTextDocument text;
        text.setUndoRedoEnabled(false);
        text.documentLayout()->setPaintDevice(&writer);
        text.setDocumentMargin(0);
        text.setDefaultFont(withoutLigatures(QFont("DejaVu Sans", 10)));
        text.setPageSize(QSizeF(width, bodyHeight));
        PlotTextObject plots(o.plotSizeMm, pxPerMm);
        text.documentLayout()->registerHandler(PlotTextObject::kType, &plots);
        {
            // One edit block: the layout runs once at the end, not after every insertion
            // (which made long tables quadratic).
            QTextCursor batch(&text);
            batch.beginEditBlock();
            Writer w(text, plots, pxPerMm, &writer, width);
            compose(w, doc, pxPerMm);
            batch.endEditBlock();
            keepHeadingsWithNext(text, w.headings(), bodyHeight);
        }

        QPainter painter(&writer);
        const int pages = text.pageCount();
        const QTextCharFormat footer = textFormat(8, false, false, QColor(90, 90, 90));
        for (int i = 0; i < pages; ++i) {
            if (i > 0) writer.newPage();
            painter.save();
            painter.translate(0, -i * bodyHeight);
            QAbstractTextDocumentLayout::PaintContext ctx;
            ctx.clip = QRectF(0, i * bodyHeight, width, bodyHeight);
            painter.setClipRect(ctx.clip);  // PlotTextObject skips plots outside the page
            ctx.palette.setColor(QPalette::Text, Qt::black);
            text.documentLayout()->draw(&painter, ctx);
            painter.restore();
            painter.setFont(footer.font());
            painter.setPen(QPen(footer.foreground().color(), 0.25 * pxPerMm));
            painter.drawText(QRectF(0, bodyHeight, width, kFooterMm * pxPerMm),
                             Qt::AlignRight | Qt::AlignBottom,
                             QString("%1 — page %2 of %3").arg(doc.title).arg(i + 1).arg(pages));
        }
    }
    return withFixedPdfDates(bytes, o.creationDate);
}

bool writeReportPdf(const ReportDocument& doc, const QString& path, QString* error,
                    const ReportPdfOptions& o) {
    return writeFileAtomically(path, renderReportPdf(doc, o), error);
}

}  // namespace flutter::ui
