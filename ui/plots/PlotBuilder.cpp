#include "ui/plots/PlotBuilder.h"

#include <qwt_interval_symbol.h>
#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_textlabel.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_engine.h>
#include <qwt_scale_map.h>
#include <qwt_symbol.h>

#include <QLocale>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

namespace flutter::ui {

QFont withoutLigatures(QFont font) {
    // Qt's shaper turns ligatures off when letter spacing is non-zero (stored as 26.6 fixed point,
    // so at least 1/64 px); 0.05 px is invisible.
    font.setLetterSpacing(QFont::AbsoluteSpacing, 0.05);
    return font;
}

namespace {

constexpr int kAxes[] = {QwtPlot::xBottom, QwtPlot::yLeft};

QwtSymbol::Style qwtShape(SymbolShape s) {
    switch (s) {
    case SymbolShape::Square: return QwtSymbol::Rect;
    case SymbolShape::Triangle: return QwtSymbol::Triangle;
    case SymbolShape::Diamond: return QwtSymbol::Diamond;
    case SymbolShape::Cross: return QwtSymbol::XCross;
    case SymbolShape::Circle: break;
    }
    return QwtSymbol::Ellipse;
}

Qt::PenStyle qtStyle(LineStyle s) {
    switch (s) {
    case LineStyle::Dashed: return Qt::DashLine;
    case LineStyle::Dotted: return Qt::DotLine;
    case LineStyle::DashDot: return Qt::DashDotLine;
    case LineStyle::Solid: break;
    }
    return Qt::SolidLine;
}

// Explicit, non-cosmetic pen: vector output (SVG/PDF) scales it with the drawing.
QPen solidPen(const QColor& c, double width, Qt::PenStyle style = Qt::SolidLine) {
    QPen pen(QBrush(c), width, style, Qt::FlatCap, Qt::MiterJoin);
    pen.setCosmetic(false);
    return pen;
}

// A point is drawable when finite and, on a log axis, positive.
bool drawable(double x, double y, const PlotSpec& spec) {
    if (!std::isfinite(x) || !std::isfinite(y)) return false;
    if (spec.x.logarithmic && x <= 0.0) return false;
    if (spec.y.logarithmic && y <= 0.0) return false;
    return true;
}

// A set of measured symbols that knows, per sample, the run the point came from.
class RunCurve : public QwtPlotCurve {
public:
    RunCurve(const QString& title, std::vector<std::optional<PointRun>> runs)
        : QwtPlotCurve(title), runs_(std::move(runs)) {}
    const std::optional<PointRun>& runAt(std::size_t i) const { return runs_.at(i); }

private:
    std::vector<std::optional<PointRun>> runs_;  // parallel to the samples
};

// `legend`: whether the curve has a legend entry. Set before the curve is attached: turned off
// after, the entry Qwt made on attaching stays (a legend of one "simulated" per measured set).
// `runs`: the run of each point (parallel to pts), or empty for a marker overlay.
QwtPlotCurve* symbolCurve(QwtPlot& plot, const QString& title, const QVector<QPointF>& pts,
                          QwtSymbol::Style shape, const QColor& c, double size, bool filled,
                          bool legend = true, double z = 20,
                          std::vector<std::optional<PointRun>> runs = {}) {
    QwtPlotCurve* curve =
        runs.empty() ? new QwtPlotCurve(title) : new RunCurve(title, std::move(runs));
    curve->setStyle(QwtPlotCurve::NoCurve);
    auto* sym = new QwtSymbol(
        shape, filled ? QBrush(c) : QBrush(Qt::white), solidPen(c, 1.5),
        QSize(static_cast<int>(std::lround(size)), static_cast<int>(std::lround(size))));
    curve->setSymbol(sym);
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    curve->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
    curve->setItemAttribute(QwtPlotItem::Legend, legend);
    curve->setSamples(pts);
    curve->setZ(z);
    curve->attach(&plot);
    return curve;
}

// Error bars (the interval of each sample: value = the other coordinate), without a legend entry;
// vertical bars for intervals in y, horizontal for intervals in x.
void addErrorBars(QwtPlot& plot, const QString& title, const QVector<QwtIntervalSample>& bars,
                  Qt::Orientation orientation, const QColor& c, double z) {
    auto* curve = new QwtPlotIntervalCurve(title);
    curve->setStyle(QwtPlotIntervalCurve::NoCurve);
    curve->setOrientation(orientation);
    auto* sym = new QwtIntervalSymbol(QwtIntervalSymbol::Bar);
    sym->setWidth(7);
    sym->setPen(solidPen(c, 1.2));
    curve->setSymbol(sym);
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    curve->setItemAttribute(QwtPlotItem::Legend, false);
    curve->setSamples(bars);
    curve->setZ(z);
    curve->attach(&plot);
}

void addExperiment(QwtPlot& plot, const PlotSpec& spec, const ExperimentSeries& s, const QColor& c,
                   int& skipped, bool& simulatedLegendShown) {
    QVector<QPointF> steady, unsteady, simulated;
    QVector<QwtIntervalSample> bars;
    std::vector<std::optional<PointRun>> steadyRuns, unsteadyRuns;
    for (const auto& p : s.points) {
        if (!drawable(p.x, p.y, spec)) {
            ++skipped;
            continue;
        }
        if (p.yHalfWidth > 0 && std::isfinite(p.yHalfWidth))
            bars.push_back(QwtIntervalSample(p.x, p.y - p.yHalfWidth, p.y + p.yHalfWidth));
        (p.unsteady ? unsteady : steady).push_back(QPointF(p.x, p.y));
        (p.unsteady ? unsteadyRuns : steadyRuns).push_back(p.run);
        if (p.simulated) simulated.push_back(QPointF(p.x, p.y));
    }
    if (!bars.isEmpty()) addErrorBars(plot, s.name + " interval", bars, Qt::Vertical, c, 19);
    const auto shape = qwtShape(s.shape);
    const bool both = !steady.isEmpty() && !unsteady.isEmpty();
    if (!steady.isEmpty() || unsteady.isEmpty())
        symbolCurve(plot, both ? s.name + " (steady)" : s.name, steady, shape, c, s.symbolSize,
                    false, true, 20, std::move(steadyRuns));
    if (!unsteady.isEmpty())
        symbolCurve(plot, both ? s.name + " (flutter)" : s.name, unsteady, shape, c, s.symbolSize,
                    true, true, 20, std::move(unsteadyRuns));
    if (!simulated.isEmpty()) {
        symbolCurve(plot, PlotBuilder::simulatedItemTitle(), simulated, QwtSymbol::XCross,
                    QColor(90, 90, 90), s.symbolSize + 4, false, !simulatedLegendShown, 21);
        simulatedLegendShown = true;
    }
}

void addPrediction(QwtPlot& plot, const PlotSpec& spec, const PredictionSeries& s, const QColor& c,
                   int& skipped) {
    bool first = true;
    for (const auto& part : s.parts) {
        QVector<QPointF> pts;
        for (const auto& p : part) {
            if (drawable(p.x, p.y, spec))
                pts.push_back(QPointF(p.x, p.y));
            else
                ++skipped;
        }
        auto* curve = new QwtPlotCurve(s.name);
        curve->setStyle(QwtPlotCurve::Lines);
        curve->setPen(solidPen(c, s.width, qtStyle(s.style)));
        curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
        curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
        curve->setItemAttribute(QwtPlotItem::Legend, first);
        curve->setLegendIconSize(QSize(28, 12));  // long enough to show dashes
        if (pts.size() == 1) {
            // A line through one point draws nothing: mark the predicted value with a short
            // horizontal bar in the line's pen (a prediction at a single root angle).
            auto* bar = new QwtSymbol(QwtSymbol::HLine);
            bar->setSize(QSize(26, 26));
            bar->setPen(solidPen(c, s.width + 0.5, qtStyle(s.style)));
            curve->setSymbol(bar);
        }
        curve->setSamples(pts);
        curve->setZ(10);
        curve->attach(&plot);
        first = false;
    }
}

void addMarker(QwtPlot& plot, const PlotMarker& m) {
    auto* marker = new QwtPlotMarker(m.name);
    marker->setLineStyle(m.vertical ? QwtPlotMarker::VLine : QwtPlotMarker::HLine);
    if (m.vertical)
        marker->setXValue(m.value);
    else
        marker->setYValue(m.value);
    marker->setLinePen(solidPen(m.color, m.width, qtStyle(m.style)));
    marker->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    marker->setItemAttribute(QwtPlotItem::Legend, !m.name.isEmpty());
    marker->setLegendIconSize(QSize(28, 12));
    marker->setZ(15);
    marker->attach(&plot);
}

// The symbol (named in the legend) and its horizontal bar; an open bound ends at `edge`.
void addInterval(QwtPlot& plot, const PlotInterval& v, double edge) {
    const double lo = std::isfinite(v.lower) ? v.lower : std::min(v.x, edge);
    const double hi = std::isfinite(v.upper) ? v.upper : std::max(v.x, edge);
    addErrorBars(plot, v.name + " interval", {QwtIntervalSample(v.y, lo, hi)}, Qt::Horizontal,
                 v.color, 26);
    symbolCurve(plot, v.name, {QPointF(v.x, v.y)}, qwtShape(v.shape), v.color, v.symbolSize, true,
                true, 27);
}

// A text label whose box is sized for any paint device: QwtPlotTextLabel measures the text with
// the screen's font metrics, while a PDF or printer device advances glyphs a little wider, and
// QPainter::drawText clips to the box — the last letter of a badge went missing in reports. The
// box gets 4 % more width and the text is not clipped to it, so nothing is ever cut.
class DeviceSafeTextLabel : public QwtPlotTextLabel {
protected:
    QRectF textRect(const QRectF& rect, const QSizeF& textSize) const override {
        return QwtPlotTextLabel::textRect(rect, {textSize.width() * 1.04 + 2.0, textSize.height()});
    }
};

void addLabel(QwtPlot& plot, const QString& title, const QString& text, Qt::Alignment align,
              const QColor& colour, bool boxed) {
    QwtText t(text);
    t.setRenderFlags(static_cast<int>(align) | Qt::TextDontClip);
    t.setColor(colour);
    QFont f = plot.font();
    f.setPointSizeF(boxed ? 8.5 : 12.0);
    t.setFont(f);
    if (boxed) {
        t.setBackgroundBrush(QBrush(QColor(255, 244, 214)));
        t.setBorderPen(solidPen(colour, 1.0));
        t.setBorderRadius(2.0);
    }
    auto* label = new DeviceSafeTextLabel();
    label->setTitle(title);
    label->setText(t);
    label->setMargin(6);
    label->setZ(30);
    label->attach(&plot);
}

// Data range of one axis over all drawable points, or nullopt.
std::optional<std::pair<double, double>> dataRange(const PlotSpec& spec, bool xAxis) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    auto take = [&](double x, double y) {
        if (!drawable(x, y, spec)) return;
        const double v = xAxis ? x : y;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    };
    for (const auto& s : spec.experiments)
        for (const auto& p : s.points) {
            take(p.x, p.y);
            if (p.yHalfWidth > 0 && drawable(p.x, p.y, spec)) {
                take(p.x, p.y - p.yHalfWidth);
                take(p.x, p.y + p.yHalfWidth);
            }
        }
    for (const auto& s : spec.predictions)
        if (s.holdsAxes)
            for (const auto& part : s.parts)
                for (const auto& p : part) take(p.x, p.y);
    if (!(lo <= hi)) return std::nullopt;  // markers and intervals alone do not make a range
    const bool logarithmic = xAxis ? spec.x.logarithmic : spec.y.logarithmic;
    auto takeValue = [&](double v) {
        if (!std::isfinite(v) || (logarithmic && v <= 0.0)) return;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    };
    for (const auto& m : spec.markers)
        if (m.vertical == xAxis) takeValue(m.value);
    for (const auto& v : spec.intervals) {
        if (xAxis)
            for (double x : {v.x, v.lower, v.upper}) takeValue(x);
        else
            takeValue(v.y);
    }
    return std::make_pair(lo, hi);
}

// The badge box is drawn over the top-left corner of the canvas. So that it never hides a
// point or a curve, an autoscaled y axis leaves room above the data: for each line of the box
// kBadgeLineShare of the canvas height, and kBadgeFrameShare for its margin and frame. Sized
// for the smallest canvas drawn, the report's 160 mm x 100 mm drawing (about 280 px high at
// 96 dpi; 8.5 pt lines 14 px apart, a 6 px margin); a larger canvas has more room than needed.
constexpr double kBadgeLineShare = 0.055, kBadgeFrameShare = 0.03;

// Autoscaled axes get a 4 % margin so symbols are not cut by the frame (in log space on a log
// axis); a single value gets +-1 (or a factor 2 on a log axis). An autoscaled y axis also
// keeps the top of the canvas free for badgeLines lines of badges.
void padAutoscaledAxis(QwtPlot& plot, int axis, const PlotSpec& spec, int badgeLines) {
    const PlotAxis& a = axis == QwtPlot::xBottom ? spec.x : spec.y;
    if (a.min && a.max) return;
    const auto range = dataRange(spec, axis == QwtPlot::xBottom);
    if (!range) return;
    double lo = range->first, hi = range->second;
    if (a.logarithmic) {
        lo = std::log10(lo);
        hi = std::log10(hi);
    }
    const double pad = hi > lo ? 0.04 * (hi - lo) : (a.logarithmic ? std::log10(2.0) : 1.0);
    lo = a.min ? *a.min : lo - pad;
    hi = a.max ? *a.max : hi + pad;
    if (axis == QwtPlot::yLeft && !a.max && badgeLines > 0) {
        const double free = std::min(0.5, kBadgeFrameShare + kBadgeLineShare * badgeLines);
        const double bottom = a.min && a.logarithmic ? std::log10(*a.min) : lo;
        hi = bottom + (hi - bottom) / (1.0 - free);
    }
    if (a.logarithmic) {
        if (!a.min) lo = std::pow(10.0, lo);
        if (!a.max) hi = std::pow(10.0, hi);
    }
    plot.setAxisScale(axis, lo, hi);
}

void configureAxis(QwtPlot& plot, int axis, const PlotAxis& a) {
    setPointDecimalTickLabels(plot, axis);
    QwtText title(a.label());
    QFont f = withoutLigatures(plot.axisFont(axis));
    f.setPointSizeF(10.0);
    title.setFont(f);
    plot.setAxisTitle(axis, title);
    if (a.logarithmic)
        plot.setAxisScaleEngine(axis, new QwtLogScaleEngine());
    else
        plot.setAxisScaleEngine(axis, new QwtLinearScaleEngine());
    if (a.min && a.max)
        plot.setAxisScale(axis, *a.min, *a.max);
    else
        plot.setAxisAutoScale(axis, true);
    plot.axisScaleDraw(axis)->setPenWidth(1);
}

}  // namespace

