#include "db/Connection.h"

#include "db/Backend.h"
#include "db/ServerTarget.h"

#include <cctype>
#include <cstdlib>
#include <cstring>
#include <pwd.h>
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

std::string stationAuthor() {
    if (const char* a = std::getenv("FLUTTERLAB_AUTHOR"); a && *a) return a;
    std::string user;
    passwd pw{}, *found = nullptr;
    char buf[1024];
    if (::getpwuid_r(::geteuid(), &pw, buf, sizeof buf, &found) == 0 && found && pw.pw_name)
        user = pw.pw_name;
    if (user.empty())
        if (const char* u = std::getenv("USER")) user = u;
    char host[256] = {};
    if (::gethostname(host, sizeof host - 1) != 0) host[0] = 0;
    return (user.empty() ? std::string("unknown") : user) + "@" + host;
}

Connection::Connection(const std::string& path, bool create, int busyTimeoutMs, bool wal)
    : path_(path), owner_(std::this_thread::get_id()) {
    impl_ = openSqlite(
        path, path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_NOMUTEX | (create ? SQLITE_OPEN_CREATE : 0),
        busyTimeoutMs);
    if (wal) enableWal();  // on failure impl_ closes the file as the exception unwinds
}

Connection::Connection(const std::string& path, Access access, int busyTimeoutMs)
    : path_(path), owner_(std::this_thread::get_id()), access_(access) {
    switch (access) {
    case Access::ReadWrite:
        impl_ = openSqlite(path, path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_NOMUTEX, busyTimeoutMs);
        break;
    case Access::ReadOnly:
        impl_ = openSqlite(path, path, SQLITE_OPEN_READONLY | SQLITE_OPEN_NOMUTEX, busyTimeoutMs);
        break;
    case Access::Immutable:
        impl_ =
            openSqlite(fileUri(path) + "?immutable=1", path,
                       SQLITE_OPEN_READONLY | SQLITE_OPEN_URI | SQLITE_OPEN_NOMUTEX, busyTimeoutMs);
        break;
    }
}

Connection::Connection(Backend backend, const std::string& conninfo, int lockTimeoutMs,
                       Access access)
    : backend_(backend), path_(printableTarget(conninfo)), owner_(std::this_thread::get_id()),
      access_(access) {
    if (backend != Backend::Postgres)
        throw DbError("'" + path_ + "': a file is opened by its path, not a connection string");
    impl_ = openPostgres(conninfo, path_, lockTimeoutMs);
    if (access != Access::ReadWrite) impl_->exec("SET default_transaction_read_only = on");
}

Connection::~Connection() = default;

sqlite3* Connection::handle() const { return impl_->sqliteHandle(); }

void Connection::enableWal() {
    if (backend_ == Backend::Sqlite) exec("PRAGMA journal_mode=WAL");
}

void Connection::checkThread() const {
    if (std::this_thread::get_id() != owner_)
        throw DbError("'" + path_ +
                      "': connection used from another thread (one connection per thread)");
}

std::string Connection::error(const std::string& context) const {
    return "'" + path_ + "': " + context + ": " + impl_->lastError();
}

void Connection::exec(const char* sql) {
    checkThread();
    impl_->exec(sql);
}

int Connection::userVersion() {
    checkThread();
    return impl_->userVersion();
}

void Connection::setUserVersion(int v) {
    checkThread();
    impl_->setUserVersion(v);
}

std::int64_t Connection::lastInsertId() const { return impl_->lastInsertId(); }
int Connection::changes() const { return impl_->changes(); }
bool Connection::inTransaction() const { return impl_->inTransaction(); }

Statement::Statement(Connection& c, const char* sql) : c_(c) {
    c.checkThread();
    st_ = c.impl().prepare(sql);
}

Statement::~Statement() = default;

Statement& Statement::bind(int i, double v) {
    st_->bindDouble(i, v);
    return *this;
}
Statement& Statement::bind(int i, std::int64_t v) {
    st_->bindInt(i, v);
    return *this;
}
Statement& Statement::bind(int i, const std::string& v) {
    st_->bindText(i, v);
    return *this;
}
Statement& Statement::bind(int i, std::nullptr_t) {
    st_->bindNull(i);
    return *this;
}
Statement& Statement::bind(int i, const std::optional<double>& v) {
    return v ? bind(i, *v) : bind(i, nullptr);
}
Statement& Statement::bindBlob(int i, const void* data, size_t bytes) {
    st_->bindBlob(i, data, bytes);
    return *this;
}
Statement& Statement::bindId(int i, std::int64_t id) { return id ? bind(i, id) : bind(i, nullptr); }

bool Statement::step() { return st_->step(); }

void Statement::run() {
    while (step()) {
    }
    reset();
}

void Statement::reset() { st_->reset(); }

bool Statement::isNull(int col) const { return st_->isNull(col); }
double Statement::getDouble(int col) const { return st_->getDouble(col); }
std::int64_t Statement::getInt(int col) const { return st_->getInt(col); }
std::string Statement::getText(int col) const { return st_->getText(col); }
std::optional<double> Statement::getOptDouble(int col) const {
    if (isNull(col)) return std::nullopt;
    return getDouble(col);
}
const void* Statement::blobData(int col) const { return st_->blobData(col); }
size_t Statement::blobSize(int col) const { return st_->blobSize(col); }

Transaction::Transaction(Connection& c) : c_(c) {
    c_.checkThread();
    outer_ = !c_.inTransaction();
    if (outer_)
        c_.impl().begin();
    else
        c_.exec("SAVEPOINT flutterlab_nested");
}

Transaction::~Transaction() {
    if (done_) return;
    c_.impl().rollbackQuietly(outer_ ? "ROLLBACK"
                                     : "ROLLBACK TO flutterlab_nested; RELEASE flutterlab_nested");
}

void Transaction::commit() {
    c_.exec(outer_ ? "COMMIT" : "RELEASE flutterlab_nested");
    done_ = true;
}

}  // namespace flutter::db
