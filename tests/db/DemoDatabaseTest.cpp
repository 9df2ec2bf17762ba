#include "db/DemoDatabase.h"
#include "TestDb.h"
#include "core/common/Error.h"
#include "db/AirfoilRepository.h"
#include "db/Database.h"
#include "db/MaterialRepository.h"
#include "db/Migrations.h"
#include "db/RepoSupport.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"

#include <cstdlib>
#include <gtest/gtest.h>

using namespace flutter::db;

TEST(DemoDatabase, BuildsFromBundledDataAndFramesWhenPresent) {
    dbtest::TempFile f("demo");
    const std::string frames = std::string(FLUTTERLAB_SHARED_DIR) + "/data/mcalister";
    std::vector<std::string> notes;
    buildDemoDatabase(f.path, frames, &notes);
    buildDemoDatabase(f.path, frames, &notes);  // rebuilding replaces it
    Database db(f.path);
    EXPECT_EQ(SpecimenRepository(db.connection()).all().size(), 10u);
    EXPECT_EQ(MaterialRepository(db.connection()).library().plies.size(), 1u);
    const auto names = AirfoilRepository(db.connection()).frameNames();
    if (dbtest::slurp(frames + "/frame_8019.csv").empty())
        GTEST_SKIP() << "no frames at " << frames;
    EXPECT_EQ(names.size(), 6u);
    EXPECT_TRUE(SeriesRepository(db.connection()).find("McAlister frames"));
}

TEST(DemoDatabase, LeavesTheFrameSeriesOutWithANote) {
    dbtest::TempFile f("demo2");
    std::vector<std::string> notes;
    buildDemoDatabase(f.path, "/nonexistent/frames", &notes);
    bool noted = false;
    for (const auto& n : notes) noted |= n.find("left out") != std::string::npos;
    EXPECT_TRUE(noted);
    Database db(f.path);
    EXPECT_TRUE(AirfoilRepository(db.connection()).frameNames().empty());
    EXPECT_FALSE(SeriesRepository(db.connection()).find("McAlister frames"));
}

TEST(DemoDatabase, DefaultPathsFollowTheEnvironment) {
    const char* h = std::getenv("HOME");
    const std::string home = h ? h : "";
    ::setenv("FLUTTERLAB_DEMO_DB", "/x/demo.flab", 1);
    EXPECT_EQ(defaultDemoDatabasePath(), "/x/demo.flab");
    ::unsetenv("FLUTTERLAB_DEMO_DB");
    ::setenv("XDG_DATA_HOME", "/data", 1);
    EXPECT_EQ(defaultDemoDatabasePath(), "/data/FlutterLab/demo.flab");
    ::unsetenv("XDG_DATA_HOME");
    ::setenv("HOME", "/home/u", 1);
    EXPECT_EQ(defaultDemoDatabasePath(), "/home/u/.local/share/FlutterLab/demo.flab");
    ::unsetenv("FLUTTERLAB_FRAMES_DIR");
    EXPECT_EQ(defaultFramesDir(), "");
    EXPECT_EQ(defaultFramesDir("/src"), "/src/../shared/data/mcalister");
    ::setenv("FLUTTERLAB_FRAMES_DIR", "/frames", 1);
    EXPECT_EQ(defaultFramesDir("/src"), "/frames");
    ::unsetenv("FLUTTERLAB_FRAMES_DIR");
    if (h) ::setenv("HOME", home.c_str(), 1);
}

TEST(DemoDatabase, RebuildingGivesTheSameBytes) {
    // written_at is fixed to the rig's date while the demo is built (ScopedWriteTime), and
    // everything else it writes is deterministic: two builds are the same file.
    dbtest::TempFile a("demo-a"), b("demo-b");
    buildDemoDatabase(a.path, "/nonexistent/frames", nullptr);
    buildDemoDatabase(b.path, "/nonexistent/frames", nullptr);
    const std::string x = dbtest::slurp(a.path), y = dbtest::slurp(b.path);
    ASSERT_FALSE(x.empty());
    EXPECT_TRUE(x == y) << "demo databases differ (" << x.size() << " vs " << y.size() << " bytes)";
    Database db(a.path);
    Statement st(db.connection(), "SELECT count(*) FROM materials WHERE written_at <> ?");
    st.bind(1, std::string(kDemoWriteTime));
    ASSERT_TRUE(st.step());
    EXPECT_EQ(st.getInt(0), 0);
    // Nor does the machine that built it show: every record's author is the demo's.
    for (const char* table : kVersionedTables) {
        Statement by(db.connection(),
                     ("SELECT count(*), sum(written_by = ?) FROM " + std::string(table)).c_str());
        by.bind(1, std::string(kDemoAuthor));
        ASSERT_TRUE(by.step());
        EXPECT_EQ(by.getInt(1), by.getInt(0)) << table;
    }
}

TEST(DemoDatabase, ScopedWriteTimeRestoresTheClockAndRefusesAMalformedStamp) {
    EXPECT_THROW(ScopedWriteTime("yesterday"), flutter::InputError);
    {
        const ScopedWriteTime at("2026-01-01T00:00:00.000Z");
        EXPECT_EQ(writeTime(), "2026-01-01T00:00:00.000Z");
        {
            const ScopedWriteTime inner("2025-06-01T12:00:00.000Z");
            EXPECT_EQ(writeTime(), "2025-06-01T12:00:00.000Z");
        }
        EXPECT_EQ(writeTime(), "2026-01-01T00:00:00.000Z");
    }
    EXPECT_NE(writeTime(), "2026-01-01T00:00:00.000Z");  // the clock again
}