namespace {
// Tick labels with a decimal point in every locale, as the tables, the CSV and the JSON write
// numbers (QwtScaleDraw's own labels follow the system locale: "0,5" beside "0.5" in a table,
// "1,000" or "1.000" for a thousand).
class PointDecimalScaleDraw : public QwtScaleDraw {
public:
    QwtText label(double value) const override { return QLocale::c().toString(value); }
};
}  // namespace

void setPointDecimalTickLabels(QwtPlot& plot, int axis) {
    plot.setAxisScaleDraw(axis, new PointDecimalScaleDraw());
}

std::unique_ptr<QwtPlot> PlotBuilder::build(const PlotSpec& spec, QWidget* parent) {
    auto plot = std::make_unique<QwtPlot>(parent);
    plot->setAutoReplot(false);
    QPalette pal = plot->palette();
    pal.setColor(QPalette::Window, Qt::white);
    pal.setColor(QPalette::WindowText, Qt::black);
    pal.setColor(QPalette::Text, Qt::black);
    plot->setPalette(pal);
    plot->setAutoFillBackground(true);
    plot->setFont(withoutLigatures(plot->font()));
    auto* canvas = new QwtPlotCanvas();
    canvas->setFrameStyle(QFrame::Box | QFrame::Plain);
    canvas->setLineWidth(1);
    canvas->setPalette(QPalette(Qt::white));
    canvas->setAutoFillBackground(true);
    plot->setCanvas(canvas);
    plot->setCanvasBackground(QBrush(Qt::white));
    plot->insertLegend(new QwtLegend(), QwtPlot::BottomLegend);
    populate(*plot, spec);
    return plot;
}

