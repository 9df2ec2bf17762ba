// The CLI against a PostgreSQL server database (the throw-away cluster of tests/db/PgCluster.h,
// compiled into this program too): db init, db copy file → server → file with byte-identical
// exports, db check and export of a server database, passwords refused and never printed.
#include "CliRunner.h"
#include "db/Migrations.h"
#include "db/PgCluster.h"

#include <QJsonArray>
#include <QJsonObject>
#include <filesystem>
#include <gtest/gtest.h>
#include <map>

using clitest::runCli;
using clitest::TempDb;

namespace {

std::map<std::string, std::string> folder(const std::string& dir) {
    std::map<std::string, std::string> out;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
        if (e.is_regular_file())
            out[std::filesystem::relative(e.path(), dir).generic_string()] =
                clitest::slurp(e.path().string());
    return out;
}

std::string tempFolder(const std::string& tag) {
    return "/tmp/flutterlab_srvcli_" + std::to_string(getpid()) + "_" + tag;
}

class ServerDbCli : public ::testing::Test {
protected:
    void SetUp() override { REQUIRE_POSTGRES(); }
};

}  // namespace

TEST_F(ServerDbCli, InitCreatesTheSchemaOnceAndRefusesAFile) {
    const std::string t = dbtest::PgCluster::newDatabase("cli_init");
    auto r = runCli({"db", "init", "--db", t, "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    auto o = clitest::jsonObject(r.out);
    EXPECT_TRUE(o["created"].toBool());
    EXPECT_EQ(o["host"].toString().toStdString(), dbtest::PgCluster::socketDir());
    r = runCli({"db", "check", "--db", t, "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(o["schema_version"].toInt(),
              clitest::jsonObject(r.out)["latest_schema_version"].toInt());
    r = runCli({"db", "init", "--db", t, "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_FALSE(clitest::jsonObject(r.out)["created"].toBool());
    // An empty server database is not created by any other command.
    const std::string empty = dbtest::PgCluster::newDatabase("cli_empty");
    r = runCli({"db", "check", "--db", empty});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("flutterlab db init"), std::string::npos) << r.err;
    TempDb f("init_file");
    r = runCli({"db", "init", "--db", f.path});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("must be a PostgreSQL connection string"), std::string::npos) << r.err;
}

TEST_F(ServerDbCli, APasswordOnTheCommandLineIsRefusedAndNeverPrinted) {
    const std::string t = dbtest::PgCluster::newDatabase("cli_pw");
    for (const std::string& db : {t + " password=Hunter2-secret",
                                  "postgresql://postgres:Hunter2-secret@localhost:" +
                                      std::to_string(dbtest::PgCluster::port()) + "/postgres"}) {
        const auto r = runCli({"db", "init", "--db", db});
        EXPECT_EQ(r.code, 1) << db;
        EXPECT_NE(r.err.find("~/.pgpass"), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find("Hunter2"), std::string::npos) << r.err;
        EXPECT_EQ(r.out.find("Hunter2"), std::string::npos) << r.out;
    }
}

TEST_F(ServerDbCli, CopyOfTheDemoToTheServerAndBackExportsByteForByte) {
    const std::string t = dbtest::PgCluster::newDatabase("cli_copy");
    TempDb back("copy_back");
    std::remove(back.path.c_str());
    auto r = runCli({"db", "copy", "--from", FLUTTERLAB_TEST_DEMO_DB, "--to", t, "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_GT(clitest::jsonObject(r.out)["rows"].toInt(), 100);
    r = runCli({"db", "copy", "--from", t, "--to", back.path});
    ASSERT_EQ(r.code, 0) << r.err;
    r = runCli({"db", "check", "--db", t, "--json"});
    ASSERT_EQ(r.code, 0) << r.err << r.out;
    EXPECT_TRUE(clitest::jsonObject(r.out)["ok"].toBool()) << r.out;
    const std::string a = tempFolder("a"), s = tempFolder("s"), b = tempFolder("b");
    ASSERT_EQ(runCli({"db", "export", "--db", FLUTTERLAB_TEST_DEMO_DB, "--out", a}).code, 0);
    ASSERT_EQ(runCli({"db", "export", "--db", t, "--out", s}).code, 0);
    ASSERT_EQ(runCli({"db", "export", "--db", back.path, "--out", b}).code, 0);
    const auto fa = folder(a);
    ASSERT_GT(fa.size(), 5u);
    EXPECT_TRUE(fa == folder(s)) << "the server's export differs from the file's";
    EXPECT_TRUE(fa == folder(b)) << "the copy of the copy exports differently";
    for (const auto& d : {a, s, b}) std::filesystem::remove_all(d);
    // A second copy into the same server database is refused (it holds records now).
    r = runCli({"db", "copy", "--from", FLUTTERLAB_TEST_DEMO_DB, "--to", t});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("must be a new database without records"), std::string::npos) << r.err;
}

// A report from a server database names it (host, database, schema; no password) and, where a
// file's SHA-256 stood, the SHA-256 of its records' canonical export: the same for two server
// databases holding the same records.
TEST_F(ServerDbCli, ReportNamesTheServerDatabaseAndHashesItsRecords) {
    const std::string t1 = dbtest::PgCluster::newDatabase("cli_report1");
    const std::string t2 = dbtest::PgCluster::newDatabase("cli_report2");
    ASSERT_EQ(runCli({"db", "copy", "--from", FLUTTERLAB_TEST_DEMO_DB, "--to", t1}).code, 0);
    ASSERT_EQ(runCli({"db", "copy", "--from", t1, "--to", t2}).code, 0);
    const std::string out1 = tempFolder("report1"), out2 = tempFolder("report2");
    const std::string series = "SIMULATED W-0290 turbulence root angle 2 deg";
    auto r1 = runCli({"report", "--db", t1, "--series", series, "--format", "html", "--out",
                      out1 + ".html", "--date", "2026-12-18", "--json"});
    ASSERT_EQ(r1.code, 0) << r1.err;
    auto r2 = runCli({"report", "--db", t2, "--series", series, "--format", "html", "--out",
                      out2 + ".html", "--date", "2026-12-18", "--json"});
    ASSERT_EQ(r2.code, 0) << r2.err;
    const auto o1 = clitest::jsonObject(r1.out), o2 = clitest::jsonObject(r2.out);
    const std::string h1 = o1["records_sha256"].toString().toStdString();
    EXPECT_EQ(h1.size(), 64u) << r1.out;
    EXPECT_EQ(h1, o2["records_sha256"].toString().toStdString());
    EXPECT_TRUE(o1["database_sha256"].isUndefined());
    std::string text;
    for (const auto& f : o1["files"].toArray()) text += clitest::slurp(f.toString().toStdString());
    ASSERT_FALSE(text.empty()) << r1.out;
    EXPECT_NE(text.find("Records SHA-256"), std::string::npos);
    EXPECT_NE(text.find(h1), std::string::npos);
    EXPECT_NE(text.find("PostgreSQL database"), std::string::npos);
    EXPECT_NE(text.find("schema " + std::to_string(flutter::db::kLatestSchemaVersion)),
              std::string::npos);
    EXPECT_EQ(text.find("password"), std::string::npos);
    for (const auto& o : {o1, o2})
        for (const auto& f : o["files"].toArray()) std::remove(f.toString().toUtf8().constData());
}
