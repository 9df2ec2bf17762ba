#include "db/Database.h"

#include "db/Migrations.h"
#include "db/PgDialect.h"
#include "db/RecordCheck.h"
#include "db/RunRepository.h"
#include "db/ServerTarget.h"

#include "core/common/Error.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace flutter::db {

namespace {

bool fileExists(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0;
}

std::uint32_t be32(const unsigned char* p) {
    return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
           p[3];
}

std::uint64_t sizeOrZero(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 ? static_cast<std::uint64_t>(st.st_size) : 0;
}

// Reads the 100-byte SQLite header without SQLite (so nothing can touch the file); refuses
// files that are not SQLite and files shorter than the page count their header states.
// Returns the file size. With a hot WAL beside the file the header may state more pages than
// the file holds: a checkpoint cut by a crash writes page 1 before it extends the file, and
// the WAL still holds every page; SQLite recovers that and checks the size itself on opening.
std::uint64_t checkHeader(const std::string& path) {
    std::ifstream f(path, std::ios::binary | std::ios::ate);
    if (!f) throw DbError("cannot read '" + path + "'");
    const auto size = static_cast<std::uint64_t>(f.tellg());
    f.seekg(0);
    unsigned char h[100] = {};
    f.read(reinterpret_cast<char*>(h), sizeof h);
    const auto got = f.gcount();
    if (got == 0) throw DbError("'" + path + "' is an empty file, not a FlutterLab database");
    if (got < 100 || std::memcmp(h, "SQLite format 3", 16) != 0)
        throw DbError(
            "'" + path +
            "' is not an SQLite database (bad or truncated header); not a FlutterLab database");
    const std::uint32_t pageSize = h[16] * 256u + h[17] == 1 ? 65536u : h[16] * 256u + h[17];
    const std::uint32_t pages = be32(h + 28);
    const bool countValid = be32(h + 92) == be32(h + 24);  // "version-valid-for" = change counter
    const bool hotWal = sizeOrZero(path + "-wal") > 32;    // frames beyond the WAL's header
    if (countValid && pages > 0 && size < std::uint64_t(pages) * pageSize && !hotWal)
        throw DbError("'" + path + "' is corrupt (truncated: " + std::to_string(size) +
                      " bytes, header states " + std::to_string(pages) + " pages of " +
                      std::to_string(pageSize) + " bytes)");
    return size;
}

std::string oneText(Connection& c, const char* sql) {
    Statement st(c, sql);
    return st.step() ? st.getText(0) : std::string();
}

// The refusal checks on an existing file, through a connection that has written nothing.
int refuseForeign(Connection& c, std::uint64_t fileSize, std::uint64_t quickCheckLimit) {
    const std::string& p = c.path();
    std::int64_t appId = 0;
    try {
        Statement st(c, "PRAGMA application_id");
        appId = st.step() ? st.getInt(0) : 0;
    } catch (const DbError& e) {
        throw DbError("'" + p + "' is corrupt or not a database: " + e.what());
    }
    if (appId != kApplicationId)
        throw DbError("'" + p +
                      "' is an SQLite database but not a FlutterLab database (application_id " +
                      std::to_string(appId) + ")");
    const int v = c.userVersion();
    if (v > kLatestSchemaVersion)
        throw DbError("'" + p + "' was written by a newer FlutterLab (schema version " +
                      std::to_string(v) + ", this program knows up to " +
                      std::to_string(kLatestSchemaVersion) + "); upgrade FlutterLab to open it");
    std::string quick;
    try {
        // quick_check reads every page: on large files only the schema is read on opening
        // (`flutterlab db check` always runs the full integrity_check).
        quick = fileSize <= quickCheckLimit
                    ? oneText(c, "PRAGMA quick_check(5)")
                    : (oneText(c, "SELECT count(*) FROM sqlite_schema"), std::string("ok"));
    } catch (const DbError& e) {
        throw DbError("'" + p + "' is corrupt: " + e.what());
    }
    if (quick != "ok") throw DbError("'" + p + "' is corrupt (quick_check: " + quick + ")");
    if (oneText(c, "SELECT value FROM flutterlab_info WHERE key = 'application'") != "FlutterLab")
        throw DbError("'" + p + "' lacks the FlutterLab info table; not a FlutterLab database");
    return v;
}

}  // namespace

int inspectDatabaseFile(const std::string& path, std::uint64_t quickCheckLimitBytes,
                        Access access) {
    if (!fileExists(path)) throw DbError("'" + path + "' does not exist");
    const std::uint64_t size = checkHeader(path);
    Connection c(path, access);
    return refuseForeign(c, size, quickCheckLimitBytes);
}