void PlotBuilder::populate(QwtPlot& plot, const PlotSpec& spec) {
    plot.detachItems(QwtPlotItem::Rtti_PlotItem, true);
    QwtText title(spec.title);
    QFont tf = plot.font();
    tf.setPointSizeF(12.0);
    tf.setBold(true);
    title.setFont(tf);
    plot.setTitle(title);
    configureAxis(plot, QwtPlot::xBottom, spec.x);
    configureAxis(plot, QwtPlot::yLeft, spec.y);
    for (int axis : kAxes) plot.enableAxis(axis, true);

    auto* grid = new QwtPlotGrid();
    grid->setMajorPen(solidPen(QColor(205, 205, 205), 0.75, Qt::DotLine));
    grid->enableXMin(false);
    grid->enableYMin(false);
    grid->setZ(0);
    grid->attach(&plot);

    int skipped = 0;
    bool simulatedLegendShown = false;
    const std::vector<QColor> colours = spec.seriesColors();
    std::size_t colour = 0;
    for (const auto& s : spec.experiments)
        addExperiment(plot, spec, s, colours[colour++], skipped, simulatedLegendShown);
    for (const auto& s : spec.predictions) addPrediction(plot, spec, s, colours[colour++], skipped);
    for (const auto& m : spec.markers) addMarker(plot, m);
    if (!spec.intervals.empty()) {
        const auto xr = dataRange(spec, true);
        for (const auto& v : spec.intervals) addInterval(plot, v, xr ? xr->second : v.x);
    }

    QStringList badges = spec.effectiveBadges();
    if (skipped > 0)
        badges << QString("%1 point(s) not shown (non-finite or not positive on a log axis)")
                      .arg(skipped);
    // Padded with spaces: the box is sized with screen metrics and must still hold the text when
    // the plot is drawn on a printer/PDF device, whose glyph advances differ slightly.
    for (auto& b : badges) b = QString(" %1  ").arg(b);
    const int badgeLines = badges.isEmpty() ? 0 : badges.join('\n').count('\n') + 1;
    if (!badges.isEmpty())
        addLabel(plot, badgeItemTitle(), badges.join('\n'), Qt::AlignLeft | Qt::AlignTop,
                 QColor(150, 30, 0), true);
    if (spec.isEmpty()) {
        addLabel(plot, emptyItemTitle(), spec.emptyText, Qt::AlignCenter, QColor(110, 110, 110),
                 false);
        for (int axis : kAxes) {
            const PlotAxis& a = axis == QwtPlot::xBottom ? spec.x : spec.y;
            if (!(a.min && a.max)) plot.setAxisScale(axis, a.logarithmic ? 1.0 : 0.0, 10.0);
        }
    } else {
        padAutoscaledAxis(plot, QwtPlot::xBottom, spec, badgeLines);
        padAutoscaledAxis(plot, QwtPlot::yLeft, spec, badgeLines);
    }
    plot.updateAxes();
    plot.replot();
}

