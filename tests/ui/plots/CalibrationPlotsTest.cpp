// The calibration version plots against closed forms: points whose residuals are orthogonal
// to 1 and x give back the fitted line output = a + b x exactly, SSE = sum e_i^2, and the
// confidence band's half-width t_{0.975,3} s sqrt(1/n + (x - x_bar)^2/Sxx) with the tabulated
// t = 3.182446; a gross outlier is flagged; earlier versions are drawn as their stored lines
// inverted; too few points give a one-line note instead of a line.
#include "ui/plots/CalibrationPlots.h"
#include "core/common/Units.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::ui;

namespace {

constexpr double kB = 20.0, kA = 0.01;   // output = a + b w: V per m, V
constexpr double kD = 1e-4;              // V: residual unit
const double kE[5] = {1, -2, 0, 2, -1};  // sum 0, sum x e 0 at x = -2..2 mm

CalibrationVersion orthogonalVersion() {
    CalibrationVersion v;
    v.id = 4;
    v.date = "2024-05-02";
    v.slope = 1 / kB;  // the stored classical inverse
    v.intercept = -kA / kB;
    for (int i = 0; i < 5; ++i) {
        const double w = (i - 2.0) * 1e-3;  // m
        v.points.push_back({kA + kB * w + kE[i] * kD, w});
    }
    return v;
}

const PredictionSeries* prediction(const PlotSpec& s, const QString& name) {
    for (const auto& p : s.predictions)
        if (p.name == name) return &p;
    return nullptr;
}
const ExperimentSeries* experiment(const PlotSpec& s, const QString& start) {
    for (const auto& e : s.experiments)
        if (e.name.startsWith(start)) return &e;
    return nullptr;
}

}  // namespace

TEST(CalibrationPlots, LineAndConfidenceBandMatchTheClosedForm) {
    CalibrationPlotData d;
    d.version = orthogonalVersion();
    d.outputUnit = "V";
    const PlotSpec spec = calibrationPlot(d);
    EXPECT_EQ(spec.x.label(), "Tip deflection [mm]");
    EXPECT_EQ(spec.y.label(), "Bridge output [V]");
    const auto* pts = experiment(spec, "calibration points");
    ASSERT_NE(pts, nullptr);
    ASSERT_EQ(pts->points.size(), 5u);
    EXPECT_NEAR(pts->points[0].x, -2.0, 1e-12);  // mm
    const auto* line = prediction(spec, "fitted line");
    ASSERT_TRUE(line && line->parts.size() == 1);
    for (const auto& p : line->parts[0]) EXPECT_NEAR(p.y, kA + kB * p.x * 1e-3, 1e-12);
    EXPECT_NEAR(line->parts[0].front().x, -2.0, 1e-12);  // over the measured loads
    EXPECT_NEAR(line->parts[0].back().x, 2.0, 1e-12);
    const auto* band = prediction(spec, "95 % confidence band of the line");
    ASSERT_TRUE(band && band->parts.size() == 2);
    const double s = kD * std::sqrt(10.0 / 3.0);  // SSE = 10 d^2, n - 2 = 3
    for (std::size_t i = 0; i < band->parts[0].size(); ++i) {
        const double x = band->parts[0][i].x;  // mm; Sxx = 10 mm^2
        const double half = 3.182446 * s * std::sqrt(1.0 / 5 + x * x / 10.0);
        EXPECT_NEAR(band->parts[0][i].y, kA + kB * x * 1e-3 + half, 1e-9);
        EXPECT_NEAR(band->parts[1][i].y, kA + kB * x * 1e-3 - half, 1e-9);
    }
    const QStringList stats = calibrationStatistics(d);
    // se(b) = s / sqrt(Sxx), se(a) = s sqrt(1/n) at x_bar = 0; R^2 = 1 - SSE/Syy.
    const double syy = kB * kB * 10e-6 + 10.0 * kD * kD;
    EXPECT_EQ(stats.value(0), QString("R² = %1").arg(1 - 10 * kD * kD / syy, 0, 'f', 6));
    EXPECT_EQ(
        stats.value(1),
        QString("slope = 0.02 ± %1 V per mm (standard error)").arg(s / std::sqrt(10.0), 0, 'g', 3));
    EXPECT_EQ(
        stats.value(2),
        QString("intercept = 0.01 ± %1 V (standard error)").arg(s / std::sqrt(5.0), 0, 'g', 3));
    EXPECT_EQ(stats.value(3), QString("residual standard error s = %1 V, n = 5").arg(s, 0, 'g', 3));
    EXPECT_EQ(stats.value(4), "flagged (|t| > 3): none");
}