namespace {
std::string folderOf(const std::string& path) {
    const auto slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

bool sameFile(const std::string& a, const std::string& b) {
    struct stat sa {
    }, sb{};
    return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
           sa.st_ino == sb.st_ino;
}
void removeWithSidecars(const std::string& p) {
    for (const char* ext : {"", "-wal", "-shm", "-journal"}) std::remove((p + ext).c_str());
}

// Holds an exclusive flock on a folder (the creators of a database in it take turns).
class FolderLock {
public:
    FolderLock(const std::string& path, const std::string& dir, int timeoutMs)
        : fd_(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)) {
        if (fd_ < 0)
            throw DbError("cannot create database '" + path + "': folder '" + dir +
                          "': " + std::strerror(errno));
        for (int waited = 0; ::flock(fd_, LOCK_EX | LOCK_NB) != 0; waited += 5) {
            // A file system without flock (some network mounts): the rename alone keeps the
            // file whole; only the waiting of concurrent creators is lost.
            if (errno != EWOULDBLOCK && errno != EINTR) return;
            if (waited >= timeoutMs) {
                ::close(fd_);
                throw DbError("cannot create database '" + path +
                              "': another process kept "
                              "creating it for longer than the busy timeout");
            }
            ::usleep(5000);
        }
    }
    ~FolderLock() {
        ::flock(fd_, LOCK_UN);
        ::close(fd_);
    }
    FolderLock(const FolderLock&) = delete;
    FolderLock& operator=(const FolderLock&) = delete;

private:
    int fd_;
};

// Builds a new database at `path` atomically (docs/database.md, "Opening"): in a temporary
// file beside it (large pages, migrated 0 → latest, WAL), renamed into place, all under the
// folder's lock. Returns false when another process created the file meanwhile.
bool createAtomically(const std::string& path, int busyTimeoutMs) {
    const FolderLock lock(path, folderOf(path), busyTimeoutMs);
    if (sizeOrZero(path) > 0) return false;  // the other creator finished first
    static std::atomic<int> serial{0};       // threads of one process each build their own file
    const std::string tmp =
        path + ".creating-" + std::to_string(::getpid()) + "-" + std::to_string(++serial);
    removeWithSidecars(tmp);
    try {
        Connection c(tmp, true, busyTimeoutMs, false);
        // Large pages (settable only before the first write): time histories are BLOBs of
        // megabytes, stored in page-sized overflow chunks.
        c.exec("PRAGMA page_size=32768");
        migrateTo(c);
        c.enableWal();
    } catch (const DbError& e) {
        removeWithSidecars(tmp);
        throw DbError("cannot create database '" + path + "' (built in '" + tmp +
                      "' beside it): " + e.what());
    } catch (...) {
        removeWithSidecars(tmp);
        throw;
    }
    // An absent target is linked (never replaced: with a folder that cannot be locked, a
    // creator that lost the race opens the winner's file); a 0-byte one is replaced.
    const bool absent = !fileExists(path);
    if (absent && ::link(tmp.c_str(), path.c_str()) == 0) {
        removeWithSidecars(tmp);
        return true;
    }
    if (absent && errno == EEXIST) {
        removeWithSidecars(tmp);
        return false;
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {  // also where links are not supported
        const int e = errno;
        removeWithSidecars(tmp);
        throw DbError("cannot create database '" + path + "': " + std::strerror(e));
    }
    return true;
}
}  // namespace

Access readOnlyAccess(const std::string& path) {
    if (::access(folderOf(path).c_str(), W_OK) == 0) return Access::ReadOnly;
    if (sizeOrZero(path + "-wal") > 0 || sizeOrZero(path + "-journal") > 0) return Access::ReadOnly;
    return Access::Immutable;
}

Access Database::accessFor(const std::string& path, const OpenOptions& o) {
    return o.readOnly ? readOnlyAccess(path) : Access::ReadWrite;
}

// Runs before the connection exists: creates an absent or 0-byte file (when allowed) and
// refuses foreign, newer or corrupt files without writing to them. True when this process
// created the file.
bool Database::preflight(const std::string& path, const OpenOptions& o) {
    struct stat st {};
    const bool exists = ::stat(path.c_str(), &st) == 0;
    if (!exists || st.st_size == 0) {
        if (!o.create || o.readOnly)
            throw DbError("'" + path + "' " +
                          (exists ? "is an empty file, not a FlutterLab database"
                                  : "does not exist (a database is created only by a command "
                                    "that writes, never by one that reads)"));
        if (createAtomically(path, o.busyTimeoutMs)) return true;
    }
    // A command that writes needs the file and its folder (the -wal and -shm beside it)
    // writable: say which is not, rather than what SQLite's refusal would look like (a file
    // "corrupt or not a database").
    if (!o.readOnly) {
        const std::string dir = folderOf(path);
        const bool file = ::access(path.c_str(), W_OK) == 0,
                   folder = ::access(dir.c_str(), W_OK) == 0;
        if (!file || !folder)
            throw DbError("'" + path + "' cannot be written here: " +
                          (!file ? std::string("the file is read-only for this user")
                                 : "its folder '" + dir + "' is read-only for this user") +
                          " (" + std::strerror(EACCES) +
                          "); commands that only read open it read-only (report, db export, "
                          "db check, analyze), or give this user write permission");
    }
    int v = 0;
    try {
        v = inspectDatabaseFile(path, o.quickCheckLimitBytes, accessFor(path, o));
    } catch (const DbError& e) {
        // SQLite reads a -wal file's pages through its -shm index, which a read-only folder
        // can neither hold nor get: say so instead of "corrupt".
        if (o.readOnly && ::access(folderOf(path).c_str(), W_OK) != 0 &&
            sizeOrZero(path + "-wal") > 0 && !fileExists(path + "-shm"))
            throw DbError("'" + path + "-wal' holds pages not yet written into '" + path +
                          "', and the read-only folder has no -shm file to read them through: "
                          "open the database once where its folder is writable (any flutterlab "
                          "command does), then read it here (" +
                          e.what() + ")");
        throw;
    }
    if (v < kLatestSchemaVersion && (!o.migrate || o.readOnly))
        throw DbError("'" + path + "' has schema version " + std::to_string(v) + " (latest " +
                      std::to_string(kLatestSchemaVersion) + ")" +
                      (o.readOnly ? " and is opened read-only here, which never migrates" : "") +
                      "; run `flutterlab db migrate --db " + path + "`");
    return false;
}

Database::Database(const std::string& path, const OpenOptions& o) {
    if (isServerTarget(path)) {
        openServer(path, o);
        return;
    }
    created_ = preflight(path, o);
    conn_ = std::make_unique<Connection>(path, accessFor(path, o), o.busyTimeoutMs);
    if (o.readOnly) {
        migratedFrom_ = conn_->userVersion();
        return;
    }
    conn_->enableWal();
    migratedFrom_ = created_ ? 0 : migrateTo(*conn_);
    if (o.recoverInterrupted)
        interrupted_ = RunRepository(*conn_).abortInterrupted(&interruptedIds_);
}

void Database::openServer(const std::string& target, const OpenOptions& o) {
    const std::string shown = printableTarget(target);
    if (targetHasPassword(target))
        throw DbError("'" + shown +
                      "': the connection string carries a password, which is refused (it "
                      "would show in the process list and the shell's history); give it "
                      "through ~/.pgpass, PGPASSWORD or a service file");
    conn_ = std::make_unique<Connection>(Backend::Postgres, target, o.busyTimeoutMs,
                                         o.readOnly ? Access::ReadOnly : Access::ReadWrite);
    const int v = pg::refuseForeignServer(*conn_, o.initServer);
    if (v > kLatestSchemaVersion)
        throw DbError("'" + shown + "' was written by a newer FlutterLab (schema version " +
                      std::to_string(v) + ", this program knows up to " +
                      std::to_string(kLatestSchemaVersion) + "); upgrade FlutterLab to open it");
    if (v > 0 && v < kLatestSchemaVersion && (!o.migrate || o.readOnly))
        throw DbError("'" + shown + "' has schema version " + std::to_string(v) + " (latest " +
                      std::to_string(kLatestSchemaVersion) + ")" +
                      (o.readOnly ? " and is opened read-only here, which never migrates" : "") +
                      "; run `flutterlab db migrate --db '" + shown + "'`");
    if (o.readOnly) {
        migratedFrom_ = v;
        return;
    }
    created_ = v == 0;
    migratedFrom_ = migrateTo(*conn_);
    if (o.recoverInterrupted)
        interrupted_ = RunRepository(*conn_).abortInterrupted(&interruptedIds_);
}

void saveCopy(Database& db, const std::string& destination) {
    if (db.backend() != Backend::Sqlite)
        throw DbError("'" + db.path() +
                      "' is a server database: save a copy with `flutterlab db copy --from '" +
                      db.path() + "' --to FILE`");
    if (destination.empty()) throw InputError("copy destination", "", "must name a file");
    if (destination == db.path() || sameFile(destination, db.path()))
        throw InputError("copy destination", destination,
                         "is the open database itself; choose another file");
    const std::string tmp = destination + ".tmp-" + std::to_string(::getpid());
    removeWithSidecars(tmp);
    auto fail = [&](const std::string& why) {
        removeWithSidecars(tmp);
        throw DbError("cannot save a copy of '" + db.path() + "' to '" + destination + "': " + why);
    };
    sqlite3* out = nullptr;
    if (sqlite3_open_v2(tmp.c_str(), &out, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
        SQLITE_OK) {
        const std::string why = out ? sqlite3_errmsg(out) : "out of memory";
        sqlite3_close(out);
        fail(why);
    }
    db.connection().checkThread();
    sqlite3_backup* b = sqlite3_backup_init(out, "main", db.connection().handle(), "main");
    int rc = SQLITE_ERROR;
    if (b) {
        rc = sqlite3_backup_step(b, -1);  // the whole file in one step: a consistent snapshot
        sqlite3_backup_finish(b);
    }
    const std::string why = sqlite3_errmsg(out);
    // The copy is a standalone file: rollback journal mode, so that no -wal file is needed.
    if (rc == SQLITE_DONE)
        sqlite3_exec(out, "PRAGMA journal_mode=DELETE", nullptr, nullptr, nullptr);
    if (sqlite3_close(out) != SQLITE_OK) rc = SQLITE_ERROR;
    if (rc != SQLITE_DONE) fail(why);
    if (std::rename(tmp.c_str(), destination.c_str()) != 0) fail(std::strerror(errno));
    for (const char* ext : {"-wal", "-shm", "-journal"}) std::remove((destination + ext).c_str());
}

namespace {
// A server keeps its pages and foreign keys whole itself (there is no integrity_check to run):
// the report gives the schema version, the row counts and the records that break a rule.
CheckReport checkServerDatabase(const std::string& target) {
    CheckReport r;
    r.latestVersion = kLatestSchemaVersion;
    OpenOptions o;
    o.readOnly = true;
    try {
        Database db(target, o);
        r.schemaVersion = db.schemaVersion();
    } catch (const DbError& e) {
        // An older schema is reported, not refused (as for a file).
        if (std::string(e.what()).find("has schema version") == std::string::npos) throw;
    }
    Connection c(Backend::Postgres, target, 5000, Access::ReadOnly);
    if (!r.schemaVersion) r.schemaVersion = c.userVersion();
    r.integrity = "ok";
    Statement tables(c, "SELECT tablename FROM pg_catalog.pg_tables WHERE schemaname = "
                        "current_schema() ORDER BY tablename");
    while (tables.step()) {
        const std::string t = tables.getText(0);
        std::string q = "\"";  // a name from the catalog, quoted as an identifier
        for (char ch : t) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
        Statement cnt(c, ("SELECT count(*) FROM " + q + "\"").c_str());
        cnt.step();
        r.rowCounts.emplace_back(t, cnt.getInt(0));
    }
    if (r.schemaVersion == r.latestVersion)
        for (const auto& p : checkRecords(c)) r.invalidRecords.emplace_back(p.record, p.rule);
    r.ok = r.invalidRecords.empty();
    return r;
}
}  // namespace

CheckReport checkDatabase(const std::string& path) {
    if (isServerTarget(path)) return checkServerDatabase(path);
    CheckReport r;
    r.latestVersion = kLatestSchemaVersion;
    const Access access = readOnlyAccess(path);
    r.schemaVersion = inspectDatabaseFile(path, ~0ull, access);
    Connection c(path, access);
    {
        Statement st(c, "PRAGMA integrity_check(20)");
        std::string all;
        while (st.step()) all += (all.empty() ? "" : "; ") + st.getText(0);
        r.integrity = all;
    }
    {
        Statement st(c, "PRAGMA foreign_key_check");
        while (st.step()) ++r.foreignKeyViolations;
    }
    Statement tables(c, "SELECT name FROM sqlite_schema WHERE type = 'table' AND name NOT LIKE "
                        "'sqlite_%' ORDER BY name");
    while (tables.step()) {
        const std::string t = tables.getText(0);
        // Table names come from sqlite_schema, never from the user; quoted as identifiers.
        std::string q = "\"";
        for (char ch : t) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
        Statement cnt(c, ("SELECT count(*) FROM " + q + "\"").c_str());
        cnt.step();
        r.rowCounts.emplace_back(t, cnt.getInt(0));
    }
    if (r.integrity == "ok" && r.schemaVersion == r.latestVersion)
        for (const auto& p : checkRecords(c)) r.invalidRecords.emplace_back(p.record, p.rule);
    r.ok = r.integrity == "ok" && r.foreignKeyViolations == 0 && r.invalidRecords.empty();
    return r;
}

}  // namespace flutter::db
