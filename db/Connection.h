#pragma once
#include <sqlite3.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace flutter::db {

// An error reported by the database (SQLite or the PostgreSQL server), or a refusal to open a
// database (not ours, newer, corrupt). `sqlState` is the server's five-character SQLSTATE
// (PostgreSQL: "23505" unique violation, "42501" insufficient privilege, ...); empty for SQLite.
class DbError : public std::runtime_error {
public:
    explicit DbError(const std::string& what, std::string sqlState = {})
        : std::runtime_error(what), sqlState_(std::move(sqlState)) {}
    const std::string& sqlState() const { return sqlState_; }

private:
    std::string sqlState_;
};

// Which database engine a connection talks to (docs/database.md, "PostgreSQL").
enum class Backend {
    Sqlite,    // an embedded SQLite file (the default: one workstation)
    Postgres,  // a PostgreSQL server through libpq (a shared lab notebook)
};

// The engine-specific part of a connection and of a statement (db/SqliteBackend.cpp,
// db/PgBackend.cpp). Internal to db/.
class ConnectionImpl;
class StatementImpl;

// How a connection may touch the file (docs/database.md, "Opening").
enum class Access {
    ReadWrite,  // read and write (created when the constructor's `create` says so)
    ReadOnly,   // SQLITE_OPEN_READONLY: never writes the database file (a WAL file's readers
                // may still create the -shm and -wal sidecars in a writable folder)
    Immutable,  // a file: URI with immutable=1: no locks, no sidecars, the file read as it is;
                // only for a file nobody can change (a read-only folder, no -wal holding pages)
};

// One connection to a FlutterLab database, below the repositories: an SQLite file or a
// PostgreSQL server. The repositories write SQLite's SQL with `?` parameters; the PostgreSQL
// backend rewrites it through its dialect (db/PgDialect.h). One connection per thread: every
// statement checks that it runs on the thread that opened the connection.
// An SQLite file opens with foreign_keys=ON, a busy timeout and (unless wal=false)
// journal_mode=WAL.
// "user@host": the login name of this process and the host it runs on, the author of what a
// station writes. FLUTTERLAB_AUTHOR, when set and not empty, replaces it (a shared login on
// a tunnel PC, where the operator's name says more).
std::string stationAuthor();

class Connection {
public:
    explicit Connection(const std::string& path, bool create = true, int busyTimeoutMs = 5000,
                        bool wal = true);
    // Opens an existing file with `access`; never creates it and never changes its journal
    // mode (Access::ReadWrite here is an existing file opened without enabling WAL).
    Connection(const std::string& path, Access access, int busyTimeoutMs = 5000);
    // Connects to a PostgreSQL server: `conninfo` is a libpq URI or key=value string (a
    // password only through libpq's own means: ~/.pgpass, PGPASSWORD, a service file).
    // `lockTimeoutMs` bounds the wait for a row or table lock, as SQLite's busy timeout does.
    // Access::ReadOnly (or Immutable) makes every transaction read-only on the server.
    Connection(Backend backend, const std::string& conninfo, int lockTimeoutMs = 5000,
               Access access = Access::ReadWrite);
    ~Connection();
    Connection(const Connection&) = delete;
    Connection& operator=(const Connection&) = delete;

    Backend backend() const { return backend_; }
    // The SQLite handle; nullptr on a PostgreSQL connection (SQLite-only code checks first).
    sqlite3* handle() const;
    // The file path, or for a server the conninfo with any password removed (printable).
    const std::string& path() const { return path_; }
    ConnectionImpl& impl() { return *impl_; }

    // Runs SQL text that takes no parameters (schema, pragmas). Never pass user strings here.
    void exec(const char* sql);
    // The schema version: PRAGMA user_version of a file, the schema_version table of a server.
    int userVersion();
    void setUserVersion(int v);
    void enableWal();
    // The id given to the row of the last INSERT (SQLite's rowid; the identity value on a
    // server, SELECT lastval()).
    std::int64_t lastInsertId() const;
    // Rows changed by the last INSERT/UPDATE/DELETE.
    int changes() const;
    // True inside BEGIN ... COMMIT.
    bool inTransaction() const;
    // Throws DbError when called from another thread than the one that opened the connection.
    void checkThread() const;
    // "path: message" for the last error.
    std::string error(const std::string& context) const;
    Access access() const { return access_; }
    // Who writes through this connection, stamped on the records it writes (written_by,
    // schema 7): stationAuthor() unless set.
    const std::string& author() const { return author_; }
    void setAuthor(std::string author) { author_ = std::move(author); }

private:
    std::unique_ptr<ConnectionImpl> impl_;
    Backend backend_ = Backend::Sqlite;
    std::string path_;
    std::thread::id owner_;
    Access access_ = Access::ReadWrite;
    std::string author_ = stationAuthor();
};

// A prepared statement. Parameters are bound by 1-based index; bindAll binds them in order.
// Optional values bind NULL when empty; columns read back by 0-based index.
class Statement {
public:
    Statement(Connection& c, const char* sql);
    ~Statement();
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;

    Statement& bind(int i, double v);
    Statement& bind(int i, std::int64_t v);
    Statement& bind(int i, int v) { return bind(i, static_cast<std::int64_t>(v)); }
    Statement& bind(int i, bool v) { return bind(i, static_cast<std::int64_t>(v ? 1 : 0)); }
    Statement& bind(int i, const std::string& v);
    Statement& bind(int i, const char* v) { return bind(i, std::string(v)); }
    Statement& bind(int i, std::nullptr_t);
    Statement& bind(int i, const std::optional<double>& v);
    Statement& bindBlob(int i, const void* data, size_t bytes);
    // Binds 0 as NULL (for optional foreign keys).
    Statement& bindId(int i, std::int64_t id);

    template <class... A> Statement& bindAll(const A&... a) {
        int i = 0;
        (bind(++i, a), ...);
        return *this;
    }

    // Steps once: true when a row is available, false when done. Throws DbError on errors.
    bool step();
    // Steps to completion expecting no rows, then resets (ready for new bindings).
    void run();
    void reset();

    bool isNull(int col) const;
    double getDouble(int col) const;
    std::int64_t getInt(int col) const;
    std::string getText(int col) const;
    std::optional<double> getOptDouble(int col) const;
    const void* blobData(int col) const;
    size_t blobSize(int col) const;

private:
    Connection& c_;
    std::unique_ptr<StatementImpl> st_;
};

// BEGIN IMMEDIATE (write lock taken at once, waiting up to the busy timeout) ... COMMIT.
// Destroyed without commit() (an exception unwinding) → ROLLBACK: nothing partially written.
// Inside another transaction it becomes a SAVEPOINT (rolled back to on unwinding), so
// repositories can group their writes while importers wrap a whole file in one transaction.
class Transaction {
public:
    explicit Transaction(Connection& c);
    ~Transaction();
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    void commit();

private:
    Connection& c_;
    bool outer_ = true;
    bool done_ = false;
};

}  // namespace flutter::db
