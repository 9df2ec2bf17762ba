// `flutterlab db check` lists every stored record that breaks a rule of today (written by an
// older program), with the rule; the record stays readable and exportable. `import specimens`
// refuses a bad layup at entry, naming the column (docs/database.md, "Validation").
#include "CliRunner.h"

#include <QJsonArray>
#include <QJsonObject>
#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

using clitest::runCli;
using clitest::TempDb;

namespace {
const std::string kRes = std::string(FLUTTERLAB_SOURCE_DIR) + "/resources/";

void importBundled(const TempDb& d) {
    ASSERT_EQ(runCli({"import", "materials", "--db", d.path, kRes + "materials.csv"}).code, 0);
    ASSERT_EQ(runCli({"import", "specimens", "--db", d.path, kRes + "specimens.csv"}).code, 0);
}
}  // namespace

TEST(DbCheckRecordsCli, ListsAStoredRecordThatBreaksARuleWhichStaysExportable) {
    TempDb d("legacy");
    importBundled(d);
    auto r = runCli({"db", "check", "--db", d.path, "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(clitest::jsonObject(r.out)["invalid_records"].toArray().isEmpty());
    // What an older program let through (the GUI editor saved '[0_2/90').
    const std::string sql = "UPDATE specimens SET layup = '[0_2/90' WHERE code = 'P-0290'";
    ASSERT_EQ(
        std::system(
            ("sqlite3 " + clitest::shellQuote(d.path) + " " + clitest::shellQuote(sql)).c_str()),
        0);
    r = runCli({"db", "check", "--db", d.path, "--json"});
    EXPECT_EQ(r.code, 1);
    const auto o = clitest::jsonObject(r.out);
    EXPECT_FALSE(o["ok"].toBool());
    const auto bad = o["invalid_records"].toArray();
    ASSERT_EQ(bad.size(), 1);
    EXPECT_EQ(bad[0].toObject()["record"].toString(), "specimen P-0290");
    EXPECT_EQ(bad[0].toObject()["rule"].toString(),
              "specimen P-0290 layup = [0_2/90: column 8: missing ']'");
    r = runCli({"db", "check", "--db", d.path});
    EXPECT_NE(r.out.find("specimen P-0290: specimen P-0290 layup = [0_2/90: column 8"),
              std::string::npos)
        << r.out;
    const std::string dir = "/tmp/flutterlab_legacyexp_" + std::to_string(getpid());
    r = runCli({"db", "export", "--db", d.path, "--out", dir});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(clitest::slurp(dir + "/specimens.csv").find("[0_2/90,"), std::string::npos);
    std::system(("rm -rf " + clitest::shellQuote(dir)).c_str());
}

TEST(DbCheckRecordsCli, ImportSpecimensRefusesABadLayupAndWritesNothing) {
    TempDb d("layup");
    importBundled(d);
    const std::string file = d.path + ".specimens.csv";
    {
        std::ofstream f(file);
        f << "code,layup,kind,free_length_mm,chord_mm,plies\n"
          << "N-1,[0_2/90]s,plate,305,76,6\n"
          << "N-2,[90.5/0]s,plate,305,76,4\n";
    }
    auto r = runCli({"import", "specimens", "--db", d.path, file});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("specimen N-2 layup = [90.5/0]s: column 2: ply angle 90.5 lies outside "
                         "[-90, 90] degrees"),
              std::string::npos)
        << r.err;
    r = runCli({"db", "check", "--db", d.path, "--json"});
    EXPECT_EQ(clitest::jsonObject(r.out)["tables"].toObject()["specimens"].toInt(), 10);
    std::remove(file.c_str());
}
