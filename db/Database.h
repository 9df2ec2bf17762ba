#pragma once
#include "db/Connection.h"

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace flutter::db {

struct OpenOptions {
    bool create = true;              // create a new database when the file does not exist
    bool migrate = true;             // migrate an older schema to the latest
    bool recoverInterrupted = true;  // mark runs left `running` as `aborted` (interrupted)
    int busyTimeoutMs = 5000;
    // PRAGMA quick_check (reads every page) runs on opening files up to this size; larger
    // files get the header and schema checks only (db check always runs integrity_check).
    std::uint64_t quickCheckLimitBytes = 64ull << 20;
    // For commands that only read (analyze, report, db check, db export): the file is opened
    // with readOnlyAccess(path) and never written: no creation, no migration (an older schema
    // is refused naming `flutterlab db migrate`), no recovery of interrupted runs, no change of
    // journal mode. `create`, `migrate` and `recoverInterrupted` are then ignored.
    bool readOnly = false;
    // A server database (docs/database.md, "PostgreSQL") is never created on opening: only
    // `flutterlab db init` sets this, which creates the schema in an empty server database.
    bool initServer = false;
};

// How a read-only opening reads `path`: Access::Immutable when its folder is not writable
// and neither a -wal file holding pages nor a rollback -journal lies beside it (nobody can be
// changing the file), else Access::ReadOnly (SQLITE_OPEN_READONLY, which sees the pages of a
// live writer's -wal file).
Access readOnlyAccess(const std::string& path);

// An open FlutterLab database (one per thread). An absent or 0-byte file becomes a new
// database (when create), atomically: it is built in a temporary file beside `path` and
// renamed into place under an exclusive lock on the folder, so that processes creating the
// same file at once wait for each other and all open the one complete file. Opening refuses, with
// DbError and without writing to the file: a file that is not an SQLite database (empty, truncated,
// zero-filled, random bytes), an SQLite database that is not FlutterLab's (application_id), one
// written by a newer program (user_version > kLatestSchemaVersion), one shorter than its header's
// page count (truncated) and one that fails PRAGMA quick_check.
class Database {
public:
    // `path` is a file, or a server database's libpq URI or key=value string (isServerTarget):
    // a server database opens with the same refusals (not FlutterLab's, newer, older without
    // migrate or read-only), never creates one unless initServer, refuses a connection string
    // that carries a password, and migrates each step in one transaction.
    explicit Database(const std::string& path, const OpenOptions& options = {});

    Connection& connection() { return *conn_; }
    Backend backend() const { return conn_->backend(); }
    bool readOnly() const { return conn_->access() != Access::ReadWrite; }
    // The file, or the server database's connection string without its password.
    const std::string& path() const { return conn_->path(); }
    int schemaVersion() { return conn_->userVersion(); }
    int migratedFrom() const { return migratedFrom_; }    // version found on opening
    int interruptedRuns() const { return interrupted_; }  // runs marked aborted on opening
    const std::vector<std::int64_t>& interruptedRunIds() const { return interruptedIds_; }

private:
    static bool preflight(const std::string& path, const OpenOptions& o);
    static Access accessFor(const std::string& path, const OpenOptions& o);
    void openServer(const std::string& target, const OpenOptions& o);
    bool created_ = false;  // this process built the file (migrated from 0)
    std::unique_ptr<Connection> conn_;
    int migratedFrom_ = 0;
    int interrupted_ = 0;
    std::vector<std::int64_t> interruptedIds_;
};

// Writes a consistent copy of the open database to `destination` (File > Save copy) by the
// SQLite online backup API: into a temporary file beside the destination, then renamed into
// place (atomic: the destination is either untouched or the complete copy; no partial file is
// left on failure). Refuses (InputError) a destination that is the open file itself; DbError
// with the path and the reason when the copy cannot be written (e.g. missing directory).
// An existing destination file is replaced.
void saveCopy(Database& db, const std::string& destination);

// What `flutterlab db check` reports.
struct CheckReport {
    bool ok = false;
    int schemaVersion = 0;
    int latestVersion = 0;
    std::string integrity;  // "ok" or the first problems PRAGMA integrity_check reported
    int foreignKeyViolations = 0;
    std::vector<std::pair<std::string, std::int64_t>> rowCounts;  // table → rows
    // Stored records that break a rule of today (db/RecordCheck.h: record, message); checked
    // when the schema is the latest.
    std::vector<std::pair<std::string, std::string>> invalidRecords;
};
// Full check (integrity_check, foreign_key_check, row counts); never writes or migrates (the
// file is read with readOnlyAccess(path)).
// Throws DbError for files refused as above (except an older schema, which is reported).
CheckReport checkDatabase(const std::string& path);

// Throws DbError unless `path` looks like a FlutterLab database that this program may open
// (the refusal checks above, nothing written), reading it with `access`. Returns its schema
// version.
int inspectDatabaseFile(const std::string& path, std::uint64_t quickCheckLimitBytes = ~0ull,
                        Access access = Access::ReadWrite);

}  // namespace flutter::db
