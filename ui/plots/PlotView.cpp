#include "ui/plots/PlotView.h"

#include "ui/common/AtomicFile.h"
#include "ui/plots/PlotBuilder.h"
#include "ui/plots/ValuePicker.h"

#include <QApplication>
#include <QClipboard>
#include <QContextMenuEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHelpEvent>
#include <QImage>
#include <QMenu>
#include <QMessageBox>
#include <QMouseEvent>
#include <QRegularExpression>
#include <QToolTip>
#include <QVBoxLayout>
#include <qwt_legend.h>
#include <qwt_legend_data.h>
#include <qwt_legend_label.h>
#include <qwt_plot.h>
#include <qwt_plot_item.h>
#include <qwt_plot_magnifier.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_zoomer.h>

#include <algorithm>

namespace flutter::ui {

PlotView::PlotView(const PlotSpec& spec, QWidget* parent) : QWidget(parent), spec_(spec) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    plot_ = PlotBuilder::build(spec_, this).release();
    layout->addWidget(plot_);
    QWidget* canvas = plot_->canvas();
    canvas_ = canvas;
    zoomer_ = new QwtPlotZoomer(QwtPlot::xBottom, QwtPlot::yLeft, canvas);
    zoomer_->setTrackerMode(QwtPicker::AlwaysOff);
    zoomer_->setRubberBandPen(QPen(QColor(0, 0, 0), 1.0, Qt::DashLine));
    // The right button opens the plot's menu (Reset zoom is there); Escape still resets the zoom.
    zoomer_->setMousePattern(QwtEventPattern::MouseSelect2, Qt::NoButton);
    auto* panner = new QwtPlotPanner(canvas);
    panner->setMouseButton(Qt::MiddleButton);
    auto* magnifier = new QwtPlotMagnifier(canvas);
    magnifier->setMouseButton(Qt::NoButton);  // wheel only; the right button opens the menu
    picker_ = new ValuePicker(canvas);
    canvas->installEventFilter(this);  // after the zoomer's: sees the events first, lets them on
    canvas->setMouseTracking(true);
    makeLegendCheckable();
    rebaseZoom();
}

// Legend entries stay read-only labels (the same geometry as the exported legend: the screen
// and the paper draw one layout); a click on one is caught here and toggles its curve.
void PlotView::makeLegendCheckable() { refreshHidden(); }

bool PlotView::eventFilter(QObject* watched, QEvent* event) {
    if (watched == canvas_) return canvasEvent(event) || QWidget::eventFilter(watched, event);
    if (event->type() == QEvent::MouseButtonRelease &&
        static_cast<QMouseEvent*>(event)->button() == Qt::LeftButton)
        if (auto* label = qobject_cast<QwtLegendLabel*>(watched)) {
            const QString title = label->data().title().text();
            setCurveVisible(title, hidden_.contains(title));
            return true;
        }
    return QWidget::eventFilter(watched, event);
}

// Hover: the run of the point under the mouse as a tooltip. A left click that did not drag a
// rubber band selects the run of the point under it. Never consumes what the zoomer needs.
bool PlotView::canvasEvent(QEvent* event) {
    switch (event->type()) {
    case QEvent::ToolTip: {
        auto* help = static_cast<QHelpEvent*>(event);
        const QString text = toolTipAt(help->pos());
        if (text.isEmpty())
            QToolTip::hideText();
        else
            QToolTip::showText(help->globalPos(), text, plot_->canvas());
        return true;
    }
    case QEvent::MouseButtonPress: {
        auto* mouse = static_cast<QMouseEvent*>(event);
        if (mouse->button() == Qt::LeftButton) pressPos_ = mouse->pos();
        return false;
    }
    case QEvent::MouseButtonRelease: {
        auto* mouse = static_cast<QMouseEvent*>(event);
        if (mouse->button() != Qt::LeftButton ||
            (mouse->pos() - pressPos_).manhattanLength() > QApplication::startDragDistance())
            return false;
        if (const auto hit = measuredPointAt(*plot_, mouse->pos())) emit runClicked(hit->run.id);
        return false;
    }
    default: return false;
    }
}

QString PlotView::toolTipAt(const QPoint& canvasPos) const {
    const auto hit = measuredPointAt(*plot_, canvasPos);
    return hit ? runDescription(hit->run) : QString();
}

void PlotView::setHighlightedRuns(const QVector<qint64>& runIds) {
    highlighted_ = QSet<qint64>(runIds.begin(), runIds.end());
    highlightRuns(*plot_, highlighted_);
}

QVector<qint64> PlotView::highlightedRuns() const {
    QVector<qint64> out(highlighted_.begin(), highlighted_.end());
    std::sort(out.begin(), out.end());
    return out;
}

QMenu* PlotView::createContextMenu(QWidget* parent) {
    auto* menu = new QMenu(parent);
    const std::pair<QString, PlotFormat> exports[] = {{tr("Export PNG…"), PlotFormat::Png},
                                                      {tr("Export SVG…"), PlotFormat::Svg},
                                                      {tr("Export PDF…"), PlotFormat::Pdf}};
    for (const auto& [text, format] : exports) {
        const PlotFormat f = format;
        menu->addAction(text, this, [this, f] { exportInteractively(f); });
    }
    menu->addSeparator();
    menu->addAction(tr("Copy image"), this, [this] { copyImage(); });
    menu->addAction(tr("Reset zoom"), this, [this] { resetZoom(); });
    return menu;
}

void PlotView::contextMenuEvent(QContextMenuEvent* event) {
    QMenu* menu = createContextMenu(this);
    menu->setAttribute(Qt::WA_DeleteOnClose);
    menu->popup(event->globalPos());
    event->accept();
}

void PlotView::exportInteractively(PlotFormat format) {
    const char* suffix = format == PlotFormat::Png   ? "png"
                         : format == PlotFormat::Svg ? "svg"
                                                     : "pdf";
    QString path;
    if (chooser_) {
        path = chooser_(format);
    } else {
        QString stem = spec_.title.isEmpty() ? QStringLiteral("plot") : spec_.title;
        stem.replace(QRegularExpression("[^A-Za-z0-9._+-]+"), "_");
        path = QFileDialog::getSaveFileName(
            this, tr("Export plot"), QString("%1.%2").arg(stem, suffix),
            tr("%1 image (*.%2)").arg(QString(suffix).toUpper(), suffix));
    }
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += QString(".") + suffix;
    QString error;
    if (!exportTo(path, {}, &error) && !chooser_)
        QMessageBox::warning(this, tr("Export plot"), error);
}

void PlotView::copyImage() const {
    QApplication::clipboard()->setImage(QImage::fromData(render(PlotFormat::Png), "PNG"));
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
    highlightRuns(*plot_, highlighted_);  // a hidden set's points are not ringed
}

bool PlotView::isCurveVisible(const QString& title) const { return !hidden_.contains(title); }

PlotView::~PlotView() = default;

void PlotView::setSpec(const PlotSpec& spec) {
    spec_ = spec;
    PlotBuilder::populate(*plot_, spec_);
    refreshHidden();                      // the hidden curves stay hidden after a reload
    highlightRuns(*plot_, highlighted_);  // and the selected runs stay ringed
    rebaseZoom();
}

void PlotView::resetZoom() {
    PlotBuilder::populate(*plot_, spec_);
    refreshHidden();
    highlightRuns(*plot_, highlighted_);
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
