// The series plots read from the database: each measured point carries its run (the record's
// id, sequence, velocity, root angle, status); a plot whose runs all lie at the abscissa the
// series holds constant, with no prediction to draw, says so in one line instead of a stripe.
#include "core/common/Units.h"
#include "db/Database.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "ui/support/ReportTestDatabase.h"
#include "ui/views/CorrelationPlots.h"

#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::ui;

namespace {

// A constant-velocity series of P-0290: four runs at 20 m/s from 1 to 4 deg, all in an LCO.
std::int64_t addConstantVelocitySeries(db::Connection& c) {
    lab::TestSeries s;
    s.name = "P-0290 at 20 m/s";
    s.specimenCode = "P-0290";
    s.kind = lab::SeriesKind::ConstantVelocity;
    const auto id = db::SeriesRepository(c).insert(s);
    for (int i = 1; i <= 4; ++i) {
        lab::WindTunnelRun r;
        r.seriesId = id;
        r.sequence = i;
        r.startedAt = "2024-05-04T10:0" + std::to_string(i) + ":00Z";
        r.endedAt = "2024-05-04T10:0" + std::to_string(i) + ":30Z";
        r.status = lab::RunStatus::Complete;
        r.velocity = 20.0;
        r.rootAngle = units::degToRad(i);
        r.tipDeflectionMean = 0.001 * i;
        r.tipTwistMean = units::degToRad(0.2 * i);
        r.tipTwistAmplitude = units::degToRad(0.5);
        r.tipDeflectionAmplitude = 0.002;
        r.flutterObserved = true;
        r.frequency = 21.0;
        db::RunRepository(c).insert(r);
    }
    return id;
}

}  // namespace

TEST(SeriesPlots, PointsCarryTheirRunsAndStripesWithoutPredictionSaySo) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath("lab.flab");
    test::buildReportTestDatabase(path);
    db::Database d(path.toStdString());
    auto& c = d.connection();

    const auto root = db::SeriesRepository(c).find("P-0290 root 2 deg");
    ASSERT_TRUE(root);
    const auto runs = db::RunRepository(c).forSeries(root->id);
    const SeriesPlots computing = seriesPlots(d, root->id, nullptr, "computing…");
    std::size_t seen = 0;
    for (const auto& e : computing.flutterBoundary.experiments)
        for (const auto& p : e.points) {
            ASSERT_TRUE(p.run.has_value());
            const auto r = std::find_if(runs.begin(), runs.end(),
                                        [&](const auto& x) { return x.id == p.run->id; });
            ASSERT_NE(r, runs.end());
            EXPECT_EQ(p.run->number, r->sequence);
            EXPECT_EQ(p.run->velocity, r->velocity);
            EXPECT_EQ(p.run->rootAngle, r->rootAngle);
            EXPECT_EQ(p.run->status, "complete");
            EXPECT_EQ(p.run->simulated, r->simulated);
            EXPECT_EQ(p.run->series, "P-0290 root 2 deg");
            EXPECT_EQ(p.y, r->velocity);  // the boundary plots the run's velocity
            ++seen;
        }
    EXPECT_EQ(seen, runs.size());
    // While the prediction is computed the runs at 2° stay (the curves may come); a prediction
    // with no boundary leaves a stripe at 2°: one line instead.
    EXPECT_FALSE(computing.flutterBoundary.isEmpty());
    const SeriesPrediction none;
    const SeriesPlots done = seriesPlots(d, root->id, &none, "");
    EXPECT_TRUE(done.flutterBoundary.isEmpty());
    EXPECT_EQ(done.flutterBoundary.emptyText.toStdString(),
              "All 4 runs at root angle of attack = 2 deg: nothing to plot against it (the series "
              "holds it constant).");
    EXPECT_FALSE(done.lco[3].isEmpty());  // against velocity, which the series varies

    // A constant-velocity series gets no LCO prediction: its LCO plots say why at once.
    const auto cv = addConstantVelocitySeries(c);
    const SeriesPlots atU = seriesPlots(d, cv, nullptr, "computing…");
    for (const auto& l : atU.lco) {
        EXPECT_TRUE(l.isEmpty()) << l.title.toStdString();
        EXPECT_TRUE(l.emptyText.startsWith("All 4 runs at velocity = 20 m/s: "))
            << l.emptyText.toStdString();
    }
    EXPECT_FALSE(atU.steadyDeflection.isEmpty());  // against root angle, 1 to 4 deg
}
