// The SQLite backend of Connection: an embedded database file (db/Backend.h).
#include "db/Backend.h"

#include <sqlite3.h>

namespace flutter::db {

namespace {

class SqliteStatement : public StatementImpl {
public:
    SqliteStatement(sqlite3* db, const std::string& shown, const char* sql)
        : db_(db), shown_(shown) {
        if (sqlite3_prepare_v2(db, sql, -1, &st_, nullptr) != SQLITE_OK)
            throw DbError(error(std::string("cannot prepare '") + sql + "'"));
    }
    ~SqliteStatement() override { sqlite3_finalize(st_); }
    SqliteStatement(const SqliteStatement&) = delete;
    SqliteStatement& operator=(const SqliteStatement&) = delete;

    void bindDouble(int i, double v) override { check(sqlite3_bind_double(st_, i, v), "bind"); }
    void bindInt(int i, std::int64_t v) override { check(sqlite3_bind_int64(st_, i, v), "bind"); }
    void bindText(int i, const std::string& v) override {
        check(sqlite3_bind_text(st_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT),
              "bind");
    }
    void bindNull(int i) override { check(sqlite3_bind_null(st_, i), "bind"); }
    void bindBlob(int i, const void* data, std::size_t bytes) override {
        check(sqlite3_bind_blob64(st_, i, data, bytes, SQLITE_STATIC), "bind blob");
    }
    bool step() override {
        const int rc = sqlite3_step(st_);
        if (rc == SQLITE_ROW) return true;
        if (rc == SQLITE_DONE) return false;
        std::string msg = error("step");
        sqlite3_reset(st_);
        throw DbError(msg);
    }
    void reset() override {
        sqlite3_reset(st_);
        sqlite3_clear_bindings(st_);
    }
    bool isNull(int col) const override { return sqlite3_column_type(st_, col) == SQLITE_NULL; }
    double getDouble(int col) const override { return sqlite3_column_double(st_, col); }
    std::int64_t getInt(int col) const override { return sqlite3_column_int64(st_, col); }
    std::string getText(int col) const override {
        const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(st_, col));
        return p ? std::string(p, static_cast<size_t>(sqlite3_column_bytes(st_, col)))
                 : std::string();
    }
    const void* blobData(int col) const override { return sqlite3_column_blob(st_, col); }
    std::size_t blobSize(int col) const override {
        return static_cast<size_t>(sqlite3_column_bytes(st_, col));
    }

private:
    std::string error(const std::string& context) const {
        return "'" + shown_ + "': " + context + ": " + sqlite3_errmsg(db_);
    }
    void check(int rc, const char* what) const {
        if (rc != SQLITE_OK) throw DbError(error(what));
    }
    sqlite3* db_;
    const std::string& shown_;
    sqlite3_stmt* st_ = nullptr;
};

class SqliteConnection : public ConnectionImpl {
public:
    SqliteConnection(const std::string& name, const std::string& shown, int flags,
                     int busyTimeoutMs)
        : shown_(shown) {
        if (sqlite3_open_v2(name.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
            std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
            sqlite3_close(db_);
            db_ = nullptr;
            throw DbError("cannot open database '" + shown_ + "': " + msg);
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
    ~SqliteConnection() override {
        if (db_) sqlite3_close_v2(db_);
    }
    SqliteConnection(const SqliteConnection&) = delete;
    SqliteConnection& operator=(const SqliteConnection&) = delete;

    void exec(const char* sql) override {
        char* err = nullptr;
        if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
            std::string msg = err ? err : sqlite3_errmsg(db_);
            sqlite3_free(err);
            throw DbError("'" + shown_ + "': " + msg);
        }
    }
    std::unique_ptr<StatementImpl> prepare(const char* sql) override {
        return std::make_unique<SqliteStatement>(db_, shown_, sql);
    }
    int userVersion() override {
        SqliteStatement st(db_, shown_, "PRAGMA user_version");
        return st.step() ? static_cast<int>(st.getInt(0)) : 0;
    }
    void setUserVersion(int v) override {
        exec(("PRAGMA user_version=" + std::to_string(v)).c_str());  // an int, never user text
    }
    std::int64_t lastInsertId() override { return sqlite3_last_insert_rowid(db_); }
    int changes() override { return sqlite3_changes(db_); }
    bool inTransaction() override { return sqlite3_get_autocommit(db_) == 0; }
    void begin() override { exec("BEGIN IMMEDIATE"); }
    void rollbackQuietly(const char* sql) override {
        sqlite3_exec(db_, sql, nullptr, nullptr, nullptr);
    }
    std::string lastError() const override { return sqlite3_errmsg(db_); }
    std::string identity() const override {
        const char* file = sqlite3_db_filename(db_, "main");
        return std::to_string(reinterpret_cast<std::uintptr_t>(db_)) + "|" + (file ? file : "");
    }
    sqlite3* sqliteHandle() const override { return db_; }

private:
    sqlite3* db_ = nullptr;
    std::string shown_;  // the path as given (statements refer to it)
};

}  // namespace

std::unique_ptr<ConnectionImpl> openSqlite(const std::string& name, const std::string& shownPath,
                                           int flags, int busyTimeoutMs) {
    return std::make_unique<SqliteConnection>(name, shownPath, flags, busyTimeoutMs);
}

}  // namespace flutter::db
