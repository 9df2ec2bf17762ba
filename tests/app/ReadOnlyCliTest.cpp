// The commands that only read (analyze, report, db check, db export) on a database whose file
// and folder are read-only (docs/database.md, "Opening, refusals, migrations"), and on one that
// needs a migration. Proof that nothing was written: the file's bytes and mtime, and no -wal or
// -shm file beside it. A read-only folder does not stop root, so as root the commands run as
// uid/gid 65534 through setpriv(1); without setpriv the folder part is skipped.
#include "CliRunner.h"

#include <QJsonArray>
#include <QJsonObject>
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

using clitest::runCli;

namespace {

struct FileState {
    std::string bytes;
    long long mtimeNs = 0;
};
FileState stateOf(const std::string& path) {
    struct stat st {};
    ::stat(path.c_str(), &st);
    return {clitest::slurp(path), st.st_mtim.tv_sec * 1000000000LL + st.st_mtim.tv_nsec};
}
bool exists(const std::string& p) { return ::access(p.c_str(), F_OK) == 0; }
void sh(const std::string& cmd) {
    if (std::system(cmd.c_str()) != 0) ADD_FAILURE() << cmd;
}

// A copy of the test demo database in a folder of its own, and a writable output folder.
struct ReadOnlyCopy {
    std::string root = "/tmp/flutterlab_cliro_" + std::to_string(::getpid());
    std::string dir = root + "/ro", db = dir + "/lab.flab", out = root + "/out";
    ReadOnlyCopy() {
        sh("chmod -R u+w " + clitest::shellQuote(root) + " 2>/dev/null; rm -rf " +
           clitest::shellQuote(root));
        sh("mkdir -p " + clitest::shellQuote(dir) + " " + clitest::shellQuote(out));
        sh("cp " + clitest::shellQuote(FLUTTERLAB_TEST_DEMO_DB) + " " + clitest::shellQuote(db));
        sh("chmod 777 " + clitest::shellQuote(out));
    }
    ~ReadOnlyCopy() {
        sh("chmod -R u+w " + clitest::shellQuote(root) + "; rm -rf " + clitest::shellQuote(root));
    }
    void makeReadOnly() const { sh("chmod 444 " + db + " && chmod 555 " + dir); }
};

// The prefix under which a read-only folder stops writes: none for a normal user, setpriv to
// uid 65534 for root; empty optional when root cannot drop privileges.
std::optional<std::string> unprivilegedPrefix() {
    if (::geteuid() != 0) return std::string();
    if (std::system("setpriv --reuid=65534 --regid=65534 --clear-groups true 2>/dev/null") != 0)
        return std::nullopt;
    return std::string("setpriv --reuid=65534 --regid=65534 --clear-groups");
}

// Patches PRAGMA user_version (offset 60 of the SQLite header, big-endian) as an older program
// would have left it, without SQLite (the CLI tests do not link it).
void setUserVersion(const std::string& path, unsigned char v) {
    std::string bytes = clitest::slurp(path);
    ASSERT_GT(bytes.size(), 100u);
    bytes[60] = bytes[61] = bytes[62] = 0;
    bytes[63] = static_cast<char>(v);
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

}  // namespace

TEST(ReadOnlyCli, ReadingCommandsWorkInAReadOnlyFolderAndWriteNothing) {
    const auto prefix = unprivilegedPrefix();
    if (!prefix) GTEST_SKIP() << "root without setpriv: a read-only folder would not stop writes";
    ReadOnlyCopy c;
    c.makeReadOnly();
    const FileState before = stateOf(c.db);
    auto r = runCli({"analyze", "modes", "--db", c.db, "--specimen", "P-0290", "--json"}, *prefix);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_FALSE(clitest::jsonObject(r.out)["frequencies_hz"].toArray().isEmpty()) << r.out;
    r = runCli({"db", "check", "--db", c.db, "--json"}, *prefix);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(clitest::jsonObject(r.out)["integrity"].toString(), "ok");
    r = runCli({"db", "export", "--db", c.db, "--out", c.out + "/export", "--json"}, *prefix);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(clitest::slurp(c.out + "/export/specimens.csv").rfind("code,layup,", 0), 0u);
    r = runCli({"report", "--db", c.db, "--specimen", "W-0290", "--format", "html", "--out",
                c.out + "/report.html", "--date", "2026-01-01"},
               *prefix);
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(clitest::slurp(c.out + "/report.html").find("W-0290"), std::string::npos);
    const FileState after = stateOf(c.db);
    EXPECT_TRUE(after.bytes == before.bytes);
    EXPECT_EQ(after.mtimeNs, before.mtimeNs);
    EXPECT_FALSE(exists(c.db + "-wal"));
    EXPECT_FALSE(exists(c.db + "-shm"));
}

TEST(ReadOnlyCli, ADatabaseThatNeedsAMigrationIsReportedWithTheCommandNotMigrated) {
    ReadOnlyCopy c;
    setUserVersion(c.db, 2);
    const FileState before = stateOf(c.db);
    // The latest schema as the program itself reports it (db check on the old file).
    const std::string latest = std::to_string(clitest::jsonObject(runCli(
        {"db", "check", "--db", c.db, "--json"}))["latest_schema_version"]
                                                  .toInt());
    ASSERT_NE(latest, "0");
    const std::string expected = "flutterlab: '" + c.db + "' has schema version 2 (latest " +
                                 latest +
                                 ") and is opened read-only here, "
                                 "which never migrates; run `flutterlab db migrate --db " +
                                 c.db + "`\n";
    for (const auto& args : std::vector<std::vector<std::string>>{
             {"analyze", "modes", "--db", c.db, "--specimen", "P-0290"},
             {"report", "--db", c.db, "--specimen", "W-0290", "--format", "csv", "--out",
              c.out + "/r.csv"},
             {"db", "export", "--db", c.db, "--out", c.out + "/export"}}) {
        const auto r = runCli(args);
        EXPECT_EQ(r.code, 1) << args[0] << " " << args[1];
        // The message is the last line (report may print Qt's note on XDG_RUNTIME_DIR first).
        const std::string last =
            r.err.substr(r.err.size() - std::min(r.err.size(), expected.size()));
        EXPECT_EQ(last, expected) << args[0] << " " << args[1] << "\n" << r.err;
    }
    // db check reports the older schema with the command, and never migrates either.
    const auto r = runCli({"db", "check", "--db", c.db});
    EXPECT_NE(r.out.find("schema version 2 (latest " + latest + ")"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("run `flutterlab db migrate --db FILE` to upgrade"), std::string::npos);
    EXPECT_TRUE(stateOf(c.db).bytes == before.bytes);
    EXPECT_FALSE(exists(c.out + "/export"));
}
