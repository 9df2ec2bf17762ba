// `analyze` commands read specimens from --db, or from the demo database when --db is absent.
#include "CliRunner.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

using clitest::runCli;

namespace {}  // namespace

TEST(SpecimenLookupCli, DemoDatabaseByDefaultAndExplicitDbGiveTheSameModes) {
    const char* demo = FLUTTERLAB_TEST_DEMO_DB;  // what CliRunner passes as FLUTTERLAB_DEMO_DB
    auto a = runCli({"analyze", "modes", "--specimen", "P-0290", "--json"});
    auto b = runCli({"analyze", "modes", "--specimen", "P-0290", "--db", demo, "--json"});
    ASSERT_EQ(a.code, 0) << a.err;
    ASSERT_EQ(b.code, 0) << b.err;
    EXPECT_EQ(clitest::jsonObject(a)["frequencies_hz"], clitest::jsonObject(b)["frequencies_hz"]);
}

TEST(SpecimenLookupCli, UnknownSpecimenAndMissingDbAreClearErrors) {
    auto a = runCli({"analyze", "modes", "--specimen", "X-9999", "--json"});
    EXPECT_EQ(a.code, 1);
    EXPECT_NE(a.err.find("X-9999"), std::string::npos) << a.err;
    auto b = runCli(
        {"analyze", "ug", "--specimen", "P-0290", "--db", "/nonexistent/lab.flab", "--json"});
    EXPECT_EQ(b.code, 1);
    EXPECT_NE(b.err.find("/nonexistent/lab.flab"), std::string::npos) << b.err;
}

TEST(SpecimenLookupCli, SpecimenAddedToALabDatabaseIsAnalysable) {
    const std::string dir = "/tmp/flutterlab_lookup_" + std::to_string(getpid());
    ASSERT_EQ(std::system(("rm -rf " + dir + " && mkdir -p " + dir).c_str()), 0);
    const std::string db = dir + "/lab.flab";
    ASSERT_EQ(runCli({"db", "demo", "--db", db}).code, 0);
    ASSERT_EQ(runCli({"db", "export", "--db", db, "--out", dir + "/export"}).code, 0);
    // A copy of P-0290 under a new code, imported as a lab would: through the CSV importer.
    std::ifstream in(dir + "/export/specimens.csv");
    std::string header, line, copy;
    std::getline(in, header);
    while (std::getline(in, line))
        if (line.rfind("P-0290,", 0) == 0) copy = "Q-0290," + line.substr(7);
    ASSERT_FALSE(copy.empty());
    std::ofstream(dir + "/new.csv") << header << "\n" << copy << "\n";
    auto imp = runCli({"import", "specimens", "--db", db, dir + "/new.csv"});
    ASSERT_EQ(imp.code, 0) << imp.err;
    auto a = runCli({"analyze", "modes", "--specimen", "Q-0290", "--db", db, "--json"});
    auto b = runCli({"analyze", "modes", "--specimen", "P-0290", "--db", db, "--json"});
    ASSERT_EQ(a.code, 0) << a.err;
    EXPECT_EQ(clitest::jsonObject(a)["frequencies_hz"], clitest::jsonObject(b)["frequencies_hz"]);
    // Not in the demo database, which was not touched.
    EXPECT_EQ(runCli({"analyze", "modes", "--specimen", "Q-0290", "--json"}).code, 1);
    std::system(("rm -rf " + dir).c_str());
}
