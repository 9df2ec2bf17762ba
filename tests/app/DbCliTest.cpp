#include "CliRunner.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cstdio>
#include <gtest/gtest.h>

using clitest::runCli;
using clitest::TempDb;

namespace {
const std::string kRes = std::string(FLUTTERLAB_SOURCE_DIR) + "/resources/";
}  // namespace

TEST(DbCli, ImportCheckExportAndReimport) {
    TempDb d("a"), e("b");
    auto r = runCli({"import", "materials", "--db", d.path, kRes + "materials.csv", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(clitest::jsonObject(r.out)["records"].toInt(), 2);
    r = runCli({"import", "specimens", "--db", d.path, kRes + "specimens.csv"});
    ASSERT_EQ(r.code, 0) << r.err;

    r = runCli({"db", "check", "--db", d.path, "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    auto o = clitest::jsonObject(r.out);
    EXPECT_TRUE(o["ok"].toBool());
    EXPECT_EQ(o["schema_version"].toInt(), o["latest_schema_version"].toInt());
    EXPECT_EQ(o["integrity"].toString(), "ok");
    EXPECT_EQ(o["foreign_key_violations"].toInt(), 0);
    EXPECT_EQ(o["tables"].toObject()["specimens"].toInt(), 10);

    const std::string dir = "/tmp/flutterlab_cliexp_" + std::to_string(getpid());
    r = runCli({"db", "export", "--db", d.path, "--out", dir, "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(clitest::jsonObject(r.out)["files"].toArray().size(),
              7 + 10);  // 7 entity CSVs (mode-shapes and k22c-fits too) + 10 specimen JSONs
    // The exports import into a fresh database.
    ASSERT_EQ(runCli({"import", "materials", "--db", e.path, dir + "/materials.csv"}).code, 0);
    ASSERT_EQ(runCli({"import", "specimens", "--db", e.path, dir + "/specimens.csv"}).code, 0);
    r = runCli({"db", "check", "--db", e.path, "--json"});
    EXPECT_EQ(clitest::jsonObject(r.out)["tables"].toObject()["specimens"].toInt(), 10);
    // Importing the same specimens again is refused whole (exit 1, message names the record).
    r = runCli({"import", "specimens", "--db", e.path, dir + "/specimens.csv"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("already exists"), std::string::npos) << r.err;
    std::system(("rm -rf " + clitest::shellQuote(dir)).c_str());
}

TEST(DbCli, RefusalsAndUsageErrors) {
    TempDb d("c");
    auto r = runCli({"db", "check", "--db", kRes + "materials.csv"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("not an SQLite database"), std::string::npos) << r.err;
    r = runCli({"db", "check"});
    EXPECT_EQ(r.code, 2);
    r = runCli({"import", "gauges", "--db", d.path});
    EXPECT_EQ(r.code, 2);
    r = runCli(
        {"import", "specimens", "--db", d.path, kRes + "specimens.csv"});  // materials missing
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("ply material"), std::string::npos) << r.err;
    r = runCli({"db", "migrate", "--db", d.path, "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_FALSE(clitest::jsonObject(r.out)["migrated"].toBool());
}

TEST(DbCli, DemoDatabaseNotesMissingFrames) {
    TempDb d("demo");
    auto r =
        runCli({"db", "demo", "--db", d.path, "--frames-dir", "/nonexistent/frames", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto notes = clitest::jsonObject(r.out)["notes"].toArray();
    bool leftOut = false;
    for (const auto& n : notes) leftOut |= n.toString().contains("left out");
    EXPECT_TRUE(leftOut);
    r = runCli({"db", "check", "--db", d.path, "--json"});
    EXPECT_EQ(clitest::jsonObject(r.out)["tables"].toObject()["specimens"].toInt(), 10);
}
