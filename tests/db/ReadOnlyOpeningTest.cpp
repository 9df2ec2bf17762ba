// Read-only, immutable and concurrent opening (docs/database.md, "Opening, refusals,
// migrations"). The read-only cases are checked by what a write would have changed: the
// database file's bytes and mtime, and the sidecar files in its folder. A read-only folder
// stops nobody running as root, so the folder cases run in a child process that has dropped to
// an unprivileged user (uid 65534) when the tests run as root.
#include "Fixtures.h"
#include "TestDb.h"
#include "db/Database.h"
#include "db/Migrations.h"

#include <gtest/gtest.h>

#include <dirent.h>
#include <functional>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace flutter::db;

namespace {

struct FileState {
    std::string bytes;
    long long mtimeNs = 0;
    bool operator==(const FileState& o) const { return bytes == o.bytes && mtimeNs == o.mtimeNs; }
};

FileState stateOf(const std::string& path) {
    struct stat st {};
    ::stat(path.c_str(), &st);
    return {dbtest::slurp(path), st.st_mtim.tv_sec * 1000000000LL + st.st_mtim.tv_nsec};
}

bool exists(const std::string& path) { return ::access(path.c_str(), F_OK) == 0; }

// A folder of its own holding one database file with the bundled records (closed: no -wal).
struct Folder {
    std::string dir, db;
    explicit Folder(const std::string& tag)
        : dir(dbtest::tempPath(tag) + ".d"), db(dir + "/lab.flab") {
        clean();
        ::mkdir(dir.c_str(), 0755);
    }
    ~Folder() { clean(); }
    void clean() const {
        ::chmod(dir.c_str(), 0755);
        for (const char* ext : {"", "-wal", "-shm", "-journal"}) std::remove((db + ext).c_str());
        ::rmdir(dir.c_str());
    }
    void fill() const {
        Database d(db);
        dbtest::fillBundled(d.connection());
    }
    void makeReadOnly() const {
        ::chmod(db.c_str(), 0444);
        ::chmod(dir.c_str(), 0555);
    }
};

std::int64_t specimens(Database& d) {
    Statement st(d.connection(), "SELECT count(*) FROM specimens");
    st.step();
    return st.getInt(0);
}

// Runs f where a read-only folder stops writes: in this process when it is not root, else in
// a child that drops to uid/gid 65534. Returns f's result (0 = pass), or -1 when it cannot.
int unprivileged(const std::function<int()>& f) {
    if (::geteuid() != 0) return f();
    const pid_t p = ::fork();
    if (p == 0) {
        if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(100);
        int rc = 99;
        try {
            rc = f();
        } catch (const std::exception& e) {
            std::fprintf(stderr, "unprivileged check threw: %s\n", e.what());
        }
        ::_exit(rc);
    }
    int status = 0;
    ::waitpid(p, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) == 100) return -1;
    return WEXITSTATUS(status);
}

}  // namespace

