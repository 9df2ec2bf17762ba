// The stability boundary's branches as plot curves (ui/plots/PlotKinds.h boundaryCurves): the
// first instability solid across root angles, every branch dashed and named by its kind, in
// the plot's units (deg on x).
#include "core/common/Units.h"
#include "ui/analysis/AnalysisRunner.h"
#include "ui/plots/PlotBuilder.h"
#include "ui/plots/PlotExporter.h"
#include "ui/plots/PlotKinds.h"

#include <QImage>
#include <QPainter>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_symbol.h>

#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::ui;

namespace {
// P-0290's boundary as the CLI prints it over 4:10:2° (docs/cli/aeroelastic.md): torsion-like
// first at 4° and 6°, bending-like from 8°; the torsional branch continued above it.
std::vector<correlation::BoundaryCurvePoint> plateBranches() {
    const auto d = [](double deg) { return units::degToRad(deg); };
    return {{d(4), 21.71, 9.63, "bending-like", "onset", false},
            {d(4), 20.62, 30.21, "torsion-like", "onset, continued", true},
            {d(6), 17.96, 31.75, "torsion-like", "onset, continued", true},
            {d(6), 18.26, 9.48, "bending-like", "onset", false},
            {d(8), 15.19, 9.32, "bending-like", "onset", true},
            {d(8), 16.84, 32.14, "torsion-like", "onset, continued", false},
            {d(8), 27.9, 0, "divergence", "onset", false},
            {d(10), 14.09, 9.29, "bending-like", "onset", true},
            {d(10), 16.41, 32.14, "torsion-like", "onset, continued", false},
            {d(10), 16.9, 31.0, "torsion-like", "continued", false}};
}
const PredictedCurve* named(const std::vector<PredictedCurve>& cs, const QString& name) {
    for (const auto& c : cs)
        if (c.name == name) return &c;
    return nullptr;
}
}  // namespace

