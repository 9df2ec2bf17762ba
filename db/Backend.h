#pragma once
// The interface each database engine implements below Connection and Statement (internal to
// db/): db/SqliteBackend.cpp for an SQLite file, db/PgBackend.cpp for a PostgreSQL server.
#include "db/Connection.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace flutter::db {

class StatementImpl {
public:
    virtual ~StatementImpl() = default;
    virtual void bindDouble(int i, double v) = 0;
    virtual void bindInt(int i, std::int64_t v) = 0;
    virtual void bindText(int i, const std::string& v) = 0;
    virtual void bindNull(int i) = 0;
    // The bytes must stay valid until the statement has been stepped.
    virtual void bindBlob(int i, const void* data, std::size_t bytes) = 0;
    virtual bool step() = 0;
    virtual void reset() = 0;
    virtual bool isNull(int col) const = 0;
    virtual double getDouble(int col) const = 0;
    virtual std::int64_t getInt(int col) const = 0;
    virtual std::string getText(int col) const = 0;
    virtual const void* blobData(int col) const = 0;
    virtual std::size_t blobSize(int col) const = 0;
};

// One value of a row written by ConnectionImpl::copyRows: an integer, or bytes (text or a
// BLOB, as the column's type says). Bytes are not copied: they must outlive the call.
struct CopyValue {
    enum class Kind { Integer, Bytes } kind = Kind::Integer;
    std::int64_t integer = 0;
    const void* data = nullptr;
    std::size_t size = 0;
    static CopyValue of(std::int64_t v) { return {Kind::Integer, v, nullptr, 0}; }
    static CopyValue of(const std::string& s) { return {Kind::Bytes, 0, s.data(), s.size()}; }
    static CopyValue bytes(const void* d, std::size_t n) { return {Kind::Bytes, 0, d, n}; }
};

class ConnectionImpl {
public:
    virtual ~ConnectionImpl() = default;
    virtual void exec(const char* sql) = 0;
    virtual std::unique_ptr<StatementImpl> prepare(const char* sql) = 0;
    virtual int userVersion() = 0;
    virtual void setUserVersion(int v) = 0;
    virtual std::int64_t lastInsertId() = 0;
    virtual int changes() = 0;
    virtual bool inTransaction() = 0;
    // BEGIN of an outermost transaction: SQLite's BEGIN IMMEDIATE takes the write lock at
    // once; a server's BEGIN locks rows as they are written.
    virtual void begin() = 0;
    // Best effort, never throws (called while unwinding).
    virtual void rollbackQuietly(const char* sql) = 0;
    virtual std::string lastError() const = 0;
    // Tells this connection from any other open one (connection-scoped memories).
    virtual std::string identity() const = 0;
    virtual sqlite3* sqliteHandle() const { return nullptr; }
    // LISTEN on `channel` (a fixed name) of a server; false for a file, which has no
    // notifications.
    virtual bool listen(const char* /*channel*/) { return false; }
    // How many notifications from other sessions have arrived since the last call (never
    // blocks; a session's own notifications are not counted).
    virtual int notificationsFromOthers() { return 0; }
    // Inserts `rows` into `table`(`columns`) (fixed names) in bulk: a server by COPY ... FROM
    // STDIN (FORMAT binary), every value in binary (integers as int8, bytes as they are); its
    // row triggers fire as for INSERT. False for a file: the caller inserts row by row.
    virtual bool copyRows(const char* /*table*/, const char* /*columns*/,
                          const std::vector<std::vector<CopyValue>>& /*rows*/) {
        return false;
    }
    // A server's host (or socket folder), port and database name; empty for a file.
    virtual void serverInfo(std::string& host, std::string& port, std::string& database) const {
        host.clear(), port.clear(), database.clear();
    }
};

std::unique_ptr<ConnectionImpl> openSqlite(const std::string& name, const std::string& shownPath,
                                           int flags, int busyTimeoutMs);
std::unique_ptr<ConnectionImpl> openPostgres(const std::string& conninfo,
                                             const std::string& shownTarget, int lockTimeoutMs);

}  // namespace flutter::db
