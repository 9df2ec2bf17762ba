// Subcritical flutter prediction for a stored series (SeriesMargin.h) on the demo's
// turbulence-driven W-0290 series at 2 deg: the simulated rig's truth is known, so the
// identified torsion-like damping must be the rig model's roots and the trend must point at the
// first instability.
#include "db/SeriesMargin.h"
#include "TestDb.h"
#include "core/common/Units.h"
#include "core/lab/LabVocabulary.h"
#include "db/Database.h"
#include "db/DemoDatabase.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SimulatedCampaign.h"

#include <gtest/gtest.h>
#include <memory>

using namespace flutter;
using namespace flutter::db;

namespace {

class SeriesMarginDemo : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        file_ = std::make_unique<dbtest::TempFile>("series-margin");
        buildDemoDatabase(file_->path, "", nullptr);
    }
    static void TearDownTestSuite() { file_.reset(); }
    static std::unique_ptr<dbtest::TempFile> file_;
    Database db_{file_->path};
    Connection& c_ = db_.connection();
    std::int64_t turbulenceSeries() {
        const auto s = SeriesRepository(c_).find(demoTurbulenceSeries().name);
        EXPECT_TRUE(s);
        return s ? s->id : 0;
    }
    // The series' model options: 2 modes with cubic stiffening (the stored, fitted K22^C).
    static aeroelastic::AeroelasticConfig seriesConfig() {
        aeroelastic::AeroelasticConfig cfg;
        cfg.modes = 2;
        cfg.cubicStiffening = true;
        return cfg;
    }
};
std::unique_ptr<dbtest::TempFile> SeriesMarginDemo::file_;

}  // namespace

// The demo stores the turbulence series: five runs below flutter, simulated, none flagged as
// flutter (the gust's buffeting stays under the series' 0.04 V threshold), each with its record.
TEST_F(SeriesMarginDemo, DemoHasATurbulenceDrivenSeriesBelowFlutter) {
    const auto id = turbulenceSeries();
    const auto s = SeriesRepository(c_).find(id);
    ASSERT_TRUE(s);
    EXPECT_TRUE(s->simulated);
    EXPECT_NE(s->notes.find("random gust of 0.1 deg RMS in 2-100 Hz"), std::string::npos);
    const auto runs = RunRepository(c_).forSeries(id);
    ASSERT_EQ(runs.size(), demoTurbulenceSeries().velocities.size());
    for (const auto& r : runs) {
        EXPECT_TRUE(r.simulated);
        EXPECT_EQ(r.status, lab::RunStatus::Complete);
        EXPECT_FALSE(r.flutterObserved) << r.velocity;
        // A simulated run ends when its 20 s record does.
        EXPECT_NEAR(lab::isoTimeToSeconds(r.endedAt, "ended") -
                        lab::isoTimeToSeconds(r.startedAt, "started"),
                    demoTurbulenceSeries().durationS, 1e-3)
            << r.startedAt << " to " << r.endedAt;
    }
}

// Against the rig's own model (its true K22^C in the 2-mode basis): the torsion-like mode is
// identified at every run; up to 34 m/s (0.975 of the rig's onset) its frequency and damping lie
// within the identification's 99% intervals of the model's root there. Closer to the onset the
// linearised roots jump where steady stations cross a break of the piecewise-linear stall curves
// (ζ 0.057 at 34 m/s, 0.029 at 34.4 and 34.7), and the buffeting swing (0.006–0.01 V on the
// torsion bridge, twice that at 34 m/s) straddles the break, so there the identified damping is
// only required to fall below the 34 m/s one and stay positive. (The bending-like root has ζ ≈
// 0.35–0.5 at these speeds: no resonance to identify, so F of Zimmerman–Weissenburger is not
// available and the damping trend decides.)
TEST_F(SeriesMarginDemo, IdentifiedTorsionDampingIsTheRigModelsRoot) {
    auto truth = seriesConfig();
    truth.cubicTorsion = rigCubicTorsion(c_, kDemoCampaignSpecimen, truth.modes);
    SeriesMarginOptions o;
    o.coverage = 0.99;
    const auto m = analyzeSeriesMargin(c_, turbulenceSeries(), truth, o);
    ASSERT_EQ(m.runs.size(), 5u);
    double at34 = 0;
    for (const auto& r : m.runs) {
        SCOPED_TRACE("at " + std::to_string(r.velocity) + " m/s");
        const auto* t = r.identification.mode("1T");
        ASSERT_TRUE(t) << r.identification.status.reason;
        EXPECT_GT(r.model.at(0).dampingRatio, 0.3);
        if (r.velocity <= 34.0) {
            EXPECT_NEAR(t->dampingRatio, r.model.at(1).dampingRatio, t->dampingHalfWidth);
            EXPECT_NEAR(t->frequencyHz, r.model.at(1).frequencyHz, t->frequencyHalfWidth);
            at34 = t->dampingRatio;
        } else {
            EXPECT_LT(t->dampingRatio, at34);
            EXPECT_GT(t->dampingRatio, 0);
        }
    }
    EXPECT_FALSE(m.margin);
}

// With the series' own model options (the fitted K22^C): the damping trend of the torsion-like
// mode extrapolated to ζ = 0 lies within 5% of the model's first instability at 2 deg (here
// within 0.3%), and no run is skipped.
TEST_F(SeriesMarginDemo, DampingTrendPredictsTheFirstInstability) {
    const auto m = analyzeSeriesMargin(c_, turbulenceSeries(), seriesConfig());
    EXPECT_TRUE(m.skipped.empty());
    ASSERT_TRUE(m.modelOnset);
    const auto* p = m.predicted();
    ASSERT_TRUE(p);
    EXPECT_EQ(p->quantity, "damping of 1T");
    EXPECT_NEAR(p->velocity, m.modelOnset->velocity, 0.05 * m.modelOnset->velocity);
    EXPECT_NEAR(units::radToDeg(m.rootAngleRad), 2.0, 1e-9);
    EXPECT_FALSE(m.observedOnset);
}

// The campaign's series through flutter: runs at and above the first oscillating one are left
// out with the reason, and the observed onset is that run's speed.
TEST_F(SeriesMarginDemo, RunsFromTheObservedOnsetOnAreLeftOut) {
    const auto s = SeriesRepository(c_).find(demoCampaignSeries().name.empty()
                                                 ? "SIMULATED W-0290 root angle 2 deg"
                                                 : demoCampaignSeries().name);
    ASSERT_TRUE(s);
    const auto m = analyzeSeriesMargin(c_, s->id, seriesConfig());
    ASSERT_TRUE(m.observedOnset);
    EXPECT_EQ(*m.observedOnset, 35.5);
    bool saw = false;
    for (const auto& k : m.skipped) saw = saw || k.find("flutter observed") != std::string::npos;
    EXPECT_TRUE(saw);
    for (const auto& r : m.runs) EXPECT_LT(r.velocity, 35.5);
}

TEST_F(SeriesMarginDemo, UnknownSeriesIsRefused) {
    try {
        analyzeSeriesMargin(c_, 9999, seriesConfig());
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "series id");
    }
}
