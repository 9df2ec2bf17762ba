// Two series of two specimens in one plot, on the model data: the flutter-boundary plots of
// series reports of P-0290 and P+1520 (measured onsets over the model's first instability and
// branches) overlaid keep every point and curve of each, told apart by colour and shape and
// named by series, the axes hold both, and plots of different quantities refuse to overlay.
#include "ui/plots/PlotOverlay.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/structure/Specimen.h"
#include "db/Database.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "ui/plots/PlotBuilder.h"
#include "ui/report/ReportComposer.h"
#include "ui/support/ReportTestDatabase.h"
#include "ui/views/CorrelationPlots.h"

#include <QTemporaryDir>
#include <gtest/gtest.h>
#include <qwt_plot.h>

using namespace flutter;
using namespace flutter::ui;

namespace {

// The report test database plus a P+1520 series of the same four runs at 2°.
void addP1520Series(const QString& path) {
    db::Database d(path.toStdString());
    auto& c = d.connection();
    db::SpecimenRepository(c).insert(structure::bundledSpecimen("P+1520"));
    lab::TestSeries s;
    s.name = "P+1520 root 2 deg";
    s.specimenCode = "P+1520";
    s.kind = lab::SeriesKind::ConstantRootAngle;
    const auto id = db::SeriesRepository(c).insert(s);
    int seq = 0;
    for (double u : {20.0, 22.0, 24.0, 26.0}) {
        lab::WindTunnelRun r;
        r.seriesId = id;
        r.sequence = ++seq;
        r.startedAt = "2024-05-03T10:0" + std::to_string(seq) + ":00Z";
        r.endedAt = "2024-05-03T10:0" + std::to_string(seq) + ":30Z";
        r.status = lab::RunStatus::Complete;
        r.velocity = u;
        r.rootAngle = units::degToRad(2.0);
        r.airDensity = 1.226;
        r.flutterObserved = u >= 24.0;
        if (r.flutterObserved) r.frequency = 25.0;
        db::RunRepository(c).insert(r);
    }
}

PlotSpec boundaryOf(db::Database& d, const QString& series) {
    const auto doc = composeReport(d, {ReportScope::Series, series}, {"2024-06-01", "lab", {}});
    for (const auto* p : doc.plots())
        if (p->spec.title.startsWith("Flutter boundary")) return p->spec;
    ADD_FAILURE() << "no flutter boundary plot for " << series.toStdString();
    return {};
}

}  // namespace

TEST(PlotOverlay, FlutterBoundariesOfTwoSpecimensEachWithItsOwnPrediction) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath("lab.flab");
    test::buildReportTestDatabase(path);
    addP1520Series(path);
    db::Database d(path.toStdString());
    const PlotSpec a = boundaryOf(d, "P-0290 root 2 deg"), b = boundaryOf(d, "P+1520 root 2 deg");
    ASSERT_FALSE(a.predictions.empty());
    ASSERT_FALSE(b.predictions.empty());
    // Two laminates, two models: the predicted first instabilities differ.
    EXPECT_NE(a.predictions[0].parts[0][0].y, b.predictions[0].parts[0][0].y);

    const PlotSpec o = overlayPlot({{"P-0290 root 2 deg", a}, {"P+1520 root 2 deg", b}},
                                   "Flutter boundaries: P-0290 and P+1520");
    EXPECT_EQ(o.title, "Flutter boundaries: P-0290 and P+1520");
    EXPECT_EQ(o.x.label(), a.x.label());
    EXPECT_EQ(o.y.label(), a.y.label());
    ASSERT_EQ(o.experiments.size(), a.experiments.size() + b.experiments.size());
    ASSERT_EQ(o.predictions.size(), a.predictions.size() + b.predictions.size());
    // Every source curve is there under its series' name, points and style unchanged, in the
    // series' colour.
    const PlotSpec* src[2] = {&a, &b};
    const QString label[2] = {"P-0290 root 2 deg", "P+1520 root 2 deg"};
    std::size_t e = 0, p = 0;
    for (int k = 0; k < 2; ++k) {
        for (const auto& s : src[k]->experiments) {
            const auto& t = o.experiments[e++];
            EXPECT_EQ(t.name, label[k] + ": " + s.name);
            ASSERT_EQ(t.points.size(), s.points.size());
            for (std::size_t i = 0; i < s.points.size(); ++i) {
                EXPECT_EQ(t.points[i].x, s.points[i].x);
                EXPECT_EQ(t.points[i].y, s.points[i].y);
            }
            EXPECT_EQ(t.color, paletteColor(k));
        }
        for (const auto& s : src[k]->predictions) {
            const auto& t = o.predictions[p++];
            EXPECT_EQ(t.name, label[k] + ": " + s.name);
            EXPECT_EQ(t.style, s.style);
            EXPECT_EQ(t.color, paletteColor(k));
            ASSERT_EQ(t.parts.size(), s.parts.size());
            for (std::size_t j = 0; j < s.parts.size(); ++j) {
                ASSERT_EQ(t.parts[j].size(), s.parts[j].size());
                for (std::size_t i = 0; i < s.parts[j].size(); ++i)
                    EXPECT_EQ(t.parts[j][i].y, s.parts[j][i].y);
            }
        }
    }
    EXPECT_NE(o.experiments.front().shape, o.experiments.back().shape);
    // Built, its axes hold every point and every predicted point of both.
    auto plot = PlotBuilder::build(o);
    const QwtInterval xi = plot->axisInterval(QwtPlot::xBottom);
    const QwtInterval yi = plot->axisInterval(QwtPlot::yLeft);
    for (const auto& s : o.experiments)
        for (const auto& pt : s.points) EXPECT_TRUE(xi.contains(pt.x) && yi.contains(pt.y));
    for (const auto& s : o.predictions)
        for (const auto& part : s.parts)
            for (const auto& pt : part)
                EXPECT_TRUE(xi.contains(pt.x) && yi.contains(pt.y)) << s.name.toStdString();
}

