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

namespace {
// The subcommand lines of the import group: in `flutterlab --help` those indented under
// "  import", in `flutterlab import --help` those after "Subcommands:".
std::vector<std::string> importLines(const std::string& help, bool topLevel) {
    std::istringstream lines(help);
    std::string line;
    std::vector<std::string> out;
    bool in = false;
    while (std::getline(lines, line)) {
        if (topLevel) {
            const bool group = line.size() > 2 && line.rfind("  ", 0) == 0 && line[2] != ' ';
            if (group) in = line.rfind("  import ", 0) == 0;
            if (in && !group && line.rfind("      ", 0) == 0) out.push_back(line);
        } else {
            if (line == "Subcommands:")
                in = true;
            else if (in && line.empty())
                in = false;
            else if (in)
                out.push_back(line);
        }
    }
    return out;
}
}  // namespace

// The alias table (app/CommandRegistry.cpp, docs/cli.md "Aliases"): --help lists the canonical
// name once, with its alias noted, and never the alias as a command of its own.
TEST(Cli, HelpListsCanonicalNamesAndNotesTheirAliases) {
    for (const bool topLevel : {true, false}) {
        const auto r = topLevel ? runCli({"--help"}) : runCli({"import", "--help"});
        ASSERT_EQ(r.code, 0) << r.err;
        const auto lines = importLines(r.out, topLevel);
        EXPECT_GE(lines.size(), 10u) << r.out;  // materials ... vibration
        int staticLines = 0, runsLines = 0;
        for (const auto& line : lines) {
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

// An alias runs the canonical command: the same options and help, the same usage errors.
TEST(Cli, AliasRunsTheCanonicalCommand) {
    const std::pair<const char*, const char*> aliases[] = {{"static-points", "static"},
                                                           {"run", "runs"}};
    for (const auto& [alias, canonical] : aliases) {
        const auto a = runCli({"import", alias, "--help"});
        const auto c = runCli({"import", canonical, "--help"});
        ASSERT_EQ(a.code, 0) << alias << a.err;
        ASSERT_EQ(c.code, 0) << canonical << c.err;
        EXPECT_NE(a.out.find("--db"), std::string::npos) << a.out;
        EXPECT_EQ(a.out, c.out) << alias;
        // Missing FILE: the canonical command's usage error.
        const auto missing = runCli({"import", alias, "--db", "/tmp/unused.flab"});
        EXPECT_EQ(missing.code, 2) << alias;
        EXPECT_EQ(missing.err, runCli({"import", canonical, "--db", "/tmp/unused.flab"}).err);
    }
}
