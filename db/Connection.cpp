#include "db/Connection.h"

#include <cctype>
#include <cstring>
#include <unistd.h>

namespace flutter::db {

namespace {
// `path` as an absolute file: URI (RFC 3986 path characters; '%', '?' and '#' escaped), so
// that query parameters such as immutable=1 can follow it.
std::string fileUri(const std::string& path) {
    std::string abs = path;
    if (abs.empty() || abs[0] != '/') {
        char buf[4096];
        if (::getcwd(buf, sizeof buf)) abs = std::string(buf) + "/" + path;
    }
    static const char hex[] = "0123456789ABCDEF";
    std::string out = "file://";
    for (unsigned char ch : abs) {
        const bool plain = std::isalnum(ch) || std::strchr("/-._~!$&'()*+,;=:@", ch) != nullptr;
        if (plain && ch != 0) {
            out += static_cast<char>(ch);
        } else {
            out += '%';
            out += hex[ch >> 4];
            out += hex[ch & 0xF];
        }
    }
    return out;
}
}  // namespace

Connection::Connection(const std::string& path, bool create, int busyTimeoutMs, bool wal)
    : path_(path), owner_(std::this_thread::get_id()) {
    open(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_NOMUTEX | (create ? SQLITE_OPEN_CREATE : 0),
         busyTimeoutMs);
    try {
        if (wal) enableWal();
    } catch (...) {
        sqlite3_close(db_);
        db_ = nullptr;
        throw;
    }
}

Connection::Connection(const std::string& path, Access access, int busyTimeoutMs)
    : path_(path), owner_(std::this_thread::get_id()), access_(access) {
    switch (access) {
    case Access::ReadWrite:
        open(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_NOMUTEX, busyTimeoutMs);
        break;
    case Access::ReadOnly:
        open(path, SQLITE_OPEN_READONLY | SQLITE_OPEN_NOMUTEX, busyTimeoutMs);
        break;
    case Access::Immutable:
        open(fileUri(path) + "?immutable=1",
             SQLITE_OPEN_READONLY | SQLITE_OPEN_URI | SQLITE_OPEN_NOMUTEX, busyTimeoutMs);
        break;
    }
}

void Connection::open(const std::string& name, int flags, int busyTimeoutMs) {
    if (sqlite3_open_v2(name.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
        std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
        sqlite3_close(db_);
        db_ = nullptr;
        throw DbError("cannot open database '" + path_ + "': " + msg);
    }
    sqlite3_extended_result_codes(db_, 1);
    sqlite3_busy_timeout(db_, busyTimeoutMs);
    try {
        exec("PRAGMA foreign_keys=ON");
    } catch (...) {
        sqlite3_close(db_);
        db_ = nullptr;
        throw;
    }
}

Connection::~Connection() {
    if (db_) sqlite3_close_v2(db_);
}

void Connection::enableWal() { exec("PRAGMA journal_mode=WAL"); }

void Connection::checkThread() const {
    if (std::this_thread::get_id() != owner_)
        throw DbError("'" + path_ +
                      "': connection used from another thread (one connection per thread)");
}

std::string Connection::error(const std::string& context) const {
    return "'" + path_ + "': " + context + ": " + sqlite3_errmsg(db_);
}

void Connection::exec(const char* sql) {
    checkThread();
    char* err = nullptr;
    if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
        std::string msg = err ? err : sqlite3_errmsg(db_);
        sqlite3_free(err);
        throw DbError("'" + path_ + "': " + msg);
    }
}

int Connection::userVersion() {
    Statement st(*this, "PRAGMA user_version");
    return st.step() ? static_cast<int>(st.getInt(0)) : 0;
}

void Connection::setUserVersion(int v) {
    exec(("PRAGMA user_version=" + std::to_string(v)).c_str());  // an int, never user text
}

Statement::Statement(Connection& c, const char* sql) : c_(c) {
    c.checkThread();
    if (sqlite3_prepare_v2(c.handle(), sql, -1, &st_, nullptr) != SQLITE_OK)
        throw DbError(c.error(std::string("cannot prepare '") + sql + "'"));
}

Statement::~Statement() { sqlite3_finalize(st_); }

namespace {
void check(Connection& c, int rc, const char* what) {
    if (rc != SQLITE_OK) throw DbError(c.error(what));
}
}  // namespace

Statement& Statement::bind(int i, double v) {
    check(c_, sqlite3_bind_double(st_, i, v), "bind");
    return *this;
}
Statement& Statement::bind(int i, std::int64_t v) {
    check(c_, sqlite3_bind_int64(st_, i, v), "bind");
    return *this;
}
Statement& Statement::bind(int i, const std::string& v) {
    check(c_, sqlite3_bind_text(st_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT),
          "bind");
    return *this;
}
Statement& Statement::bind(int i, std::nullptr_t) {
    check(c_, sqlite3_bind_null(st_, i), "bind");
    return *this;
}
Statement& Statement::bind(int i, const std::optional<double>& v) {
    return v ? bind(i, *v) : bind(i, nullptr);
}
Statement& Statement::bindBlob(int i, const void* data, size_t bytes) {
    check(c_, sqlite3_bind_blob64(st_, i, data, bytes, SQLITE_STATIC), "bind blob");
    return *this;
}
Statement& Statement::bindId(int i, std::int64_t id) { return id ? bind(i, id) : bind(i, nullptr); }

bool Statement::step() {
    int rc = sqlite3_step(st_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    std::string msg = c_.error("step");
    sqlite3_reset(st_);
    throw DbError(msg);
}

void Statement::run() {
    while (step()) {
    }
    reset();
}

void Statement::reset() {
    sqlite3_reset(st_);
    sqlite3_clear_bindings(st_);
}

bool Statement::isNull(int col) const { return sqlite3_column_type(st_, col) == SQLITE_NULL; }
double Statement::getDouble(int col) const { return sqlite3_column_double(st_, col); }
std::int64_t Statement::getInt(int col) const { return sqlite3_column_int64(st_, col); }
std::string Statement::getText(int col) const {
    const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(st_, col));
    return p ? std::string(p, static_cast<size_t>(sqlite3_column_bytes(st_, col))) : std::string();
}
std::optional<double> Statement::getOptDouble(int col) const {
    if (isNull(col)) return std::nullopt;
    return getDouble(col);
}
const void* Statement::blobData(int col) const { return sqlite3_column_blob(st_, col); }
size_t Statement::blobSize(int col) const {
    return static_cast<size_t>(sqlite3_column_bytes(st_, col));
}

Transaction::Transaction(Connection& c) : c_(c) {
    outer_ = sqlite3_get_autocommit(c_.handle()) != 0;
    c_.exec(outer_ ? "BEGIN IMMEDIATE" : "SAVEPOINT flutterlab_nested");
}

Transaction::~Transaction() {
    if (done_) return;
    if (outer_)
        sqlite3_exec(c_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
    else
        sqlite3_exec(c_.handle(), "ROLLBACK TO flutterlab_nested; RELEASE flutterlab_nested",
                     nullptr, nullptr, nullptr);
}

void Transaction::commit() {
    c_.exec(outer_ ? "COMMIT" : "RELEASE flutterlab_nested");
    done_ = true;
}

}  // namespace flutter::db
