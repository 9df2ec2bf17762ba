#include "CliRunner.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using clitest::runCli;

TEST(Cli, HelpListsEverySubcommand) {
    auto r = runCli({"--help"});
    EXPECT_EQ(r.code, 0);
    for (const char* c : {"analyze", "identify", "import", "calibrate", "report", "demo", "db"})
        EXPECT_NE(r.out.find(c), std::string::npos) << c;
}

TEST(Cli, VersionJsonHasStableKeys) {
    auto r = runCli({"--version", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    auto doc = QJsonDocument::fromJson(QByteArray::fromStdString(r.out));
    ASSERT_TRUE(doc.isObject());
    EXPECT_TRUE(doc.object().contains("version"));
    EXPECT_TRUE(doc.object().contains("git_hash"));
    EXPECT_FALSE(doc.object()["git_hash"].toString().isEmpty());
}

TEST(Cli, UnknownCommandIsUsageError) {
    auto r = runCli({"frobnicate"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("frobnicate"), std::string::npos);
}

TEST(Cli, GuiWithoutDisplayRefusesCleanly) {
    auto r = runCli({}, "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("no display"), std::string::npos);
}

// The alias table (app/CommandRegistry.cpp, docs/cli.md "Aliases"): --help lists the canonical
// name once, with its alias noted, and never the alias as a command of its own.
TEST(Cli, HelpListsCanonicalNamesAndNotesTheirAliases) {
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"--help"}, std::vector<std::string>{"import", "--help"}}) {
        const auto r = runCli(args);
        ASSERT_EQ(r.code, 0) << r.err;
        std::istringstream lines(r.out);
        std::string line;
        int staticLines = 0, runsLines = 0;
        while (std::getline(lines, line)) {
            std::istringstream words(line);
            std::string first;
            words >> first;
            EXPECT_NE(first, "static-points") << line;
            EXPECT_NE(first, "run") << line;
            if (first == "static") {
                ++staticLines;
                EXPECT_NE(line.find("(alias: static-points)"), std::string::npos) << line;
            }
            if (first == "runs") {
                ++runsLines;
                EXPECT_NE(line.find("(alias: run)"), std::string::npos) << line;
            }
        }
        EXPECT_EQ(staticLines, 1) << r.out;
        EXPECT_EQ(runsLines, 1) << r.out;
    }
}

// An alias runs the canonical command: the same options, the same help under the canonical name.
TEST(Cli, AliasRunsTheCanonicalCommand) {
    const std::pair<const char*, const char*> aliases[] = {{"static-points", "static"},
                                                           {"run", "runs"}};
    for (const auto& [alias, canonical] : aliases) {
        const auto a = runCli({"import", alias, "--help"});
        const auto c = runCli({"import", canonical, "--help"});
        ASSERT_EQ(a.code, 0) << alias << a.err;
        ASSERT_EQ(c.code, 0) << canonical << c.err;
        EXPECT_EQ(a.out, c.out) << alias;
        EXPECT_NE(a.out.find(std::string("flutterlab import ") + canonical + " "),
                  std::string::npos)
            << a.out;
        // Missing FILE: the canonical command's usage error.
        EXPECT_EQ(runCli({"import", alias, "--db", "/tmp/unused.flab"}).code, 2) << alias;
    }
}
