// The --date of `flutterlab demo` and `flutterlab report` (docs/cli/report.md): a day the
// calendar has, by the lab records' rule for dates (lab::isoTimeToSeconds: the month's length,
// leap years by the Gregorian rule); refused before anything is written.
#include "CliRunner.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using clitest::runCli;

namespace {

// February 2026 has 28 days: the 29th and 30th are refused naming the month's length, and the
// demo's output folder is never made.
TEST(ReportDateCli, DemoRefusesADayTheMonthDoesNotHave) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    for (const char* day : {"2026-02-29", "2026-02-30"}) {
        const std::string out = dir.filePath(QString("demo-") + day).toStdString();
        const auto r = runCli({"demo", "--out", out, "--date", day});
        EXPECT_EQ(r.code, 2) << r.err;
        EXPECT_NE(r.err.find(std::string("--date = ") + day), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("2026-02 has 28 days"), std::string::npos) << r.err;
        EXPECT_FALSE(QFileInfo::exists(QString::fromStdString(out))) << out;
    }
    // April has 30 days; a date that is not YYYY-MM-DD keeps its own message.
    auto r = runCli({"demo", "--out", dir.filePath("x").toStdString(), "--date", "2026-04-31"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("2026-04 has 30 days"), std::string::npos) << r.err;
    r = runCli({"demo", "--out", dir.filePath("x").toStdString(), "--date", "18/12/2026"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--date must be YYYY-MM-DD, not '18/12/2026'"), std::string::npos)
        << r.err;
    r = runCli({"demo", "--out", dir.filePath("x").toStdString(), "--date", "2026-13-01"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--date must be YYYY-MM-DD, not '2026-13-01'"), std::string::npos)
        << r.err;
    EXPECT_FALSE(QFileInfo::exists(dir.filePath("x")));
}

// The report refuses 2026-02-29 (no file written) and takes 2024-02-29 (2024 is a leap year),
// the date it shows being the one given.
TEST(ReportDateCli, ReportTakesOnlyDaysOfTheCalendar) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const std::string db = dir.filePath("demo.flab").toStdString();
    ASSERT_TRUE(QFile::copy(FLUTTERLAB_TEST_DEMO_DB, QString::fromStdString(db)));
    const std::string refused = dir.filePath("refused.csv").toStdString();
    auto r = runCli({"report", "--db", db, "--specimen", "W-0290", "--format", "csv", "--out",
                     refused, "--date", "2026-02-29", "--json"});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("--date = 2026-02-29: is not a day of the calendar: 2026-02 has 28 days"),
              std::string::npos)
        << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_TRUE(QDir(dir.path()).entryList({"refused*"}, QDir::Files).isEmpty());

    const std::string leap = dir.filePath("leap.csv").toStdString();
    r = runCli({"report", "--db", db, "--specimen", "W-0290", "--format", "csv", "--out", leap,
                "--date", "2024-02-29", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto o = clitest::jsonObject(r);
    EXPECT_EQ(o["date"].toString(), "2024-02-29");
    EXPECT_FALSE(o["files"].toArray().isEmpty());
}

}  // namespace