TEST(ReadOnlyOpening, ReadsWithoutWritingTheFileAndNeverMigrates) {
    Folder f("ro");
    f.fill();
    const FileState before = stateOf(f.db);
    OpenOptions o;
    o.readOnly = true;
    {
        Database d(f.db, o);
        EXPECT_TRUE(d.readOnly());
        EXPECT_EQ(specimens(d), 10);
        EXPECT_EQ(d.migratedFrom(), kLatestSchemaVersion);
        // The connection refuses writes itself (SQLITE_OPEN_READONLY), not only by convention.
        EXPECT_THROW(d.connection().exec("DELETE FROM specimens"), DbError);
    }
    EXPECT_TRUE(stateOf(f.db) == before);
    // An older schema is refused, naming the command that migrates it, and stays as it was.
    {
        Connection c(f.db);
        c.setUserVersion(2);
    }
    const FileState v2 = stateOf(f.db);
    try {
        Database d(f.db, o);
        ADD_FAILURE() << "a version-2 file opened read-only";
    } catch (const DbError& e) {
        EXPECT_NE(std::string(e.what()).find("schema version 2 (latest " +
                                             std::to_string(kLatestSchemaVersion) +
                                             ") and is opened read-only here, which never "
                                             "migrates; run `flutterlab db migrate --db " +
                                             f.db + "`"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(stateOf(f.db) == v2);
    // A read-only open never creates a file.
    EXPECT_THROW(Database(f.dir + "/absent.flab", o), DbError);
    EXPECT_FALSE(exists(f.dir + "/absent.flab"));
}

TEST(ReadOnlyOpening, SeesTheCommittedPagesALiveWriterHoldsInItsWalFile) {
    Folder f("wal");
    f.fill();
    Database writer(f.db);
    writer.connection().exec("PRAGMA wal_autocheckpoint=0");
    writer.connection().exec("DELETE FROM specimens WHERE code = 'P-0290'");
    struct stat st {};
    ASSERT_EQ(::stat((f.db + "-wal").c_str(), &st), 0);
    ASSERT_GT(st.st_size, 0);  // the delete is in the -wal file only
    EXPECT_EQ(readOnlyAccess(f.db), Access::ReadOnly);
    OpenOptions o;
    o.readOnly = true;
    Database reader(f.db, o);
    EXPECT_EQ(specimens(reader), 9);
}

TEST(ReadOnlyOpening, AReadOnlyFolderIsOpenedImmutableAndGetsNoSidecarFiles) {
    Folder f("immutable");
    f.fill();
    f.makeReadOnly();
    const FileState before = stateOf(f.db);
    // Forced immutable (any user): reads the closed file as it is and creates nothing.
    {
        Connection c(f.db, Access::Immutable);
        Statement st(c, "SELECT count(*) FROM specimens");
        ASSERT_TRUE(st.step());
        EXPECT_EQ(st.getInt(0), 10);
    }
    EXPECT_FALSE(exists(f.db + "-wal"));
    EXPECT_FALSE(exists(f.db + "-shm"));
    // The choice and the whole check, where the folder really is read-only.
    const int rc = unprivileged([&] {
        if (readOnlyAccess(f.db) != Access::Immutable) return 1;
        OpenOptions o;
        o.readOnly = true;
        Database d(f.db, o);
        if (specimens(d) != 10) return 2;
        if (checkDatabase(f.db).integrity != "ok") return 3;
        return 0;
    });
    EXPECT_TRUE(stateOf(f.db) == before);
    EXPECT_FALSE(exists(f.db + "-wal"));
    EXPECT_FALSE(exists(f.db + "-shm"));
    if (rc == -1)
        GTEST_SKIP() << "running as root and cannot drop to uid 65534: a read-only "
                        "folder does not stop root's writes, so the automatic choice "
                        "of immutable opening is not checked";
    EXPECT_EQ(rc, 0) << "1: not immutable, 2: wrong count, 3: check failed, 99: threw";
}

TEST(ReadOnlyOpening, PagesOnlyInAWalFileOfAReadOnlyFolderAreNamedNotCalledCorrupt) {
    Folder live("live"), copy("walcopy");
    live.fill();
    Database writer(live.db);
    writer.connection().exec("PRAGMA wal_autocheckpoint=0");
    writer.connection().exec("DELETE FROM specimens WHERE code = 'P-0290'");
    // The file and its -wal as a crash (or a copy taken while a writer held pages) leaves them.
    dbtest::spit(copy.db, dbtest::slurp(live.db));
    dbtest::spit(copy.db + "-wal", dbtest::slurp(live.db + "-wal"));
    ASSERT_GT(dbtest::slurp(copy.db + "-wal").size(), 0u);
    copy.makeReadOnly();
    const FileState before = stateOf(copy.db);
    const int rc = unprivileged([&] {
        if (readOnlyAccess(copy.db) != Access::ReadOnly) return 1;  // never immutable: stale
        OpenOptions o;
        o.readOnly = true;
        try {
            Database d(copy.db, o);
            return specimens(d) == 9 ? 0 : 2;  // an SQLite that reads the pages without -shm
        } catch (const DbError& e) {
            const std::string m = e.what();
            return m.find("-wal' holds pages not yet written into") != std::string::npos &&
                           m.find("open the database once where its folder is writable") !=
                               std::string::npos
                       ? 0
                       : 3;
        }
    });
    EXPECT_TRUE(stateOf(copy.db) == before);
    if (rc == -1) GTEST_SKIP() << "running as root and cannot drop to uid 65534";
    EXPECT_EQ(rc, 0) << "1: chose immutable, 2: wrong count, 3: another message";
}

// Opening for writing where this user may not write says so, naming the file or the folder
// (it used to say "corrupt or not a database"); nothing is written.
TEST(ReadOnlyOpening, WritingWhereTheUserMayNotIsRefusedNamingTheFileOrTheFolder) {
    Folder f("nowrite");
    f.fill();
    ::chmod(f.db.c_str(), 0444);  // the file read-only, the folder writable
    const FileState before = stateOf(f.db);
    const auto refusal = [&](const char* expected) {
        return unprivileged([&] {
            try {
                Database d(f.db);
                return 1;
            } catch (const DbError& e) {
                const std::string w = e.what();
                if (w.find("cannot be written here") == std::string::npos) return 2;
                if (w.find(expected) == std::string::npos) return 3;
                if (w.find("corrupt") != std::string::npos) return 4;
                return 0;
            }
        });
    };
    int rc = refusal("the file is read-only");
    if (rc == -1) GTEST_SKIP() << "running as root and cannot drop to uid 65534";
    EXPECT_EQ(rc, 0) << "1: opened, 2: not the refusal, 3: not naming the file, 4: 'corrupt'";
    ::chmod(f.db.c_str(), 0666);  // the file writable by anyone, its folder read-only
    ::chmod(f.dir.c_str(), 0555);
    rc = refusal("its folder");
    EXPECT_EQ(rc, 0) << "1: opened, 2: not the refusal, 3: not naming the folder, 4: 'corrupt'";
    EXPECT_TRUE(stateOf(f.db) == before);
    EXPECT_FALSE(exists(f.db + "-wal"));
}

TEST(ConcurrentCreation, ThirtyProcessesCreatingOneFileAllSucceed) {
    dbtest::TempFile f("create");
    constexpr int kProcesses = 30;
    int gate[2];
    ASSERT_EQ(::pipe(gate), 0);
    std::vector<pid_t> kids;
    for (int i = 0; i < kProcesses; ++i) {
        const pid_t p = ::fork();
        if (p == 0) {
            ::close(gate[1]);
            char ch;
            (void)!::read(gate[0], &ch, 1);  // all start when the parent closes the gate
            try {
                Database d(f.path);
                Statement st(d.connection(), "PRAGMA application_id");
                st.step();
                ::_exit(st.getInt(0) == kApplicationId && d.schemaVersion() == kLatestSchemaVersion
                            ? 0
                            : 2);
            } catch (const std::exception& e) {
                std::fprintf(stderr, "creator %d: %s\n", i, e.what());
                ::_exit(1);
            }
        }
        kids.push_back(p);
    }
    ::close(gate[0]);
    ::close(gate[1]);
    int failed = 0;
    for (pid_t p : kids) {
        int status = 0;
        ::waitpid(p, &status, 0);
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) ++failed;
    }
    EXPECT_EQ(failed, 0) << "of " << kProcesses << " processes";
    EXPECT_EQ(inspectDatabaseFile(f.path), kLatestSchemaVersion);
    // No temporary file is left beside it.
    const std::string dir = dbtest::tempDir();
    const std::string prefix = f.path.substr(dir.size() + 1) + ".creating-";
    DIR* d = ::opendir(dir.c_str());
    ASSERT_NE(d, nullptr);
    int leftovers = 0;
    while (const dirent* e = ::readdir(d))
        if (std::string(e->d_name).rfind(prefix, 0) == 0) ++leftovers;
    ::closedir(d);
    EXPECT_EQ(leftovers, 0);
}
