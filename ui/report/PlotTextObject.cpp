#include "ui/report/PlotTextObject.h"

#include "ui/plots/PlotBuilder.h"
#include "ui/plots/PlotExporter.h"

#include <QPainter>
#include <QTextCursor>
#include <qwt_plot.h>

namespace flutter::ui {
namespace {
constexpr int kPlotIndex = QTextFormat::UserProperty + 1;
}

PlotTextObject::PlotTextObject(QSizeF sizeMm, double devicePxPerMm, QObject* parent)
    : QObject(parent), sizeMm_(sizeMm), pxPerMm_(devicePxPerMm) {}

PlotTextObject::~PlotTextObject() = default;

void PlotTextObject::insert(QTextCursor& cursor, const PlotSpec& spec) {
    plots_.push_back(PlotBuilder::build(spec));
    QTextCharFormat f;
    f.setObjectType(kType);
    f.setProperty(kPlotIndex, static_cast<int>(plots_.size() - 1));
    cursor.insertText(QString(QChar::ObjectReplacementCharacter), f);
}

QSizeF PlotTextObject::intrinsicSize(QTextDocument*, int, const QTextFormat&) {
    return QSizeF(sizeMm_.width() * pxPerMm_, sizeMm_.height() * pxPerMm_);
}

void PlotTextObject::drawObject(QPainter* painter, const QRectF& rect, QTextDocument*, int,
                                const QTextFormat& format) {
    const int index = format.property(kPlotIndex).toInt();
    if (index < 0 || index >= static_cast<int>(plots_.size())) return;
    // The report paints page by page with a clip; a plot laid out on another page is not drawn
    // here (clipped drawing would still put its text into the PDF).
    // (1 px tolerance: the layout's page positions carry rounding.)
    if (painter->hasClipping() && painter->clipBoundingRect().intersected(rect).height() < 1.0)
        return;
    painter->save();
    renderPlotSized(*plots_[static_cast<std::size_t>(index)], *painter, rect, sizeMm_);
    painter->restore();
}

}  // namespace flutter::ui
