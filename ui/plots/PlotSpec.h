#pragma once
// A plain description of one correlation plot: experiment as symbols, predictions as
// lines, provenance badges. No Qwt here: PlotBuilder turns a PlotSpec into a QwtPlot, both for the
// screen and for the report renderer, so the two are the same drawing by construction.
//
// Conventions of the thesis' plots (Dunn 1989, Figures 14-26): measured points are symbols,
// hollow where the motion was steady and filled where it was unsteady (flutter / LCO); analysis is
// drawn as lines, solid and dashed for two model variants (e.g. without / with cubic stiffening).
// Numbers in a PlotSpec are in the units the axes show (the factories in PlotKinds.h convert
// from SI via core/common/Units.h).
#include <QColor>
#include <QString>
#include <QStringList>
#include <optional>
#include <utility>
#include <vector>

namespace flutter::ui {

struct PlotAxis {
    PlotAxis() = default;
    PlotAxis(QString title_, QString unit_ = {}, bool logarithmic_ = false)
        : title(std::move(title_)), unit(std::move(unit_)), logarithmic(logarithmic_) {}

    QString title;  // e.g. "Tip deflection"
    QString unit;   // e.g. "mm"; empty for dimensionless quantities
    bool logarithmic = false;
    std::optional<double> min;  // fixed range when both are set; autoscale otherwise
    std::optional<double> max;
    QString label() const { return unit.isEmpty() ? title : QString("%1 [%2]").arg(title, unit); }
};

enum class SymbolShape { Circle, Square, Triangle, Diamond, Cross };
enum class LineStyle { Solid, Dashed, Dotted, DashDot };

struct PlotPoint {
    double x = 0.0;
    double y = 0.0;
    bool unsteady = false;   // filled symbol (flutter / LCO observed); hollow = steady
    bool simulated = false;  // generated data, not measured: marked on the plot and badged
};

// Measured data: drawn as symbols only.
struct ExperimentSeries {
    QString name;
    std::vector<PlotPoint> points;
    SymbolShape shape = SymbolShape::Circle;
    std::optional<QColor> color;  // palette colour by series index when unset
    double symbolSize = 8.0;      // px at 96 dpi
};

struct XY {
    double x = 0.0;
    double y = 0.0;
};

// Analysis: one or more polylines (parts) sharing one legend entry, e.g. all node lines of a
// mode. Parts are drawn separately so they are not joined to each other.
struct PredictionSeries {
    QString name;
    std::vector<std::vector<XY>> parts;
    LineStyle style = LineStyle::Solid;
    std::optional<QColor> color;
    double width = 1.5;  // px at 96 dpi, never cosmetic
};

struct PlotSpec {
    QString title;
    PlotAxis x;
    PlotAxis y;
    std::vector<ExperimentSeries> experiments;
    std::vector<PredictionSeries> predictions;
    QStringList badges;             // provenance, e.g. "assumed material: Styrofoam HD-300"
    QString emptyText = "no data";  // shown on the canvas when there is nothing to draw

    bool hasSimulatedPoints() const;
    bool isEmpty() const;  // no point in any series
    // Badges as drawn: the given ones plus "simulated data" when a point is simulated.
    QStringList effectiveBadges() const;
    // The colour each series is drawn in: experiments first, then predictions (explicit colour
    // or the palette colour of the series' position in that order).
    std::vector<QColor> seriesColors() const;
};

// Stable colour for series index i (colour-blind friendly, Okabe-Ito).
QColor paletteColor(int index);

// The colour of a line of constant velocity [m/s]: a fixed sequential scale over 0-50 m/s (dark
// blue, purple, red, orange; the light end left out so that every line shows on white), so a
// line keeps its colour whatever other lines the plot has, two velocities never share one, and
// the order of the colours is the order of the speeds.
QColor velocityColor(double velocity);

}  // namespace flutter::ui
