#include "ui/plots/PlotBuilder.h"
#include "ui/plots/PlotKinds.h"
#include "ui/plots/ValuePicker.h"
#include "ui/support/SamplePlots.h"

#include <QLocale>
#include <algorithm>
#include <gtest/gtest.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_textlabel.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_engine.h>
#include <qwt_symbol.h>

using namespace flutter::ui;

namespace {

std::vector<QwtPlotCurve*> curves(const QwtPlot& plot) {
    std::vector<QwtPlotCurve*> out;
    for (auto* item : plot.itemList(QwtPlotItem::Rtti_PlotCurve))
        out.push_back(static_cast<QwtPlotCurve*>(item));
    return out;
}

QString labelText(const QwtPlot& plot, const QString& title) {
    for (auto* item : plot.itemList(QwtPlotItem::Rtti_PlotTextLabel))
        if (item->title().text() == title)
            return static_cast<QwtPlotTextLabel*>(item)->text().text();
    return {};
}

ExperimentSeries measured(const QString& name, std::vector<PlotPoint> pts) {
    ExperimentSeries s;
    s.name = name;
    s.points = std::move(pts);
    return s;
}

PredictionSeries predicted(const QString& name, std::vector<std::vector<XY>> parts,
                           LineStyle style = LineStyle::Solid) {
    PredictionSeries s;
    s.name = name;
    s.parts = std::move(parts);
    s.style = style;
    return s;
}

}  // namespace

TEST(PlotBuilder, AxesCarryTitlesAndUnitsAndLogFlag) {
    PlotSpec spec;
    spec.title = "T";
    spec.x = {"Velocity", "m/s"};
    spec.y = {"Amplitude", "mm", true};
    spec.experiments.push_back(measured("m", {{1, 10}, {2, 100}}));
    auto plot = PlotBuilder::build(spec);
    EXPECT_EQ(plot->title().text(), "T");
    EXPECT_EQ(plot->axisTitle(QwtPlot::xBottom).text(), "Velocity [m/s]");
    EXPECT_EQ(plot->axisTitle(QwtPlot::yLeft).text(), "Amplitude [mm]");
    EXPECT_NE(dynamic_cast<QwtLogScaleEngine*>(plot->axisScaleEngine(QwtPlot::yLeft)), nullptr);
    EXPECT_EQ(dynamic_cast<QwtLogScaleEngine*>(plot->axisScaleEngine(QwtPlot::xBottom)), nullptr);
}

TEST(PlotBuilder, SteadyHollowUnsteadyFilledAndOneLegendEntryPerPrediction) {
    PlotSpec spec;
    spec.experiments.push_back(measured("runs", {{1, 1, false}, {2, 2, true}, {3, 3, true}}));
    spec.predictions.push_back(
        predicted("node lines", {{{0, 0}, {1, 1}}, {{2, 2}, {3, 3}}}, LineStyle::Dashed));
    auto plot = PlotBuilder::build(spec);
    auto cs = curves(*plot);  // z order: prediction parts (z 10) below symbols (z 20)
    ASSERT_EQ(cs.size(), 4u);
    std::rotate(cs.begin(), cs.begin() + 2,
                cs.end());  // steady symbols, unsteady symbols, two prediction parts
    const auto* steady = cs[0]->symbol();
    const auto* unsteady = cs[1]->symbol();
    ASSERT_TRUE(steady && unsteady);
    EXPECT_EQ(cs[0]->dataSize(), 1u);
    EXPECT_EQ(cs[1]->dataSize(), 2u);
    EXPECT_EQ(steady->brush().color(), QColor(Qt::white));          // hollow
    EXPECT_EQ(unsteady->brush().color(), unsteady->pen().color());  // filled
    EXPECT_TRUE(cs[0]->title().text().contains("steady"));
    EXPECT_TRUE(cs[1]->title().text().contains("flutter"));
    EXPECT_EQ(cs[2]->pen().style(), Qt::DashLine);
    EXPECT_TRUE(cs[2]->testItemAttribute(QwtPlotItem::Legend));
    EXPECT_FALSE(cs[3]->testItemAttribute(QwtPlotItem::Legend));
    for (auto* c : cs) {
        EXPECT_FALSE(c->pen().isCosmetic());
        if (c->symbol()) {
            EXPECT_FALSE(c->symbol()->pen().isCosmetic());
        }
    }
}

