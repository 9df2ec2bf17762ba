// The calibration version view and the run time-history view on the demo database: what they
// show is the stored record read back (the R² stored with the static fit is the refit's, the
// frequency stored by the run's reduction is the one marked on its history), earlier
// versions are overlaid, and a run without a stored history says so in one line.
#include "db/CalibrationRepository.h"
#include "db/Database.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/TimeHistoryRepository.h"
#include "ui/analysis/AnalysisRunner.h"
#include "ui/data/DatabaseSession.h"
#include "ui/plots/PlotView.h"
#include "ui/support/LabFixture.h"
#include "ui/views/CalibrationView.h"
#include "ui/views/TimeHistoryView.h"

#include <QTemporaryDir>
#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::ui;

namespace {

const PredictionSeries* prediction(const PlotSpec& s, const QString& start) {
    for (const auto& p : s.predictions)
        if (p.name.startsWith(start)) return &p;
    return nullptr;
}

std::size_t measuredPoints(const PlotSpec& s) {
    std::size_t n = 0;
    for (const auto& e : s.experiments) n += e.points.size();
    return n;
}

}  // namespace

TEST(CalibrationView, ShowsTheVersionItsStatisticsAndTheEarlierVersionOverlaid) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    db::Database d(test::demoDatabaseCopy(dir).toStdString());
    db::CalibrationRepository repo(d.connection());
    std::optional<lab::Calibration> current;
    for (const auto& c : repo.all())
        if (!c.supersededBy && c.channel == lab::GaugeChannel::Bending && c.points.size() >= 3)
            current = c;
    ASSERT_TRUE(current) << "the demo database has a bending calibration in force";
    // A re-calibration: the same loads read 2 % higher supersedes it.
    lab::Calibration next = *current;
    next.id = 0;
    next.date = "2026-12-18";
    for (auto& [output, physical] : next.points) output *= 1.02;
    next.slope /= 1.02;
    next.slopeStdError /= 1.02;
    const std::int64_t nextId = repo.supersede(current->id, next);

    CalibrationView older(d, current->id);
    // R² is symmetric in x and y: the stored one (of the fit made at calibration time) is the
    // refit's, to the 6 decimals shown.
    EXPECT_TRUE(
        older.statisticsText().startsWith(QString("R² = %1\n").arg(current->rSquared, 0, 'f', 6)))
        << older.statisticsText().toStdString();
    EXPECT_EQ(measuredPoints(older.linePlot().spec()), current->points.size());
    EXPECT_EQ(prediction(older.linePlot().spec(), "earlier version"), nullptr);
    EXPECT_TRUE(
        older.linePlot().spec().badges.contains(QString("superseded by version %1").arg(nextId)));

    CalibrationView view(d, nextId);
    const PlotSpec& spec = view.linePlot().spec();
    EXPECT_TRUE(spec.title.contains(QString("version %1").arg(nextId))) << spec.title.toStdString();
    EXPECT_TRUE(spec.badges.contains("in force"));
    const auto* earlier = prediction(spec, QString("earlier version %1").arg(current->id));
    ASSERT_NE(earlier, nullptr);
    // The earlier line, output = (w - c)/m, is the classical inverse of the fit a + b w it
    // was stored from, so the new fit of outputs read 2 % higher is 1.02 times it everywhere.
    const auto* line = prediction(spec, "fitted line");
    ASSERT_NE(line, nullptr);
    for (std::size_t end : {std::size_t(0), line->parts[0].size() - 1}) {
        const auto& newAt = line->parts[0][end];
        const auto& oldAt = earlier->parts[0][end == 0 ? 0 : 1];
        EXPECT_DOUBLE_EQ(newAt.x, oldAt.x);
        EXPECT_NEAR(newAt.y / oldAt.y, 1.02, 1e-6);
    }
    EXPECT_EQ(view.residualPlot().spec().x.label().left(13), "Bridge output");
    EXPECT_EQ(measuredPoints(view.residualPlot().spec()), next.points.size());
}

TEST(TimeHistoryView, MarksTheStoredReductionAndSaysWhenThereIsNoHistory) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    db::Database d(test::demoDatabaseCopy(dir).toStdString());
    db::TimeHistoryRepository histories(d.connection());
    std::optional<lab::WindTunnelRun> withHistory, without;
    for (const auto& series : db::SeriesRepository(d.connection()).all())
        for (const auto& r : db::RunRepository(d.connection()).forSeries(series.id)) {
            const bool stored = !histories.channels(r.id).empty();
            if (stored && r.frequency && !withHistory) withHistory = r;
            if (!stored && !without) without = r;
        }
    ASSERT_TRUE(withHistory) << "the demo campaign stores its runs' records";
    TimeHistoryView view(d, withHistory->id);
    ASSERT_EQ(view.plots().size(), 2u);
    const auto* sine = prediction(view.plots()[0]->spec(), "fitted sine, f = ");
    ASSERT_NE(sine, nullptr);
    // The run's stored frequency came from the same record by the run's reduction.
    EXPECT_EQ(sine->name,
              QString("fitted sine, f = %1 Hz").arg(*withHistory->frequency, 0, 'f', 3));
    EXPECT_TRUE(view.summaryText().contains("bending: mean ")) << view.summaryText().toStdString();
    if (without) {
        TimeHistoryView empty(d, without->id);
        EXPECT_TRUE(empty.plots().empty());
        EXPECT_TRUE(empty.summaryText().endsWith("has no stored time history: nothing to plot."))
            << empty.summaryText().toStdString();
    }
}

namespace {
class TreeOpensViews : public test::LabFixture {};
}  // namespace

// Double-clicking a calibration version in the tree opens its view; a run with a stored time
// history opens its series and its time-history view.
TEST_F(TreeOpensViews, CalibrationVersionAndRunTimeHistory) {
    auto& d = window().session().database();
    const auto cals = db::CalibrationRepository(d.connection()).all();
    ASSERT_FALSE(cals.empty());
    auto* cal =
        qobject_cast<CalibrationView*>(window().openEntity(NodeKind::Calibration, cals[0].id));
    ASSERT_NE(cal, nullptr);
    EXPECT_EQ(measuredPoints(cal->linePlot().spec()), cals[0].points.size());
    db::TimeHistoryRepository histories(d.connection());
    for (const auto& series : db::SeriesRepository(d.connection()).all())
        for (const auto& r : db::RunRepository(d.connection()).forSeries(series.id))
            if (!histories.channels(r.id).empty()) {
                auto* view =
                    qobject_cast<TimeHistoryView*>(window().openEntity(NodeKind::Run, r.id));
                ASSERT_NE(view, nullptr);
                EXPECT_FALSE(view->plots().empty());
                window().runner().cancel();
                window().runner().waitForIdle();
                return;
            }
    FAIL() << "the demo campaign stores its runs' records";
}