std::optional<PointHit> measuredPointAt(const QwtPlot& plot, const QPoint& canvasPos,
                                        double tolerancePx) {
    std::optional<PointHit> best;
    double bestDistance = tolerancePx;
    for (const QwtPlotItem* item : plot.itemList(QwtPlotItem::Rtti_PlotCurve)) {
        const auto* curve = dynamic_cast<const RunCurve*>(item);
        if (!curve || !curve->isVisible()) continue;
        const QwtScaleMap xMap = plot.canvasMap(curve->xAxis());
        const QwtScaleMap yMap = plot.canvasMap(curve->yAxis());
        for (std::size_t i = 0; i < curve->dataSize(); ++i) {
            const auto& run = curve->runAt(i);
            if (!run) continue;
            const QPointF p = curve->sample(i);
            const double d = std::hypot(xMap.transform(p.x()) - canvasPos.x(),
                                        yMap.transform(p.y()) - canvasPos.y());
            if (d <= bestDistance) {
                bestDistance = d;
                best = PointHit{*run, p};
            }
        }
    }
    return best;
}

QColor highlightColor() { return QColor(255, 0, 160); }

void highlightRuns(QwtPlot& plot, const QSet<qint64>& runIds) {
    for (QwtPlotItem* item : plot.itemList(QwtPlotItem::Rtti_PlotCurve))
        if (item->title().text() == PlotBuilder::highlightItemTitle()) delete item;
    QVector<QPointF> rings;
    double size = 8.0;
    for (const QwtPlotItem* item : plot.itemList(QwtPlotItem::Rtti_PlotCurve)) {
        const auto* curve = dynamic_cast<const RunCurve*>(item);
        if (!curve || !curve->isVisible()) continue;
        for (std::size_t i = 0; i < curve->dataSize(); ++i)
            if (curve->runAt(i) && runIds.contains(curve->runAt(i)->id)) {
                rings.push_back(curve->sample(i));
                if (curve->symbol()) size = std::max(size, curve->symbol()->size().width() * 1.0);
            }
    }
    if (!rings.isEmpty()) {
        auto* ring = new QwtPlotCurve(PlotBuilder::highlightItemTitle());
        ring->setStyle(QwtPlotCurve::NoCurve);
        const int d = static_cast<int>(std::lround(size + 10));
        ring->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(Qt::NoBrush),
                                      solidPen(highlightColor(), 2.5), QSize(d, d)));
        ring->setRenderHint(QwtPlotItem::RenderAntialiased, true);
        ring->setItemAttribute(QwtPlotItem::Legend, false);
        ring->setSamples(rings);
        ring->setZ(25);
        ring->attach(&plot);
    }
    plot.replot();
}

int curveCount(const QwtPlot& plot) { return plot.itemList(QwtPlotItem::Rtti_PlotCurve).size(); }

}  // namespace flutter::ui
