// A static test's plots (ui/views/CorrelationPlots.h staticTestPlots): a couple test plots
// twist against its moment F·c and has no load–deflection plot; a load at mid-chord has no
// moment–twist plot; each empty plot says why in one line instead of drawing a stripe.
#include "core/common/Units.h"
#include "db/StaticTestRepository.h"
#include "ui/data/DatabaseSession.h"
#include "ui/support/LabFixture.h"
#include "ui/views/CorrelationPlots.h"

#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::ui;

namespace {
class StaticPlotsTest : public test::LabFixture {};
}  // namespace

TEST_F(StaticPlotsTest, CoupleAndMidChordTestsPlotWhatTheyMeasure) {
    auto& d = window().session().database();
    db::StaticTestRepository repo(d.connection());
    std::optional<lab::StaticTest> couple;
    for (const auto& t : repo.forSpecimen("W-0290"))
        if (t.loadKind == lab::StaticLoadKind::Couple) couple = t;
    ASSERT_TRUE(couple) << "the demo campaign has a couple test";
    const auto cp = staticTestPlots(d, couple->id);
    EXPECT_TRUE(cp.loadDeflection.isEmpty());
    EXPECT_TRUE(cp.loadDeflection.emptyText.contains("couple test"))
        << cp.loadDeflection.emptyText.toStdString();
    ASSERT_FALSE(cp.momentTwist.experiments.empty());
    // x is the tip moment F·c [N·m] of each point (c = 76 mm), y its twist [deg].
    const auto& pts = cp.momentTwist.experiments[0].points;
    double maxF = 0;
    for (const auto& p : couple->points)
        maxF = std::max(maxF, p.weights.value_or(0) * units::kStandardGravity);
    double maxM = 0;
    for (const auto& p : pts) maxM = std::max(maxM, p.x);
    EXPECT_NEAR(maxM, maxF * 0.076, 1e-9);

    // The same points with the load at mid-chord: no tip moment.
    lab::StaticTest mid = *couple;
    mid.label = "force at mid-chord";
    mid.loadKind = lab::StaticLoadKind::Force;
    mid.loadChordPosition = 0.5;
    for (auto& p : mid.points) p.deflection = 0.001 * p.sequence;
    const auto id = repo.insert(mid);
    const auto mp = staticTestPlots(d, id);
    EXPECT_TRUE(mp.momentTwist.isEmpty());
    EXPECT_TRUE(mp.momentTwist.emptyText.contains("mid-chord"));
    EXPECT_FALSE(mp.loadDeflection.isEmpty());
}
