#include "ui/plots/PlotView.h"

#include "ui/common/AtomicFile.h"
#include "ui/plots/PlotBuilder.h"
#include "ui/plots/ValuePicker.h"

#include <QMouseEvent>
#include <QVBoxLayout>
#include <qwt_legend.h>
#include <qwt_legend_data.h>
#include <qwt_legend_label.h>
#include <qwt_plot.h>
#include <qwt_plot_item.h>
#include <qwt_plot_magnifier.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_zoomer.h>

namespace flutter::ui {

PlotView::PlotView(const PlotSpec& spec, QWidget* parent) : QWidget(parent), spec_(spec) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    plot_ = PlotBuilder::build(spec_, this).release();
    layout->addWidget(plot_);
    QWidget* canvas = plot_->canvas();
    zoomer_ = new QwtPlotZoomer(QwtPlot::xBottom, QwtPlot::yLeft, canvas);
    zoomer_->setTrackerMode(QwtPicker::AlwaysOff);
    zoomer_->setRubberBandPen(QPen(QColor(0, 0, 0), 1.0, Qt::DashLine));
    auto* panner = new QwtPlotPanner(canvas);
    panner->setMouseButton(Qt::MiddleButton);
    auto* magnifier = new QwtPlotMagnifier(canvas);
    magnifier->setMouseButton(Qt::NoButton);  // wheel only; the right button zooms out
    picker_ = new ValuePicker(canvas);
    makeLegendCheckable();
    rebaseZoom();
}

// Legend entries stay read-only labels (the same geometry as the exported legend: the screen
// and the paper draw one layout); a click on one is caught here and toggles its curve.
void PlotView::makeLegendCheckable() { refreshHidden(); }

bool PlotView::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::MouseButtonRelease &&
        static_cast<QMouseEvent*>(event)->button() == Qt::LeftButton)
        if (auto* label = qobject_cast<QwtLegendLabel*>(watched)) {
            const QString title = label->data().title().text();
            setCurveVisible(title, hidden_.contains(title));
            return true;
        }
    return QWidget::eventFilter(watched, event);
}

void PlotView::applyHidden(QwtPlot& plot, bool remove) const {
    for (QwtPlotItem* item : plot.itemList()) {
        if (item->rtti() != QwtPlotItem::Rtti_PlotCurve) continue;
        const bool hide = hidden_.contains(item->title().text());
        if (hide && remove)
            delete item;  // detaches it: gone from the canvas and the legend
        else
            item->setVisible(!hide);
    }
}

void PlotView::refreshHidden() {
    applyHidden(*plot_, false);
    // Every legend entry takes clicks; a hidden curve's entry is greyed.
    if (auto* legend = qobject_cast<QwtLegend*>(plot_->legend()))
        for (QwtPlotItem* item : plot_->itemList())
            for (QWidget* w : legend->legendWidgets(plot_->itemToInfo(item))) {
                auto* label = qobject_cast<QwtLegendLabel*>(w);
                if (!label) continue;
                label->removeEventFilter(this);
                label->installEventFilter(this);
                label->setCursor(Qt::PointingHandCursor);
                label->setToolTip(tr("Click to hide or show this curve"));
                QPalette pal = label->palette();
                pal.setColor(QPalette::WindowText, hidden_.contains(item->title().text())
                                                       ? QColor(160, 160, 160)
                                                       : QColor(Qt::black));
                pal.setColor(QPalette::Text, pal.color(QPalette::WindowText));
                label->setPalette(pal);
            }
    plot_->replot();
}

void PlotView::setCurveVisible(const QString& title, bool visible) {
    if (visible)
        hidden_.remove(title);
    else
        hidden_.insert(title);
    refreshHidden();
}

bool PlotView::isCurveVisible(const QString& title) const { return !hidden_.contains(title); }

PlotView::~PlotView() = default;

void PlotView::setSpec(const PlotSpec& spec) {
    spec_ = spec;
    PlotBuilder::populate(*plot_, spec_);
    refreshHidden();  // the hidden curves stay hidden after a reload
    rebaseZoom();
}

void PlotView::resetZoom() {
    PlotBuilder::populate(*plot_, spec_);
    refreshHidden();
    rebaseZoom();
}

void PlotView::rebaseZoom() {
    plot_->replot();
    zoomer_->setZoomBase(true);
}

void PlotView::zoomTo(const QRectF& rect) { zoomer_->zoom(rect); }

bool PlotView::isZoomed() const { return zoomer_->zoomRectIndex() > 0; }

QByteArray PlotView::render(PlotFormat format, const PlotExportOptions& options) const {
    auto copy = PlotBuilder::build(spec_);
    applyHidden(*copy, true);  // what is on screen: hidden curves and their entries left out
    if (isZoomed())
        for (int axis : {QwtPlot::xBottom, QwtPlot::yLeft}) {
            const QwtInterval shown = plot_->axisInterval(axis);
            copy->setAxisScale(axis, shown.minValue(), shown.maxValue());
        }
    return renderPlot(*copy, format, options);
}

bool PlotView::exportTo(const QString& path, const PlotExportOptions& options, QString* error) {
    const auto format = plotFormatForPath(path);
    if (!format) {
        if (error) *error = QString("%1: unknown plot format (use .png, .svg or .pdf)").arg(path);
        return false;
    }
    return writeFileAtomically(path, render(*format, options), error);
}

}  // namespace flutter::ui
