#include "ui/report/ReportPdf.h"

#include "ui/common/AtomicFile.h"
#include "ui/plots/PlotBuilder.h"
#include "ui/report/PdfDeterminism.h"
#include "ui/report/PlotTextObject.h"

#include <QAbstractTextDocumentLayout>
#include <QBuffer>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QTextCursor>
#include <QTextDocument>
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

class Writer {
public:
    Writer(QTextDocument& doc, PlotTextObject& plots, double pxPerMm)
        : cursor_(&doc), plots_(plots), pxPerMm_(pxPerMm) {}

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
        tf.setBorder(0.2 * pxPerMm_);
        tf.setBorderCollapse(true);
        tf.setBorderStyle(QTextFrameFormat::BorderStyle_Solid);
        tf.setBorderBrush(QColor(120, 120, 120));
        tf.setCellSpacing(0);
        tf.setCellPadding(0.8 * pxPerMm_);
        tf.setHeaderRowCount(headerRow ? 1 : 0);
        tf.setWidth(QTextLength(QTextLength::PercentageLength, 100));
        QTextTable* t = cursor_.insertTable(nRows, cols, tf);
        int r = 0;
        auto put = [&](int row, int col, const QString& text, const QTextCharFormat& f) {
            QTextCursor c = t->cellAt(row, col).firstCursorPosition();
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
        w.block(s.heading, textFormat(13, true), blockFormat(6, 2, pxPerMm));
        for (const auto& b : s.blocks) {
            if (const auto* p = std::get_if<ReportParagraph>(&b)) {
                w.block(p->text, textFormat(10), blockFormat(1, 1, pxPerMm));
            } else if (const auto* t = std::get_if<ReportTable>(&b)) {
                if (!t->caption.isEmpty())
                    w.block(t->caption, textFormat(10, true), blockFormat(3, 1, pxPerMm));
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
    w.block("Notes", textFormat(13, true), blockFormat(6, 2, pxPerMm));
    if (doc.notes.isEmpty()) w.block("None.", textFormat(10), blockFormat(1, 1, pxPerMm));
    for (const auto& n : doc.notes) w.bullet(n);
    w.endList();
}

}  // namespace

QByteArray renderReportPdf(const ReportDocument& doc, const ReportPdfOptions& o) {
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
            Writer w(text, plots, pxPerMm);
            compose(w, doc, pxPerMm);
            batch.endEditBlock();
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
