// Several stations writing one notebook at once (docs/database.md, "Several programs at once"),
// on either backend: writers take turns (SQLite's write lock; the server's advisory lock of a
// writing transaction), so that concurrent runs get distinct numbers, and a client killed in
// the middle of a transaction leaves the data whole.
#include "Backends.h"
#include "Fixtures.h"
#include "TestDb.h"

#include "db/Acquisition.h"

#include <csignal>
#include <gtest/gtest.h>
#include <set>
#include <sys/wait.h>
#include <unistd.h>

using namespace flutter;
using namespace flutter::db;

namespace {
class SeveralStations : public dbtest::BothBackends {};
INSTANTIATE_BOTH_BACKENDS(SeveralStations);

// A child process: logs `n` new runs of W-0290 into series "shared", exits 0 (1 on an error,
// printed).
[[noreturn]] void logRuns(const std::string& target, int n) {
    int code = 0;
    try {
        OpenOptions o;
        o.recoverInterrupted = false;
        Database db(target, o);
        RecordedRunSpec spec;
        spec.specimen = "W-0290";
        spec.series = "shared";
        spec.velocity = 12;
        for (int i = 0; i < n; ++i) beginRecordedRun(db.connection(), spec);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "station %d: %s\n", static_cast<int>(::getpid()), e.what());
        code = 1;
    }
    ::_exit(code);
}
}  // namespace

TEST_P(SeveralStations, TwoProcessesLogging100RunsEachGet200DistinctNumbers) {
    const dbtest::Target f{target("stations")};
    {
        Database db(f.path);
        dbtest::fillBundled(db.connection());
    }
    std::vector<pid_t> kids;
    for (int k = 0; k < 2; ++k) {
        const pid_t p = ::fork();
        ASSERT_GE(p, 0);
        if (p == 0) logRuns(f.path, 100);
        kids.push_back(p);
    }
    for (pid_t p : kids) {
        int status = 0;
        ::waitpid(p, &status, 0);
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "a station failed";
    }
    Database db(f.path);
    const auto series = SeriesRepository(db.connection()).find("shared");
    ASSERT_TRUE(series);
    const auto runs = RunRepository(db.connection()).forSeries(series->id);
    ASSERT_EQ(runs.size(), 200u);
    std::set<int> numbers;
    for (const auto& r : runs) numbers.insert(r.sequence);
    EXPECT_EQ(numbers.size(), 200u);
    EXPECT_EQ(*numbers.begin(), 1);
    EXPECT_EQ(*numbers.rbegin(), 200);  // no number skipped either
}

TEST_P(SeveralStations, AClientKilledMidTransactionLeavesTheDataWhole) {
    const dbtest::Target f{target("killed")};
    {
        Database db(f.path);
        dbtest::fillBundled(db.connection());
    }
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t p = ::fork();
    ASSERT_GE(p, 0);
    if (p == 0) {
        ::close(ready[0]);
        Database db(f.path);
        auto& c = db.connection();
        Transaction tx(c);
        for (int i = 0; i < 20; ++i) {
            auto m = laminate::MaterialLibrary::bundled().plies[0];
            m.name = "half-written " + std::to_string(i);
            MaterialRepository(c).insert(m);
        }
        (void)!::write(ready[1], "x", 1);  // mid-transaction: kill me now
        ::pause();
        ::_exit(0);
    }
    ::close(ready[1]);
    char x = 0;
    ASSERT_EQ(::read(ready[0], &x, 1), 1);
    ::close(ready[0]);
    ::kill(p, SIGKILL);
    int status = 0;
    ::waitpid(p, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    // The killed station's writes are gone, whole; its lock is released: this one writes.
    Database db(f.path);
    auto& c = db.connection();
    EXPECT_EQ(MaterialRepository(c).library().plies.size(),
              laminate::MaterialLibrary::bundled().plies.size());
    auto m = laminate::MaterialLibrary::bundled().plies[0];
    m.name = "after the kill";
    EXPECT_GT(MaterialRepository(c).insert(m), 0);
    EXPECT_EQ(SpecimenRepository(c).all().size(), 10u);
}
