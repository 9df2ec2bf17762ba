#pragma once
#include <sqlite3.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace flutter::db {

// An error reported by SQLite, or a refusal to open a file (not ours, newer, corrupt).
class DbError : public std::runtime_error {
public:
    explicit DbError(const std::string& what) : std::runtime_error(what) {}
};

// How a connection may touch the file (docs/database.md, "Opening").
enum class Access {
    ReadWrite,  // read and write (created when the constructor's `create` says so)
    ReadOnly,   // SQLITE_OPEN_READONLY: never writes the database file (a WAL file's readers
                // may still create the -shm and -wal sidecars in a writable folder)
    Immutable,  // a file: URI with immutable=1: no locks, no sidecars, the file read as it is;
                // only for a file nobody can change (a read-only folder, no -wal holding pages)
};

// RAII owner of one sqlite3 connection. One connection per thread: every statement checks
// that it runs on the thread that opened the connection.
// Opens with foreign_keys=ON, a busy timeout and (unless wal=false) journal_mode=WAL.
class Connection {
public:
    explicit Connection(const std::string& path, bool create = true, int busyTimeoutMs = 5000,
                        bool wal = true);
    // Opens an existing file with `access`; never creates it and never changes its journal
    // mode (Access::ReadWrite here is an existing file opened without enabling WAL).
    Connection(const std::string& path, Access access, int busyTimeoutMs = 5000);
    ~Connection();
    Connection(const Connection&) = delete;
    Connection& operator=(const Connection&) = delete;

    sqlite3* handle() const { return db_; }
    const std::string& path() const { return path_; }

    // Runs SQL text that takes no parameters (schema, pragmas). Never pass user strings here.
    void exec(const char* sql);
    int userVersion();
    void setUserVersion(int v);
    void enableWal();
    std::int64_t lastInsertId() const { return sqlite3_last_insert_rowid(db_); }
    int changes() const { return sqlite3_changes(db_); }
    // Throws DbError when called from another thread than the one that opened the connection.
    void checkThread() const;
    // "path: message" for the last error.
    std::string error(const std::string& context) const;
    Access access() const { return access_; }

private:
    void open(const std::string& name, int flags, int busyTimeoutMs);
    sqlite3* db_ = nullptr;
    std::string path_;
    std::thread::id owner_;
    Access access_ = Access::ReadWrite;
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
    sqlite3_stmt* st_ = nullptr;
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