TEST(BoundaryCurves, FirstInstabilityIsTheLowestBranchAtEveryRootAngleSolid) {
    const auto cs = boundaryCurves(plateBranches(), false);
    ASSERT_FALSE(cs.empty());
    EXPECT_EQ(cs[0].name, "first instability");
    EXPECT_EQ(cs[0].style, LineStyle::Solid);
    ASSERT_EQ(cs[0].points.size(), 4u);
    const double expected[] = {20.62, 17.96, 15.19, 14.09};  // min over the branches per angle
    for (size_t i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(cs[0].points[i].y, expected[i]) << i;
    EXPECT_NEAR(cs[0].points[0].x, units::degToRad(4), 1e-15);  // SI; the plot converts
    for (size_t i = 1; i < cs.size(); ++i) EXPECT_EQ(cs[i].style, LineStyle::Dashed) << i;
}

TEST(BoundaryCurves, BranchesAreNamedByKindAndSecondOfAKindIsNumbered) {
    const auto cs = boundaryCurves(plateBranches(), false);
    const auto* bending = named(cs, "bending-like branch");
    const auto* torsion = named(cs, "torsion-like branch");
    const auto* torsion2 = named(cs, "torsion-like branch 2");
    const auto* divergence = named(cs, "divergence");
    ASSERT_TRUE(bending && torsion && torsion2 && divergence);
    EXPECT_EQ(bending->points.size(), 4u);  // every angle, first or not
    EXPECT_EQ(torsion->points.size(), 4u);
    ASSERT_EQ(torsion2->points.size(), 1u);
    EXPECT_DOUBLE_EQ(torsion2->points[0].y, 16.9);  // the higher of the two at 10°
    EXPECT_EQ(divergence->points.size(), 1u);
}

TEST(BoundaryCurves, FrequencyCurvesLeaveDivergenceOut) {
    const auto cs = boundaryCurves(plateBranches(), true);
    EXPECT_FALSE(named(cs, "divergence"));
    ASSERT_EQ(cs[0].name, "first instability");
    EXPECT_DOUBLE_EQ(cs[0].points[0].y, 30.21);
    EXPECT_DOUBLE_EQ(cs[0].points[3].y, 9.29);
    EXPECT_TRUE(boundaryCurves({}, false).empty());
}

// The status bar says what is computed in words, not the cache's kind.
TEST(AnalysisTitle, CacheKindsReadAsWords) {
    EXPECT_EQ(analysisTitle("series_prediction_v3"), "the series' predictions");
    EXPECT_EQ(analysisTitle("vibration_prediction_v1"), "the vibration-test prediction");
    EXPECT_EQ(analysisTitle("some_new_thing_v2"), "some new thing");
}

// A prediction at a single root angle (a series of one angle) is a curve of one point: it is
// drawn as a short bar in the curve's colour, not left invisible.
TEST(BoundaryCurves, SinglePointPredictionIsDrawn) {
    PlotSpec spec;
    spec.x = {"Root angle of attack", "deg"};
    spec.y = {"Flutter velocity", "m/s"};
    spec.x.min = 1, spec.x.max = 3, spec.y.min = 30, spec.y.max = 36;
    PredictionSeries one;
    one.name = "first instability";
    one.color = QColor(200, 0, 0);
    one.parts.push_back({{2, 33}});
    spec.predictions.push_back(one);
    auto plot = PlotBuilder::build(spec);
    int bars = 0;
    for (auto* item : plot->itemList(QwtPlotItem::Rtti_PlotCurve)) {
        const auto* c = static_cast<QwtPlotCurve*>(item);
        if (c->title().text() == "first instability" && c->symbol() &&
            c->symbol()->style() == QwtSymbol::HLine)
            ++bars;
    }
    EXPECT_EQ(bars, 1);
    // Red pixels with the point on the canvas, less those with it off the axes (legend only).
    const auto redPixels = [](QwtPlot& p) {
        QImage img(400, 300, QImage::Format_ARGB32);
        img.fill(Qt::white);
        {
            QPainter painter(&img);
            renderPlotInto(p, painter, QRectF(0, 0, 400, 300));
        }
        int n = 0;
        for (int y = 0; y < img.height(); ++y)
            for (int x = 0; x < img.width(); ++x) {
                const QColor px = img.pixelColor(x, y);
                n += px.red() > 150 && px.green() < 80 && px.blue() < 80;
            }
        return n;
    };
    spec.predictions[0].parts[0][0].x = 10;  // outside 1..3: not drawn
    auto off = PlotBuilder::build(spec);
    EXPECT_GT(redPixels(*plot) - redPixels(*off), 20);  // the bar itself is painted
}

// A velocity line keeps its colour when a line is added, and no two velocities share one
// (today's index palette gave 20 and 36 m/s the same colour).
TEST(VelocityColours, StableWhenALineIsAddedAndDistinct) {
    auto colourOf = [](const std::vector<double>& speeds, double u) {
        std::vector<VelocityLine> lines;
        for (double v : speeds) lines.push_back({v, {{0.01, 0.001}}, {{0, 0}, {0.02, 0.002}}});
        const PlotSpec spec = steadyTipPlot(TipQuantity::Deflection, lines);
        for (const auto& e : spec.experiments)
            if (e.name.startsWith(QString("U = %1 m/s").arg(u, 0, 'f', 1))) return *e.color;
        return QColor();
    };
    const QColor before = colourOf({20, 24, 28, 32, 36}, 36);
    EXPECT_EQ(colourOf({16, 20, 24, 28, 32, 36}, 36), before);  // a slower line added first
    EXPECT_NE(colourOf({20, 36}, 20), colourOf({20, 36}, 36));
    // Distinct over a tunnel's range at 0.5 m/s steps (the run bins), and never near-white.
    QColor last;
    for (double u = 5; u <= 45; u += 0.5) {
        const QColor c = velocityColor(u);
        EXPECT_NE(c, last) << u;
        EXPECT_LT(c.lightness(), 200) << u;
        last = c;
    }
}
