// Clicking a legend entry of a plot on screen hides its curve (every part and symbol under that
// title) and clicking again shows it; the choice survives a reload and applies to exports.
#include "ui/plots/PlotView.h"

#include <QApplication>
#include <QTest>
#include <gtest/gtest.h>
#include <qwt_legend.h>
#include <qwt_legend_label.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>

using namespace flutter::ui;

namespace {

PlotSpec twoSeries() {
    PlotSpec spec;
    spec.title = "Boundary";
    spec.x = {"Root angle", "deg"};
    spec.y = {"Velocity", "m/s"};
    ExperimentSeries runs;
    runs.name = "runs";
    runs.points = {{2, 24, true}, {4, 20, false}};
    spec.experiments.push_back(runs);
    PredictionSeries first;
    first.name = "first instability";
    first.parts = {{{0, 27}, {2, 24}}, {{4, 20}, {6, 18}}};  // two parts, one legend entry
    spec.predictions.push_back(first);
    PredictionSeries other;
    other.name = "bending-like branch";
    other.style = LineStyle::Dashed;
    other.parts = {{{2, 26}, {6, 18}}};
    spec.predictions.push_back(other);
    return spec;
}

std::vector<QwtPlotCurve*> curvesNamed(QwtPlot& plot, const QString& title) {
    std::vector<QwtPlotCurve*> out;
    for (auto* item : plot.itemList(QwtPlotItem::Rtti_PlotCurve))
        if (item->title().text() == title) out.push_back(static_cast<QwtPlotCurve*>(item));
    return out;
}

QwtLegendLabel* legendLabel(QwtPlot& plot, const QString& title) {
    auto* legend = qobject_cast<QwtLegend*>(plot.legend());
    for (auto* item : plot.itemList(QwtPlotItem::Rtti_PlotCurve))
        if (item->title().text() == title)
            for (QWidget* w : legend->legendWidgets(plot.itemToInfo(item)))
                if (auto* l = qobject_cast<QwtLegendLabel*>(w)) return l;
    return nullptr;
}

}  // namespace

TEST(PlotViewLegend, ClickingAnEntryHidesAndShowsItsCurve) {
    PlotView view(twoSeries());
    view.resize(640, 480);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    auto* label = legendLabel(view.plot(), "first instability");
    ASSERT_NE(label, nullptr);
    QTest::mouseClick(label, Qt::LeftButton);
    EXPECT_FALSE(view.isCurveVisible("first instability"));
    const auto parts = curvesNamed(view.plot(), "first instability");
    ASSERT_EQ(parts.size(), 2u);
    for (auto* c : parts) EXPECT_FALSE(c->isVisible());
    for (auto* c : curvesNamed(view.plot(), "bending-like branch")) EXPECT_TRUE(c->isVisible());
    // A reload (a run added) keeps it hidden; its legend entry stays greyed.
    view.setSpec(twoSeries());
    for (auto* c : curvesNamed(view.plot(), "first instability")) EXPECT_FALSE(c->isVisible());
    label = legendLabel(view.plot(), "first instability");
    ASSERT_NE(label, nullptr);
    EXPECT_NE(label->palette().color(QPalette::WindowText), QColor(Qt::black));
    // The export shows what is on screen: the hidden series' name is not in the SVG.
    const QByteArray svg = view.render(PlotFormat::Svg);
    EXPECT_FALSE(svg.contains("first instability"));
    EXPECT_TRUE(svg.contains("bending-like branch"));
    QTest::mouseClick(label, Qt::LeftButton);
    EXPECT_TRUE(view.isCurveVisible("first instability"));
    for (auto* c : curvesNamed(view.plot(), "first instability")) EXPECT_TRUE(c->isVisible());
}

// One legend entry per kind of marker: the simulated cross of several measured sets (one per
// velocity line) is listed once, not once per line.
TEST(PlotViewLegend, SimulatedMarkerIsListedOnce) {
    PlotSpec spec;
    spec.x = {"Root angle", "deg"};
    spec.y = {"Tip deflection", "mm"};
    for (int i = 0; i < 4; ++i) {
        ExperimentSeries e;
        e.name = QString("U = %1 m/s measured").arg(20 + 4 * i);
        e.points = {{2.0, 10.0 + i, false, true}};
        spec.experiments.push_back(e);
    }
    PlotView view(spec);
    view.resize(800, 500);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    auto* legend = qobject_cast<QwtLegend*>(view.plot().legend());
    ASSERT_NE(legend, nullptr);
    int simulated = 0, measured = 0;
    for (auto* item : view.plot().itemList(QwtPlotItem::Rtti_PlotCurve))
        for (QWidget* w : legend->legendWidgets(view.plot().itemToInfo(item)))
            if (auto* l = qobject_cast<QwtLegendLabel*>(w); l && l->isVisible()) {
                if (item->title().text() == "simulated") ++simulated;
                if (item->title().text().endsWith("measured")) ++measured;
            }
    EXPECT_EQ(measured, 4);
    EXPECT_EQ(simulated, 1);
}
