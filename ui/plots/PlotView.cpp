#include "ui/plots/PlotView.h"

#include "ui/common/AtomicFile.h"
#include "ui/plots/PlotBuilder.h"
#include "ui/plots/ValuePicker.h"

#include <QVBoxLayout>
#include <qwt_plot.h>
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
    rebaseZoom();
}

PlotView::~PlotView() = default;

void PlotView::setSpec(const PlotSpec& spec) {
    spec_ = spec;
    PlotBuilder::populate(*plot_, spec_);
    rebaseZoom();
}

void PlotView::resetZoom() {
    PlotBuilder::populate(*plot_, spec_);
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
