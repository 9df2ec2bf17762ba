// The run form of a series (ui/editors/RunLogForm): a series of constant root angle starts the
// form at the angle of its last run, so the next run is logged at it without retyping.
#include "ui/editors/RunLogForm.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "ui/data/DatabaseSession.h"
#include "ui/support/LabFixture.h"
#include "ui/views/SeriesView.h"

#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::ui;

namespace {
class RunForm : public test::LabFixture {};
}  // namespace

TEST_F(RunForm, ConstantRootAngleSeriesPrefillsTheLastRunsAngle) {
    auto& c = window().session().database().connection();
    std::optional<lab::TestSeries> series;
    for (const auto& s : db::SeriesRepository(c).forSpecimen("W-0290"))
        if (s.kind == lab::SeriesKind::ConstantRootAngle) series = s;
    ASSERT_TRUE(series);
    const auto runs = db::RunRepository(c).forSeries(series->id);
    ASSERT_FALSE(runs.empty());
    SeriesView* view = window().openSeries(series->id);
    ASSERT_NE(view, nullptr);
    EXPECT_EQ(view->runForm().text("rootAngle"), "2");  // the demo series' 2 deg
    EXPECT_EQ(view->runForm().text("velocity"), "");    // the velocity changes from run to run
}
