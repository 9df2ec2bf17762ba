#pragma once
// The one plot builder (docs/ui/plots-and-reports.md, Plots): a PlotSpec becomes a configured
// QwtPlot. The screen (PlotView) and the report renderer (ui/report) both go through
// build()/populate(), so a plot exported from the screen and one drawn in a report are the same
// drawing.
#include "ui/plots/PlotSpec.h"

#include <QFont>
#include <QPointF>
#include <QSet>
#include <memory>
#include <optional>

class QwtPlot;
class QWidget;
class QPoint;

namespace flutter::ui {

class PlotBuilder {
public:
    // A new plot showing spec: title, axis titles with units, log axes, grid, bottom legend,
    // symbols for experiment, lines for predictions, provenance badges, "no data" text if empty.
    static std::unique_ptr<QwtPlot> build(const PlotSpec& spec, QWidget* parent = nullptr);

    // Replace everything a plot shows by spec (items are deleted and re-created), keeping the
    // widget and whatever interaction helpers are attached to its canvas.
    static void populate(QwtPlot& plot, const PlotSpec& spec);

    // Item titles used for the non-data items (tests and callers find them by title).
    static QString badgeItemTitle() { return QStringLiteral("provenance badges"); }
    static QString emptyItemTitle() { return QStringLiteral("empty plot notice"); }
    static QString simulatedItemTitle() { return QStringLiteral("simulated"); }
    static QString highlightItemTitle() { return QStringLiteral("highlighted runs"); }
};

// A measured point under the mouse: the run it came from and where it is (plot coordinates).
struct PointHit {
    PointRun run;
    QPointF position;
};

// The measured point nearest to canvasPos (canvas pixels) within tolerancePx, among the
// visible symbol sets of plot whose points carry their run; nullopt when there is none.
std::optional<PointHit> measuredPointAt(const QwtPlot& plot, const QPoint& canvasPos,
                                        double tolerancePx = 7.0);

// Rings in highlightColor() around every visible measured point of those runs (an item titled
// highlightItemTitle(), without a legend entry); replaces the rings drawn before.
void highlightRuns(QwtPlot& plot, const QSet<qint64>& runIds);
// A colour no series is drawn in (the palette and the velocity scale leave it out).
QColor highlightColor();

// Tick labels of `axis` with a decimal point and no group separator whatever the locale (the
// builder's axes have them; a plot made elsewhere, e.g. the Live panel's, calls this).
void setPointDecimalTickLabels(QwtPlot& plot, int axis);

// font with ligatures disabled, so text extracted from PDF output reads "fl", not U+FB02.
QFont withoutLigatures(QFont font);

// Number of curves on plot (experiment symbol sets, simulated overlays, prediction parts).
int curveCount(const QwtPlot& plot);

}  // namespace flutter::ui
