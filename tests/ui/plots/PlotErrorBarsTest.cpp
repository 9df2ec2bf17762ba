// Error bars, lines across the canvas and onsets with an interval (PlotSpec.h): what
// PlotBuilder draws for them, and that autoscaled axes hold them.
#include "ui/plots/PlotBuilder.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <qwt_interval_symbol.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_div.h>

using namespace flutter::ui;

namespace {

template <class T> std::vector<const T*> items(const QwtPlot& plot, int rtti) {
    std::vector<const T*> out;
    for (const auto* item : plot.itemList(rtti)) out.push_back(static_cast<const T*>(item));
    return out;
}

PlotSpec withBars() {
    PlotSpec spec;
    spec.x = {"Velocity", "m/s"};
    spec.y = {"Damping ratio ζ"};
    ExperimentSeries s;
    s.name = "identified";
    PlotPoint a{30.0, 0.07};
    a.yHalfWidth = 0.02;
    PlotPoint b{32.0, 0.05};
    b.yHalfWidth = 0.3;       // a wide interval: the axis must hold it
    PlotPoint c{33.0, 0.04};  // no stated interval: no bar
    s.points = {a, b, c};
    spec.experiments.push_back(s);
    return spec;
}

}  // namespace

TEST(PlotErrorBars, EachPointWithAnIntervalGetsABarOfItsHalfWidthAndTheAxisHoldsIt) {
    auto plot = PlotBuilder::build(withBars());
    const auto bars = items<QwtPlotIntervalCurve>(*plot, QwtPlotItem::Rtti_PlotIntervalCurve);
    ASSERT_EQ(bars.size(), 1u);
    EXPECT_EQ(bars[0]->title().text(), "identified interval");
    EXPECT_FALSE(bars[0]->testItemAttribute(QwtPlotItem::Legend));
    EXPECT_EQ(bars[0]->orientation(), Qt::Vertical);
    ASSERT_NE(bars[0]->symbol(), nullptr);
    EXPECT_EQ(bars[0]->symbol()->style(), QwtIntervalSymbol::Bar);
    ASSERT_EQ(bars[0]->dataSize(), 2u);
    EXPECT_EQ(bars[0]->sample(0).value, 30.0);
    EXPECT_DOUBLE_EQ(bars[0]->sample(0).interval.minValue(), 0.05);
    EXPECT_DOUBLE_EQ(bars[0]->sample(0).interval.maxValue(), 0.09);
    EXPECT_DOUBLE_EQ(bars[0]->sample(1).interval.minValue(), 0.05 - 0.3);
    EXPECT_DOUBLE_EQ(bars[0]->sample(1).interval.maxValue(), 0.05 + 0.3);
    const auto y = plot->axisScaleDiv(QwtPlot::yLeft);
    EXPECT_LT(y.lowerBound(), 0.05 - 0.3);
    EXPECT_GT(y.upperBound(), 0.05 + 0.3);
}

TEST(PlotErrorBars, NamedMarkersAreInTheLegendAndTheZeroLineIsNot) {
    PlotSpec spec = withBars();
    spec.markers.push_back({QString(), 0.0, false, LineStyle::Solid, QColor(90, 90, 90), 1.0});
    spec.markers.push_back({"model's first instability", 36.0, true, LineStyle::Dashed});
    auto plot = PlotBuilder::build(spec);
    const auto markers = items<QwtPlotMarker>(*plot, QwtPlotItem::Rtti_PlotMarker);
    ASSERT_EQ(markers.size(), 2u);
    EXPECT_EQ(markers[0]->lineStyle(), QwtPlotMarker::HLine);
    EXPECT_EQ(markers[0]->yValue(), 0.0);
    EXPECT_FALSE(markers[0]->testItemAttribute(QwtPlotItem::Legend));
    EXPECT_EQ(markers[1]->lineStyle(), QwtPlotMarker::VLine);
    EXPECT_EQ(markers[1]->xValue(), 36.0);
    EXPECT_TRUE(markers[1]->testItemAttribute(QwtPlotItem::Legend));
    EXPECT_EQ(markers[1]->linePen().style(), Qt::DashLine);
    EXPECT_GT(plot->axisScaleDiv(QwtPlot::xBottom).upperBound(), 36.0);  // beyond the data
}

TEST(PlotErrorBars, AnOnsetIntervalIsASymbolAndAHorizontalBarAnOpenBoundEndsAtTheDataEdge) {
    PlotSpec spec = withBars();
    const double inf = std::numeric_limits<double>::infinity();
    spec.intervals.push_back({"closed onset", 34.0, 0.0, 33.5, 35.0});
    spec.intervals.push_back({"open onset", 34.2, 0.0, 33.9, inf});
    auto plot = PlotBuilder::build(spec);
    const QwtPlotCurve* sym = nullptr;
    for (const auto* c : items<QwtPlotCurve>(*plot, QwtPlotItem::Rtti_PlotCurve))
        if (c->title().text() == "closed onset") sym = c;
    ASSERT_NE(sym, nullptr);
    EXPECT_TRUE(sym->testItemAttribute(QwtPlotItem::Legend));
    EXPECT_EQ(sym->sample(0), QPointF(34.0, 0.0));
    const QwtPlotIntervalCurve *closed = nullptr, *open = nullptr;
    for (const auto* c : items<QwtPlotIntervalCurve>(*plot, QwtPlotItem::Rtti_PlotIntervalCurve)) {
        if (c->title().text() == "closed onset interval") closed = c;
        if (c->title().text() == "open onset interval") open = c;
    }
    ASSERT_TRUE(closed && open);
    EXPECT_EQ(closed->orientation(), Qt::Horizontal);
    EXPECT_EQ(closed->sample(0).value, 0.0);
    EXPECT_EQ(closed->sample(0).interval.minValue(), 33.5);
    EXPECT_EQ(closed->sample(0).interval.maxValue(), 35.0);
    EXPECT_EQ(open->sample(0).interval.minValue(), 33.9);
    EXPECT_EQ(open->sample(0).interval.maxValue(), 35.0);  // the largest finite x drawn
    const auto x = plot->axisScaleDiv(QwtPlot::xBottom);
    EXPECT_LT(x.lowerBound(), 30.0);
    EXPECT_GT(x.upperBound(), 35.0);
    EXPECT_TRUE(std::isfinite(x.upperBound()));
}
