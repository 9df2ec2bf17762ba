// The runs this program must finish before it quits (RunRepository::runningOwnedBy): running
// runs whose owner is this process, not another program's nor finished ones.
#include "Backends.h"
#include "Fixtures.h"
#include "TestDb.h"
#include "db/Database.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"

#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::db;

namespace {
class RunningRuns : public dbtest::BothBackends {};
INSTANTIATE_BOTH_BACKENDS(RunningRuns);
}  // namespace

TEST_P(RunningRuns, OnlyThisProgramsRunningRunsAreItsToFinish) {
    const dbtest::Target f{target("owned")};
    Database db(f.path);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    const auto sid = SeriesRepository(c).insert(dbtest::series("W-0290", "s1"));
    RunRepository rr(c);
    rr.insert(dbtest::run(sid, 1));  // complete
    auto mine = dbtest::run(sid, 2);
    mine.status = lab::RunStatus::Running;
    mine.endedAt.clear();
    const auto mineId = rr.insert(mine);
    auto theirs = dbtest::run(sid, 3);
    theirs.status = lab::RunStatus::Running;
    theirs.endedAt.clear();
    const auto theirsId = rr.insert(theirs);
    Statement(c, "UPDATE runs SET owner = 'other-host:42' WHERE id = ?").bindAll(theirsId).run();
    const auto owned = rr.runningOwnedBy(processOwner());
    ASSERT_EQ(owned.size(), 1u);
    EXPECT_EQ(owned[0].id, mineId);
    EXPECT_EQ(rr.runningOwnedBy("other-host:42").size(), 1u);
    EXPECT_TRUE(rr.runningOwnedBy("nobody:1").empty());
}