TEST(PlotBuilder, SimulatedPointsAreFlaggedAndBadged) {
    PlotSpec spec;
    spec.badges << "assumed material: Styrofoam HD-300";
    spec.experiments.push_back(measured("runs", {{1, 1, false, true}, {2, 2}}));
    auto plot = PlotBuilder::build(spec);
    const QString badges = labelText(*plot, PlotBuilder::badgeItemTitle());
    EXPECT_TRUE(badges.contains("assumed material: Styrofoam HD-300"));
    EXPECT_TRUE(badges.contains("simulated data"));
    int overlays = 0;
    for (auto* c : curves(*plot))
        if (c->title().text() == PlotBuilder::simulatedItemTitle()) {
            ++overlays;
            EXPECT_EQ(c->dataSize(), 1u);
        }
    EXPECT_EQ(overlays, 1);

    spec.experiments[0].points[0].simulated = false;
    auto clean = PlotBuilder::build(spec);
    EXPECT_FALSE(labelText(*clean, PlotBuilder::badgeItemTitle()).contains("simulated"));
}

TEST(PlotBuilder, LogAxisDropsNonPositivePointsAndSaysSo) {
    PlotSpec spec;
    spec.y.logarithmic = true;
    spec.experiments.push_back(measured("runs", {{1, 0.0}, {2, -1.0}, {3, 5.0}}));
    auto plot = PlotBuilder::build(spec);
    EXPECT_EQ(curves(*plot)[0]->dataSize(), 1u);
    EXPECT_TRUE(labelText(*plot, PlotBuilder::badgeItemTitle()).contains("2 point(s) not shown"));
}

TEST(PlotBuilder, EmptySpecSaysNoData) {
    PlotSpec spec;
    spec.title = "Empty series";
    spec.experiments.push_back(measured("runs", {}));
    auto plot = PlotBuilder::build(spec);
    EXPECT_TRUE(spec.isEmpty());
    EXPECT_EQ(labelText(*plot, PlotBuilder::emptyItemTitle()), "no data");
}

TEST(PlotBuilder, PopulateReplacesItems) {
    auto plot = PlotBuilder::build(test::sampleLoadDeflection());
    const int before = curveCount(*plot);
    EXPECT_EQ(before, 3);  // measured (steady only) + 2 predictions
    PlotSpec more = test::sampleLoadDeflection();
    more.predictions.push_back(predicted("third", {{{0, 0}, {1, 1}}}));
    PlotBuilder::populate(*plot, more);
    EXPECT_EQ(curveCount(*plot), before + 1);
}

TEST(PlotKinds, FactoriesConvertSiToAxisUnits) {
    CorrelationData d;
    d.measured.push_back({"m", {{2.0, 0.004}}});
    d.predicted.push_back({"p", {{0.0, 0.0}, {4.0, 0.016}}});
    const auto ld = loadDeflectionPlot(d);
    EXPECT_DOUBLE_EQ(ld.experiments[0].points[0].x, 2.0);
    EXPECT_DOUBLE_EQ(ld.experiments[0].points[0].y, 4.0);  // 4 mm
    EXPECT_DOUBLE_EQ(ld.predictions[0].parts[0][1].y, 16.0);
    EXPECT_EQ(ld.y.unit, "mm");

    CorrelationData t;
    t.measured.push_back({"m", {{0.1, 3.14159265358979323846 / 180.0}}});
    const auto mt = momentTwistPlot(t);
    EXPECT_NEAR(mt.experiments[0].points[0].y, 1.0, 1e-12);  // 1 deg
    const auto fb = flutterBoundaryPlot(t);
    EXPECT_NEAR(fb.experiments[0].points[0].x, 0.1 * 180.0 / 3.14159265358979323846, 1e-12);
    EXPECT_EQ(fb.y.unit, "m/s");
}

