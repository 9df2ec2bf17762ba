// `flutterlab db export` (docs/cli/db.md): codes that the old file naming folded into one
// file ("A_B", "A B", "A:B" all gave specimen_A_B.json) each get their own document, which
// `import specimen` reads back to the same bytes; an export never merges into a folder holding
// files.
#include "CliRunner.h"

#include <QJsonArray>
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <unistd.h>

using clitest::runCli;
using clitest::TempDb;

namespace {
void sh(const std::string& cmd) {
    if (std::system(cmd.c_str()) != 0) ADD_FAILURE() << cmd;
}
}  // namespace

TEST(ExportCli, CodesTheOldNamesFoldedTogetherEachKeepTheirDocument) {
    TempDb a("exp_a"), b("exp_b");
    const std::string root = "/tmp/flutterlab_cliexport_" + std::to_string(::getpid());
    sh("rm -rf " + clitest::shellQuote(root) + " && mkdir -p " + clitest::shellQuote(root));
    // Materials and one specimen row from the test demo database, the row copied under three
    // codes.
    ASSERT_EQ(
        runCli({"db", "export", "--db", FLUTTERLAB_TEST_DEMO_DB, "--out", root + "/demo"}).code, 0);
    std::ifstream in(root + "/demo/specimens.csv");
    std::string header, line, row;
    std::getline(in, header);
    while (std::getline(in, line))
        if (line.rfind("P-0290,", 0) == 0) row = line.substr(6);
    ASSERT_FALSE(row.empty());
    const std::string csv = root + "/specimens.csv";
    std::ofstream(csv) << header << "\n"
                       << "A_B" << row << "\n"
                       << "A B" << row << "\n"
                       << "A:B" << row << "\n";
    ASSERT_EQ(runCli({"import", "materials", "--db", a.path, root + "/demo/materials.csv"}).code,
              0);
    auto r = runCli({"import", "specimens", "--db", a.path, csv});
    ASSERT_EQ(r.code, 0) << r.err;

    const std::string out = root + "/export";
    r = runCli({"db", "export", "--db", a.path, "--out", out, "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto files = clitest::jsonObject(r.out)["files"].toArray();
    EXPECT_EQ(files.size(), 7 + 3);  // the seven entity CSVs, the three documents
    for (const char* name : {"specimen_A%5FB.json", "specimen_A%20B.json", "specimen_A%3AB.json"})
        EXPECT_NE(clitest::slurp(out + "/" + name).find("\"code\""), std::string::npos) << name;

    // Each document imports into a fresh database and exports to the same bytes.
    ASSERT_EQ(runCli({"import", "materials", "--db", b.path, out + "/materials.csv"}).code, 0);
    for (const char* name : {"specimen_A%20B.json", "specimen_A%3AB.json", "specimen_A%5FB.json"}) {
        r = runCli({"import", "specimen", "--db", b.path, out + "/" + name});
        EXPECT_EQ(r.code, 0) << name << ": " << r.err;
    }
    r = runCli({"db", "export", "--db", b.path, "--out", root + "/again"});
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* name :
         {"specimens.csv", "specimen_A%5FB.json", "specimen_A%20B.json", "specimen_A%3AB.json"})
        EXPECT_EQ(clitest::slurp(root + "/again/" + name), clitest::slurp(out + "/" + name))
            << name;

    // A second export into the same folder is refused whole (exit 1); the folder is unchanged.
    const std::string before = clitest::slurp(out + "/specimens.csv");
    r = runCli({"db", "export", "--db", b.path, "--out", out});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("exists and is not empty"), std::string::npos) << r.err;
    EXPECT_EQ(clitest::slurp(out + "/specimens.csv"), before);
    sh("rm -rf " + clitest::shellQuote(root));
}
