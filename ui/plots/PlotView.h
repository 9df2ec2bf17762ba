#pragma once
// On-screen plot: the QwtPlot made by PlotBuilder plus interaction (zoom with the left mouse
// button, right button / Escape to zoom out, pan with the middle button, wheel to magnify, a
// picker showing values). Exports go through PlotExporter, exactly like the report's plots.
#include "ui/plots/PlotExporter.h"
#include "ui/plots/PlotSpec.h"

#include <QSet>
#include <QWidget>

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

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void rebaseZoom();
    void applyHidden(QwtPlot& plot, bool remove) const;  // remove: for an export
    void refreshHidden();
    void makeLegendCheckable();

    PlotSpec spec_;
    QwtPlot* plot_ = nullptr;  // owned by this widget
    QwtPlotZoomer* zoomer_ = nullptr;
    ValuePicker* picker_ = nullptr;
    QSet<QString> hidden_;  // legend titles whose curves are hidden
};

}  // namespace flutter::ui