TEST(PlotKinds, NodeLinePlotDrawsOutlineAndModesInMillimetres) {
    NodeLineData d;
    d.lengthM = 0.3;
    d.chordM = 0.08;
    d.modes.push_back(
        {"1st torsion", 48.0, std::nullopt, {{0.1, 0.04}}, {{{0.0, 0.04}, {0.3, 0.04}}}});
    const auto spec = nodeLinePlot(d);
    ASSERT_EQ(spec.predictions.size(), 2u);
    EXPECT_DOUBLE_EQ(spec.predictions[0].parts[0][2].x, 300.0);
    EXPECT_DOUBLE_EQ(spec.predictions[0].parts[0][2].y, 80.0);
    EXPECT_DOUBLE_EQ(spec.experiments[0].points[0].x, 100.0);
    EXPECT_TRUE(spec.experiments[0].name.contains("48.0 Hz"));
    EXPECT_TRUE(spec.predictions[1].name.contains("n/a"));
}

TEST(PlotKinds, EveryKindBuildsANonEmptyPlot) {
    const auto kinds = test::samplePlotKinds();
    EXPECT_GE(kinds.size(), 13u);
    for (const auto& [name, spec] : kinds) {
        SCOPED_TRACE(name.toStdString());
        EXPECT_FALSE(spec.isEmpty());
        EXPECT_FALSE(spec.x.unit.isEmpty() && spec.y.unit.isEmpty());
        auto plot = PlotBuilder::build(spec);
        EXPECT_GT(curveCount(*plot), 0);
    }
}

TEST(ValuePicker, ShowsValuesWithAxisTitles) {
    auto plot = PlotBuilder::build(test::sampleLoadDeflection());
    ValuePicker picker(plot->canvas());
    const QString text = picker.textAt(QPointF(12.5, 3.25));
    EXPECT_EQ(text, "Tip load [N] = 12.5, Tip deflection [mm] = 3.25");
}

// Tick labels read as the tables and the CSV write numbers, with a decimal point, also where the
// system's locale writes a comma (a German lab PC: "0,5" on an axis beside "0.5" in a table).
TEST(PlotBuilder, TickLabelsUseADecimalPointInEveryLocale) {
    const QLocale before;
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    EXPECT_EQ(QLocale().toString(0.5), "0,5");  // what Qwt's own labels would have shown
    PlotSpec spec;
    spec.x = {"Velocity", "m/s"};
    spec.y = {"Amplitude", "mm"};
    spec.experiments.push_back(measured("m", {{0.5, 1250.0}, {2.5, -0.125}}));
    auto plot = PlotBuilder::build(spec);
    for (int axis : {QwtPlot::xBottom, QwtPlot::yLeft}) {
        const QwtScaleDraw* d = plot->axisScaleDraw(axis);
        EXPECT_EQ(d->label(0.5).text(), "0.5");
        EXPECT_EQ(d->label(-0.125).text(), "-0.125");
        EXPECT_EQ(d->label(1250.0).text(), "1250");  // no group separator either
    }
    QLocale::setDefault(before);
}

// A badge's text is never clipped by its box: on a PDF device the glyphs advance wider than the
// screen metrics the box is sized with, and the last letter used to be cut off.
TEST(PlotBuilder, BadgeTextIsNotClippedByItsBox) {
    PlotSpec spec;
    spec.experiments.push_back(measured("m", {{1, 1}, {2, 2}}));
    spec.badges << "nominal material: AS4/3501-6 (flexural)";
    auto plot = PlotBuilder::build(spec);
    for (auto* item : plot->itemList(QwtPlotItem::Rtti_PlotTextLabel)) {
        if (item->title().text() != PlotBuilder::badgeItemTitle()) continue;
        const QwtText& t = static_cast<QwtPlotTextLabel*>(item)->text();
        EXPECT_TRUE(t.renderFlags() & Qt::TextDontClip);
        return;
    }
    ADD_FAILURE() << "no badge label";
}
