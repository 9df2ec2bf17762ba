// The background runner of the analyses: a job that never ends stops when cancelled (and says
// so), a finished job's result is cached under its kind and inputs, and a second start with
// the same inputs is a cache hit that never runs the job.
#include "ui/analysis/AnalysisRunner.h"
#include "ui/data/DatabaseSession.h"

#include <QTemporaryDir>
#include <QThread>
#include <gtest/gtest.h>
#include <stdexcept>

using namespace flutter;
using namespace flutter::ui;

TEST(AnalysisRunner, CancelStopsTheJobAndCacheHitsSkipIt) {
    QTemporaryDir dir;
    DatabaseSession session;
    ASSERT_TRUE(session.open(dir.filePath("c.flab"), true));
    AnalysisRunner runner(session);
    QString failure;
    int finished = 0;
    bool lastFromCache = false;
    QObject::connect(&runner, &AnalysisRunner::failed,
                     [&](const QString&, const QString& m) { failure = m; });
    QObject::connect(&runner, &AnalysisRunner::finished,
                     [&](const QString&, const Json&, bool cached) {
                         ++finished;
                         lastFromCache = cached;
                     });
    Json inputs{Json::Object{}};
    inputs["n"] = Json(3);
    // A job that would run forever unless cancelled.
    runner.start("t", "test_job", inputs, [](const ProgressCallback& p) -> Json {
        for (;;) {
            if (!p(0.5, "spinning")) throw Cancelled();
            QThread::msleep(1);
        }
    });
    EXPECT_TRUE(runner.isRunning());
    runner.cancel();
    runner.waitForIdle();
    EXPECT_EQ(failure, "cancelled by the user");
    EXPECT_EQ(finished, 0);
    runner.start("t", "test_job", inputs, [](const ProgressCallback&) { return Json(42); });
    runner.waitForIdle();
    EXPECT_EQ(finished, 1);
    EXPECT_FALSE(lastFromCache);
    runner.start("t", "test_job", inputs,
                 [](const ProgressCallback&) -> Json { throw std::runtime_error("not cached"); });
    EXPECT_FALSE(runner.isRunning());
    EXPECT_EQ(finished, 2);
    EXPECT_TRUE(lastFromCache);
    EXPECT_EQ(runner.cacheHits(), 1);
}