TEST(PlotOverlay, PlotsOfDifferentQuantitiesRefuseToOverlay) {
    PlotSpec v, f;
    v.x = f.x = {"Root angle of attack", "deg"};
    v.y = {"Flutter velocity", "m/s"};
    f.y = {"Flutter frequency", "Hz"};
    try {
        overlayPlot({{"P-0290", v}, {"P+1520", f}});
        FAIL() << "overlaid a frequency on a velocity";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "overlay y axis of 'P+1520'");
        EXPECT_EQ(e.value(), "Flutter frequency [Hz]");
        EXPECT_EQ(e.rule(), "must be Flutter velocity [m/s] like the first plot's: only plots of "
                            "one quantity overlay");
    }
    EXPECT_THROW(overlayPlot({}), InputError);
}

TEST(PlotOverlay, BadgesOfEveryPartAreSaidOnceOthersNameTheirPart) {
    PlotSpec a, b;
    a.badges = QStringList{"simulated series", "assumed material: Styrofoam HD-300"};
    b.badges = QStringList{"simulated series"};
    const PlotSpec o = overlayPlot({{"A", a}, {"B", b}});
    EXPECT_EQ(o.badges, (QStringList{"simulated series", "A: assumed material: Styrofoam HD-300"}));
}

// The series views' plots of two series overlaid kind by kind keep each series' runs, which
// still tell their run and series on hover.
TEST(PlotOverlay, SeriesPlotsOverlayKindByKindWithTheirRuns) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath("lab.flab");
    test::buildReportTestDatabase(path);
    addP1520Series(path);
    db::Database d(path.toStdString());
    std::vector<std::pair<QString, SeriesPlots>> series;
    for (const auto& s : db::SeriesRepository(d.connection()).all())
        if (s.name == "P-0290 root 2 deg" || s.name == "P+1520 root 2 deg")
            series.push_back(
                {QString::fromStdString(s.name), seriesPlots(d, s.id, nullptr, "off")});
    ASSERT_EQ(series.size(), 2u);
    const SeriesPlots o = overlaySeriesPlots(series);
    std::size_t runs = 0;
    for (const auto& e : o.flutterBoundary.experiments) {
        runs += e.points.size();
        for (const auto& p : e.points) {
            ASSERT_TRUE(p.run.has_value());
            EXPECT_TRUE(e.name.startsWith(p.run->series + ": ")) << e.name.toStdString();
        }
    }
    EXPECT_EQ(runs, 8u);  // four runs of each series
    EXPECT_EQ(o.flutterBoundary.title, "P-0290 root 2 deg, P+1520 root 2 deg: flutter boundary");
    EXPECT_EQ(o.lco[2].y.label(), series[0].second.lco[2].y.label());
}
