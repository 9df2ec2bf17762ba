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

// "Run N complete." goes when the completion is undone, and Complete is offered again for the
// run that is running once more; undoing the run itself leaves nothing to complete.
TEST_F(RunForm, MessagesAndButtonsFollowUndo) {
    auto& c = window().session().database().connection();
    std::optional<lab::TestSeries> series;
    for (const auto& s : db::SeriesRepository(c).forSpecimen("W-0290"))
        if (s.kind == lab::SeriesKind::ConstantRootAngle) series = s;
    ASSERT_TRUE(series);
    SeriesView* view = window().openSeries(series->id);
    ASSERT_NE(view, nullptr);
    auto& f = view->runForm();
    f.setValue("velocity", "21");
    f.setValue("tipDeflection", "12");
    f.setValue("tipTwist", "0.5");
    ASSERT_TRUE(f.saveRunning()) << f.generalError().toStdString();
    ASSERT_TRUE(f.complete()) << f.generalError().toStdString();
    EXPECT_TRUE(f.generalError().contains("complete")) << f.generalError().toStdString();
    window().undoStack().undo();  // the completion
    EXPECT_TRUE(f.generalError().isEmpty()) << f.generalError().toStdString();
    EXPECT_TRUE(f.complete()) << f.generalError().toStdString();  // running again: completes
    window().undoStack().undo();                                  // that completion
    window().undoStack().undo();                                  // the run itself
    EXPECT_FALSE(f.complete());
}
