#include "ui/plots/PlotExporter.h"

#include "ui/common/AtomicFile.h"

#include <QBuffer>
#include <QFileInfo>
#include <QImage>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <qwt_plot.h>
#include <qwt_plot_renderer.h>

#include <cmath>

namespace flutter::ui {
namespace {

constexpr double kMmPerInch = 25.4;
constexpr int kScreenDpi = 96;  // the unit of PlotBuilder's pen widths and symbol sizes

QSize pixels(const QSizeF& mm, int dpi) {
    return QSize(static_cast<int>(std::lround(mm.width() / kMmPerInch * dpi)),
                 static_cast<int>(std::lround(mm.height() / kMmPerInch * dpi)));
}

// Resizes plot to the drawing size for the duration of a rendering, then restores it.
class SizedForRendering {
public:
    SizedForRendering(QwtPlot& plot, const QSizeF& mm) : plot_(plot), old_(plot.size()) {
        // A plot never shown (the report's) gets no resize event, so its axis widgets keep stale
        // geometry, and the renderer takes tick-label border distances from their scale maps:
        // lay out explicitly so a shown and a hidden plot render identically.
        plot_.ensurePolished();
        plot_.resize(pixels(mm, kScreenDpi));
        plot_.updateLayout();
        plot_.replot();
    }
    ~SizedForRendering() {
        plot_.resize(old_);
        plot_.updateLayout();
        plot_.replot();
    }
    SizedForRendering(const SizedForRendering&) = delete;
    SizedForRendering& operator=(const SizedForRendering&) = delete;

private:
    QwtPlot& plot_;
    QSize old_;
};

QByteArray renderPng(QwtPlot& plot, const PlotExportOptions& o) {
    QImage image(pixels(o.sizeMm, o.dpi), QImage::Format_ARGB32);
    const int dpm = static_cast<int>(std::lround(o.dpi / kMmPerInch * 1000.0));
    image.setDotsPerMeterX(dpm);
    image.setDotsPerMeterY(dpm);
    image.fill(Qt::white);
    {
        QPainter painter(&image);
        renderPlotInto(plot, painter, QRectF(QPointF(0, 0), QSizeF(image.size())));
    }
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PNG");
    return bytes;
}

QByteArray renderSvg(QwtPlot& plot, const PlotExportOptions& o) {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    const QSize px = pixels(o.sizeMm, kScreenDpi);
    QSvgGenerator generator;
    generator.setOutputDevice(&buffer);
    generator.setResolution(kScreenDpi);
    generator.setSize(px);
    generator.setViewBox(QRectF(QPointF(0, 0), QSizeF(px)));
    generator.setTitle(plot.title().text());
    generator.setDescription(QStringLiteral("FlutterLab plot"));
    {
        QPainter painter(&generator);
        renderPlotInto(plot, painter, QRectF(QPointF(0, 0), QSizeF(px)));
    }
    return bytes;
}

QByteArray renderPdf(QwtPlot& plot, const PlotExportOptions& o) {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    {
        QPdfWriter writer(&buffer);
        writer.setCreator(QStringLiteral("FlutterLab"));
        writer.setTitle(plot.title().text());
        writer.setResolution(o.dpi);
        writer.setPageSize(QPageSize(o.sizeMm, QPageSize::Millimeter));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0));
        QPainter painter(&writer);
        renderPlotInto(plot, painter, QRectF(QPointF(0, 0), QSizeF(pixels(o.sizeMm, o.dpi))));
    }
    return bytes;
}

}  // namespace

std::optional<PlotFormat> plotFormatForPath(const QString& path) {
    const QString s = QFileInfo(path).suffix().toLower();
    if (s == "png") return PlotFormat::Png;
    if (s == "svg") return PlotFormat::Svg;
    if (s == "pdf") return PlotFormat::Pdf;
    return std::nullopt;
}

void renderPlotInto(QwtPlot& plot, QPainter& painter, const QRectF& rect) {
    QwtPlotRenderer renderer;
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, false);
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardCanvasBackground, false);
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardCanvasFrame, false);
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardLegend, false);
    renderer.render(&plot, &painter, rect);
}

void renderPlotSized(QwtPlot& plot, QPainter& painter, const QRectF& rect, const QSizeF& sizeMm) {
    SizedForRendering sized(plot, sizeMm);
    renderPlotInto(plot, painter, rect);
}

QByteArray renderPlot(QwtPlot& plot, PlotFormat format, const PlotExportOptions& options) {
    SizedForRendering sized(plot, options.sizeMm);
    switch (format) {
    case PlotFormat::Png: return renderPng(plot, options);
    case PlotFormat::Svg: return renderSvg(plot, options);
    case PlotFormat::Pdf: return renderPdf(plot, options);
    }
    return {};
}

bool exportPlot(QwtPlot& plot, const QString& path, const PlotExportOptions& options,
                QString* error) {
    const auto format = plotFormatForPath(path);
    if (!format) {
        if (error) *error = QString("%1: unknown plot format (use .png, .svg or .pdf)").arg(path);
        return false;
    }
    return writeFileAtomically(path, renderPlot(plot, *format, options), error);
}

}  // namespace flutter::ui
