#pragma once
// Export of a QwtPlot to PNG, SVG or PDF (File ▸ Export ▸ Plot, and the reports' drawings). The
// plot is resized to the requested size before rendering (layout as on paper, not as on screen),
// rendered through QwtPlotRenderer, and the file written atomically. Pens are set explicitly by
// PlotBuilder (never cosmetic) so vector output scales consistently.
#include <QByteArray>
#include <QSizeF>
#include <QString>

#include <optional>

class QwtPlot;
class QPainter;
class QRectF;

namespace flutter::ui {

enum class PlotFormat { Png, Svg, Pdf };

struct PlotExportOptions {
    QSizeF sizeMm{160.0, 100.0};  // drawing size
    int dpi = 150;                // raster resolution (PNG) and PDF device resolution
};

// Format from the file suffix (.png/.svg/.pdf, case-insensitive); nullopt otherwise.
std::optional<PlotFormat> plotFormatForPath(const QString& path);

// In-memory renderings (deterministic for the same plot and options).
QByteArray renderPlot(QwtPlot& plot, PlotFormat format, const PlotExportOptions& options = {});

// Renders plot into rect of painter's device, the way every export and the report do it.
void renderPlotInto(QwtPlot& plot, QPainter& painter, const QRectF& rect);

// The same after resizing plot to sizeMm (at 96 dpi) for the rendering, as every export does.
void renderPlotSized(QwtPlot& plot, QPainter& painter, const QRectF& rect, const QSizeF& sizeMm);

// Writes plot to path in the format given by its suffix. False with error set on an unknown
// suffix or an I/O failure.
bool exportPlot(QwtPlot& plot, const QString& path, const PlotExportOptions& options = {},
                QString* error = nullptr);

}  // namespace flutter::ui