TEST(CalibrationPlots, ResidualsAreTheDeviationsFromTheLineAgainstTheOutput) {
    CalibrationPlotData d;
    d.version = orthogonalVersion();
    const PlotSpec spec = calibrationResidualPlot(d);
    EXPECT_EQ(spec.x.label(), "Bridge output [V]");
    EXPECT_EQ(spec.y.label(), "Residual of the output [V]");
    const auto* pts = experiment(spec, "calibration points");
    ASSERT_TRUE(pts && pts->points.size() == 5u);
    for (int i = 0; i < 5; ++i) {
        EXPECT_DOUBLE_EQ(pts->points[i].x, d.version.points[i].first);
        EXPECT_NEAR(pts->points[i].y, kE[i] * kD, 1e-12);
    }
    ASSERT_NE(prediction(spec, "fitted line (zero residual)"), nullptr);
    const auto* band = prediction(spec, "±3 s (residual standard error)");
    ASSERT_TRUE(band && band->parts.size() == 2);
    const double s = kD * std::sqrt(10.0 / 3.0);  // SSE = 10 d^2 over n - 2 = 3
    EXPECT_NEAR(band->parts[0][0].y, 3 * s, 1e-15);
    EXPECT_NEAR(band->parts[1][1].y, -3 * s, 1e-15);
}

TEST(CalibrationPlots, GrossOutlierIsFlaggedAndEarlierVersionsAreOverlaid) {
    CalibrationPlotData d;
    d.version.twist = true;  // a torsion version: twist in deg
    d.version.id = 7;
    for (int i = 0; i < 9; ++i) {
        const double theta = 0.01 * i;                 // rad
        const double e = (i % 2 ? 1.0 : -1.0) * 1e-4;  // alternating scatter [V]
        d.version.points.push_back({2.0 * theta + e + (i == 6 ? 0.02 : 0.0), theta});
    }
    CalibrationVersion old;
    old.id = 3;
    old.twist = true;
    old.date = "2024-01-10";
    old.slope = 0.52;  // rad per V
    old.intercept = -1e-3;
    d.previous.push_back(old);
    const PlotSpec spec = calibrationPlot(d);
    EXPECT_EQ(spec.x.label(), "Tip twist [deg]");
    const auto* flagged = experiment(spec, "flagged outlier");
    ASSERT_NE(flagged, nullptr);
    ASSERT_EQ(flagged->points.size(), 1u);
    EXPECT_NEAR(flagged->points[0].x, units::radToDeg(0.06), 1e-12);  // the seventh point
    EXPECT_EQ(experiment(spec, "calibration points")->points.size(), 8u);
    const auto* earlier = prediction(spec, "earlier version 3 (2024-01-10)");
    ASSERT_NE(earlier, nullptr);
    EXPECT_EQ(earlier->style, LineStyle::Dotted);
    const auto& seg = earlier->parts.at(0);  // output = (theta - c) / m over 0..0.08 rad
    EXPECT_NEAR(seg.front().x, 0.0, 1e-12);
    EXPECT_NEAR(seg.front().y, (0.0 + 1e-3) / 0.52, 1e-12);
    EXPECT_NEAR(seg.back().x, units::radToDeg(0.08), 1e-12);
    EXPECT_NEAR(seg.back().y, (0.08 + 1e-3) / 0.52, 1e-12);
    EXPECT_TRUE(calibrationStatistics(d).value(4).startsWith("flagged (|t| > 3): point 7 (t = "))
        << calibrationStatistics(d).value(4).toStdString();
    // The residual plot flags the same point.
    EXPECT_EQ(experiment(calibrationResidualPlot(d), "flagged outlier")->points.size(), 1u);
}

TEST(CalibrationPlots, TooFewPointsSayWhyInOneLine) {
    CalibrationPlotData d;
    d.version.points = {{0.0, 0.0}, {1.0, 0.06}};
    const PlotSpec line = calibrationPlot(d);
    EXPECT_EQ(prediction(line, "fitted line"), nullptr);
    ASSERT_FALSE(line.badges.isEmpty());
    EXPECT_TRUE(line.badges.last().startsWith("no line to draw: "));
    EXPECT_TRUE(line.badges.last().contains("at least 3 points"))
        << line.badges.last().toStdString();
    const PlotSpec res = calibrationResidualPlot(d);
    EXPECT_TRUE(res.isEmpty());
    EXPECT_TRUE(res.emptyText.startsWith("No residuals: ")) << res.emptyText.toStdString();
    EXPECT_EQ(calibrationStatistics(d).size(), 1);
}

TEST(CalibrationPlots, PlotDataOverlaysOnlyEarlierVersionsOfTheSameChannel) {
    auto cal = [](std::int64_t id, lab::GaugeChannel ch, const char* code) {
        lab::Calibration c;
        c.id = id;
        c.channel = ch;
        c.specimenCode = code;
        c.points = {{0, 0}, {1, 1}, {2, 2.1}};
        return c;
    };
    const std::vector<lab::Calibration> all = {
        cal(1, lab::GaugeChannel::Bending, "P-0290"), cal(2, lab::GaugeChannel::Torsion, "P-0290"),
        cal(3, lab::GaugeChannel::Bending, "W-0290"), cal(5, lab::GaugeChannel::Bending, "P-0290"),
        cal(6, lab::GaugeChannel::Bending, "P-0290")};
    const auto d = calibrationPlotData(all[3], all, "mV/V");
    ASSERT_EQ(d.previous.size(), 1u);
    EXPECT_EQ(d.previous[0].id, 1);
    EXPECT_EQ(d.title, "P-0290 bending calibration, version 5");
    EXPECT_EQ(d.outputUnit, "mV/V");
}
