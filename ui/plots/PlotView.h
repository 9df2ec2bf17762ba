#pragma once
// On-screen plot: the QwtPlot made by PlotBuilder plus interaction (zoom with the left mouse
// button, Escape back to the full view, pan with the middle button, wheel to magnify, a picker
// showing values). A measured point tells its run on hover and selects it on a click; runs
// selected elsewhere are ringed. The right button opens the plot's menu: Export PNG/SVG/PDF,
// Copy image, Reset zoom. Exports go through PlotExporter, exactly like the report's plots.
#include "ui/plots/PlotExporter.h"
#include "ui/plots/PlotSpec.h"

#include <QSet>
#include <QVector>
#include <QWidget>
#include <functional>

class QMenu;
class QwtPlot;
class QwtPlotZoomer;

namespace flutter::ui {

class ValuePicker;

class PlotView : public QWidget {
    Q_OBJECT
public:
    explicit PlotView(const PlotSpec& spec, QWidget* parent = nullptr);
    ~PlotView() override;

    const PlotSpec& spec() const { return spec_; }
    void setSpec(const PlotSpec& spec);  // redraw in place (e.g. a run was added to the series)
    QwtPlot& plot() { return *plot_; }
    ValuePicker& picker() { return *picker_; }
    void resetZoom();  // back to the spec's scales
    // Clicking a legend entry hides its curve (every part of a series, its symbols, and
    // everything else with that legend title) or shows it again; the choice survives setSpec
    // (a reload) and applies to exports.
    void setCurveVisible(const QString& legendTitle, bool visible);
    bool isCurveVisible(const QString& legendTitle) const;
    void zoomTo(const QRectF& rect);  // as a rubber band over rect (plot coordinates) does
    bool isZoomed() const;

    // The plot as exported: a plot built afresh from spec() by PlotBuilder (exactly what the
    // report renders) showing the axis ranges currently on screen when zoomed. Exports thus
    // never depend on the window's geometry or state.
    QByteArray render(PlotFormat format, const PlotExportOptions& options = {}) const;
    // Writes render() to path (.png/.svg/.pdf) atomically. No dialog.
    bool exportTo(const QString& path, const PlotExportOptions& options = {},
                  QString* error = nullptr);

    // The hover text of the measured point at pos (canvas pixels): its run's number, velocity,
    // root angle, status and provenance (runDescription); empty where there is no point.
    QString toolTipAt(const QPoint& canvasPos) const;
    QVector<qint64> highlightedRuns() const;
    // The right-button menu (parent owns it): Export PNG…, Export SVG…, Export PDF…, Copy image,
    // Reset zoom. The export entries ask for a path through the chooser (a save dialog unless
    // setExportPathChooser replaced it) and write it with exportTo.
    QMenu* createContextMenu(QWidget* parent);
    using ExportPathChooser = std::function<QString(PlotFormat)>;  // empty path: cancelled
    void setExportPathChooser(ExportPathChooser chooser) { chooser_ = std::move(chooser); }
    void copyImage() const;  // render(Png) to the clipboard

signals:
    void runClicked(qint64 runId);  // a measured point of that run was clicked

public slots:
    // Rings the measured points of those runs (e.g. the runs selected in the runs grid); kept
    // across setSpec, so a reload of the same spec keeps them ringed. Empty: none.
    void setHighlightedRuns(const QVector<qint64>& runIds);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    void rebaseZoom();
    void applyHidden(QwtPlot& plot, bool remove) const;  // remove: for an export
    void refreshHidden();
    void makeLegendCheckable();
    void exportInteractively(PlotFormat format);
    bool canvasEvent(QEvent* event);

    PlotSpec spec_;
    QwtPlot* plot_ = nullptr;          // owned by this widget
    const QObject* canvas_ = nullptr;  // plot_'s canvas, whose events eventFilter reads
    QwtPlotZoomer* zoomer_ = nullptr;
    ValuePicker* picker_ = nullptr;
    QSet<QString> hidden_;  // legend titles whose curves are hidden
    QSet<qint64> highlighted_;
    ExportPathChooser chooser_;
    QPoint pressPos_;  // canvas position of the last left press (a click, not a rubber band)
};

}  // namespace flutter::ui
