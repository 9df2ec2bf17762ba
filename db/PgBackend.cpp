// The PostgreSQL backend of Connection: a server through libpq (db/Backend.h). Statements are
// the repositories' SQLite SQL rewritten by the dialect (db/PgDialect.h); every value is sent
// as a parameter (never spliced into SQL text), numbers in exact text, BLOBs as binary bytea.
#include "db/Backend.h"
#include "db/PgDialect.h"

#include <libpq-fe.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <vector>

namespace flutter::db {

namespace {

constexpr Oid kInt8Oid = 20;
constexpr Oid kFloat8Oid = 701;
constexpr Oid kByteaOid = 17;

// "ERROR:  duplicate key ... \nDETAIL: ..." → one line, with the SQLSTATE.
DbError errorOf(const std::string& shown, const std::string& context, const PGresult* r,
                PGconn* conn) {
    std::string primary, detail, state;
    if (r) {
        const char* p = PQresultErrorField(r, PG_DIAG_MESSAGE_PRIMARY);
        const char* d = PQresultErrorField(r, PG_DIAG_MESSAGE_DETAIL);
        const char* s = PQresultErrorField(r, PG_DIAG_SQLSTATE);
        primary = p ? p : "";
        detail = d ? d : "";
        state = s ? s : "";
    }
    if (primary.empty()) {
        primary = PQerrorMessage(conn);
        while (!primary.empty() && (primary.back() == '\n' || primary.back() == ' '))
            primary.pop_back();
    }
    std::string msg = "'" + shown + "': " + context + ": " + primary;
    if (!detail.empty()) msg += " (" + detail + ")";
    if (!state.empty()) msg += " [SQLSTATE " + state + "]";
    return DbError(msg, state);
}

struct Result {
    PGresult* r = nullptr;
    Result() = default;
    explicit Result(PGresult* p) : r(p) {}
    ~Result() { PQclear(r); }
    Result(const Result&) = delete;
    Result& operator=(const Result&) = delete;
    void reset(PGresult* p = nullptr) {
        PQclear(r);
        r = p;
    }
};

std::string numberText(double v) {
    if (v != v) return "NaN";
    if (v == HUGE_VAL) return "Infinity";
    if (v == -HUGE_VAL) return "-Infinity";
    char buf[32];
    auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest exact, never the locale's
    return std::string(buf, res.ptr);
}

int hexValue(char ch) {
    if (ch >= '0' && ch <= '9') return ch - '0';
    if (ch >= 'a' && ch <= 'f') return ch - 'a' + 10;
    if (ch >= 'A' && ch <= 'F') return ch - 'A' + 10;
    return -1;
}

class PgConnection;

class PgStatement : public StatementImpl {
public:
    PgStatement(PgConnection& c, const char* sql);
    // -0.0 is stored as 0, as an SQLite file stores it (an integral REAL is kept as an
    // integer there): the same records on either backend read back and export alike.
    void bindDouble(int i, double v) override {
        set(i, numberText(v == 0 ? 0.0 : v), kFloat8Oid, 0);
    }
    void bindInt(int i, std::int64_t v) override { set(i, std::to_string(v), kInt8Oid, 0); }
    void bindText(int i, const std::string& v) override { set(i, v, 0, 0); }
    void bindNull(int i) override {
        slot(i);
        values_[i - 1].reset();
        types_[i - 1] = 0;
    }
    void bindBlob(int i, const void* data, std::size_t bytes) override {
        set(i, std::string(static_cast<const char*>(data), bytes), kByteaOid, 1);
    }
    bool step() override;
    void reset() override {
        result_.reset();
        row_ = -1;
        for (auto& v : values_) v.reset();
        std::fill(types_.begin(), types_.end(), 0);
        std::fill(formats_.begin(), formats_.end(), 0);
    }
    bool isNull(int col) const override { return PQgetisnull(result_.r, row_, col) != 0; }
    double getDouble(int col) const override;
    std::int64_t getInt(int col) const override;
    std::string getText(int col) const override {
        if (isNull(col)) return {};
        return std::string(PQgetvalue(result_.r, row_, col),
                           static_cast<size_t>(PQgetlength(result_.r, row_, col)));
    }
    const void* blobData(int col) const override {
        decodeBlob(col);
        return blob_.empty() ? nullptr : blob_.data();
    }
    std::size_t blobSize(int col) const override {
        decodeBlob(col);
        return blob_.size();
    }

private:
    void slot(int i) {
        if (i < 1) throw DbError("bind: parameter index " + std::to_string(i) + " < 1");
        if (static_cast<size_t>(i) > values_.size()) {
            values_.resize(i);
            types_.resize(i, 0);
            formats_.resize(i, 0);
        }
    }
    void set(int i, std::string v, Oid type, int format) {
        slot(i);
        values_[i - 1] = std::move(v);
        types_[i - 1] = type;
        formats_[i - 1] = format;
    }
    void decodeBlob(int col) const;

    PgConnection& c_;
    std::string sql_;
    std::vector<std::optional<std::string>> values_;
    std::vector<Oid> types_;
    std::vector<int> formats_;
    Result result_;
    int row_ = -1;
    mutable int blobRow_ = -1, blobCol_ = -1;
    mutable std::vector<unsigned char> blob_;
};

class PgConnection : public ConnectionImpl {
public:
    PgConnection(const std::string& conninfo, const std::string& shown, int lockTimeoutMs)
        : shown_(shown) {
        const char* keys[] = {"dbname", "fallback_application_name", nullptr};
        const char* vals[] = {conninfo.c_str(), "flutterlab", nullptr};
        conn_ = PQconnectdbParams(keys, vals, 1);
        if (!conn_ || PQstatus(conn_) != CONNECTION_OK) {
            std::string why = conn_ ? PQerrorMessage(conn_) : "out of memory";
            while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
            PQfinish(conn_);
            conn_ = nullptr;
            throw DbError("cannot connect to database '" + shown_ + "': " + why);
        }
        PQsetNoticeProcessor(
            conn_, [](void*, const char*) {}, nullptr);  // NOTICEs not printed
        const char* user = PQuser(conn_);
        user_ = user ? user : "";
        try {
            // Exact doubles as text; waits for locks bounded like SQLite's busy timeout;
            // text compared byte for byte as SQLite does (the schema's columns are COLLATE "C").
            exec(("SET extra_float_digits = 3; SET lock_timeout = " +
                  std::to_string(lockTimeoutMs) + "; SET client_encoding = 'UTF8'")
                     .c_str());
            Result q(PQexec(conn_, "SELECT coalesce(string_agg(rolname, ', ' ORDER BY rolname), "
                                   "'') FROM pg_roles WHERE rolname LIKE 'flutterlab%' AND "
                                   "pg_has_role(current_user, oid, 'MEMBER')"));
            if (PQresultStatus(q.r) == PGRES_TUPLES_OK && PQntuples(q.r) == 1)
                roles_ = PQgetvalue(q.r, 0, 0);
        } catch (...) {
            PQfinish(conn_);
            conn_ = nullptr;
            throw;
        }
    }
    ~PgConnection() override { PQfinish(conn_); }
    PgConnection(const PgConnection&) = delete;
    PgConnection& operator=(const PgConnection&) = delete;

    void exec(const char* sql) override {
        Result r(PQexec(conn_, sql));
        const auto st = PQresultStatus(r.r);
        if (st != PGRES_COMMAND_OK && st != PGRES_TUPLES_OK)
            throw errorOf(shown_, "exec", r.r, conn_);
        noteChanges(r.r);
    }
    std::unique_ptr<StatementImpl> prepare(const char* sql) override {
        return std::make_unique<PgStatement>(*this, sql);
    }
    int userVersion() override { return pg::schemaVersion(*this); }
    void setUserVersion(int v) override { pg::setSchemaVersion(*this, v); }
    std::int64_t lastInsertId() override {
        Result r(PQexec(conn_, "SELECT lastval()"));
        if (PQresultStatus(r.r) != PGRES_TUPLES_OK) throw errorOf(shown_, "lastval", r.r, conn_);
        return std::stoll(PQgetvalue(r.r, 0, 0));
    }
    int changes() override { return changes_; }
    bool inTransaction() override { return PQtransactionStatus(conn_) != PQTRANS_IDLE; }
    void begin() override { exec(pg::kBeginWrite); }
    void rollbackQuietly(const char* sql) override { PQclear(PQexec(conn_, sql)); }
    std::string lastError() const override { return PQerrorMessage(conn_); }
    std::string identity() const override {
        return "pg:" + std::to_string(reinterpret_cast<std::uintptr_t>(conn_)) + "|" + shown_;
    }

    bool listen(const char* channel) override {
        exec(("LISTEN " + std::string(channel)).c_str());
        return true;
    }
    int notificationsFromOthers() override {
        if (PQconsumeInput(conn_) == 0) throw errorOf(shown_, "notifications", nullptr, conn_);
        int n = 0;
        const int self = PQbackendPID(conn_);
        while (PGnotify* note = PQnotifies(conn_)) {
            if (note->be_pid != self) ++n;
            PQfreemem(note);
        }
        return n;
    }

    bool copyRows(const char* table, const char* columns,
                  const std::vector<std::vector<CopyValue>>& rows) override;

    void serverInfo(std::string& host, std::string& port, std::string& db) const override {
        host = PQhost(conn_) ? PQhost(conn_) : "";
        port = PQport(conn_) ? PQport(conn_) : "";
        db = PQdb(conn_) ? PQdb(conn_) : "";
    }

    // A privilege refusal (SQLSTATE 42501) names the action, the user and their FlutterLab
    // roles (docs/database.md, "Roles"), read on connecting.
    DbError refusal(const std::string& sql, const PGresult* r) {
        std::string verb = sql.substr(0, sql.find_first_of(" \n("));
        for (auto& ch : verb) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
        const char* p = r ? PQresultErrorField(r, PG_DIAG_MESSAGE_PRIMARY) : nullptr;
        const std::string why = p ? p : "permission denied";
        const std::string roles = roles_.empty() ? "no FlutterLab role known" : roles_;
        return DbError("'" + shown_ + "': the server refuses " + verb + " to user " + user_ + " (" +
                           roles + "): " + why + "; ask the lab's database admin for the privilege",
                       "42501");
    }

    // The server's error for `sql` as a DbError: a privilege refusal (refusal()) or the
    // message with its SQLSTATE; `context` names the step ("step", "copy").
    DbError failureOf(const std::string& sql, const PGresult* r, const char* context) {
        const char* state = r ? PQresultErrorField(r, PG_DIAG_SQLSTATE) : nullptr;
        return state && std::string(state) == "42501" ? refusal(sql, r)
                                                      : errorOf(shown_, context, r, conn_);
    }

    PGconn* raw() const { return conn_; }
    const std::string& shown() const { return shown_; }
    void noteChanges(const PGresult* r) {
        const char* n = PQcmdTuples(const_cast<PGresult*>(r));
        changes_ = n && *n ? std::atoi(n) : 0;
    }

private:
    PGconn* conn_ = nullptr;
    std::string shown_;
    std::string user_, roles_;
    int changes_ = 0;
};

namespace {
void putBigEndian(std::string& out, std::uint64_t v, int bytes) {
    for (int k = bytes - 1; k >= 0; --k) out += static_cast<char>((v >> (8 * k)) & 0xFF);
}
}  // namespace

// COPY's binary format (PostgreSQL manual, "COPY", "Binary Format"): the 11-byte signature,
// flags and header-extension length (int32 0 each); per row an int16 field count and per field
// an int32 length and the value; the int16 -1 trailer. Large values go to the server as they
// are, without a copy into the buffer.
bool PgConnection::copyRows(const char* table, const char* columns,
                            const std::vector<std::vector<CopyValue>>& rows) {
    const std::string sql =
        std::string("COPY ") + table + "(" + columns + ") FROM STDIN (FORMAT binary)";
    Result start(PQexec(conn_, sql.c_str()));
    if (PQresultStatus(start.r) != PGRES_COPY_IN) throw failureOf(sql, start.r, "copy");
    std::string buf("PGCOPY\n\377\r\n\0", 11);
    putBigEndian(buf, 0, 4);
    putBigEndian(buf, 0, 4);
    bool sent = true;
    const auto flush = [&] {
        if (!buf.empty())
            sent = sent && PQputCopyData(conn_, buf.data(), static_cast<int>(buf.size())) == 1;
        buf.clear();
    };
    for (const auto& row : rows) {
        putBigEndian(buf, row.size(), 2);
        for (const auto& v : row) {
            if (v.kind == CopyValue::Kind::Integer) {
                putBigEndian(buf, 8, 4);
                putBigEndian(buf, static_cast<std::uint64_t>(v.integer), 8);
            } else if (v.size < 4096) {
                putBigEndian(buf, v.size, 4);
                buf.append(static_cast<const char*>(v.data), v.size);
            } else {  // straight from the caller's memory
                putBigEndian(buf, v.size, 4);
                flush();
                const char* p = static_cast<const char*>(v.data);
                for (std::size_t at = 0; at < v.size && sent; at += 1 << 20) {
                    const std::size_t n = std::min<std::size_t>(1 << 20, v.size - at);
                    sent = PQputCopyData(conn_, p + at, static_cast<int>(n)) == 1;
                }
            }
        }
    }
    putBigEndian(buf, 0xFFFF, 2);
    flush();
    const bool ended = PQputCopyEnd(conn_, sent ? nullptr : "client could not send the rows") == 1;
    std::optional<DbError> failure;  // the first error the server or libpq reports
    while (PGresult* r = PQgetResult(conn_)) {
        Result res(r);
        const auto st = PQresultStatus(r);
        if (st == PGRES_COPY_IN) {  // the end could not be sent: libpq stays in COPY
            if (!failure) failure = errorOf(shown_, "copy", nullptr, conn_);
            break;
        }
        if (st == PGRES_COMMAND_OK) {
            noteChanges(r);
        } else if (!failure) {
            failure = failureOf(sql, r, "copy");
        }
    }
    if (!failure && (!sent || !ended)) failure = errorOf(shown_, "copy", nullptr, conn_);
    if (failure) throw *failure;
    return true;
}

PgStatement::PgStatement(PgConnection& c, const char* sql) : c_(c), sql_(pg::translate(sql)) {}

bool PgStatement::step() {
    if (!result_.r) {
        std::vector<const char*> v(values_.size());
        std::vector<int> len(values_.size());
        for (size_t i = 0; i < values_.size(); ++i) {
            v[i] = values_[i] ? values_[i]->c_str() : nullptr;
            len[i] = values_[i] ? static_cast<int>(values_[i]->size()) : 0;
        }
        result_.reset(PQexecParams(c_.raw(), sql_.c_str(), static_cast<int>(values_.size()),
                                   types_.data(), v.data(), len.data(), formats_.data(), 0));
        const auto st = PQresultStatus(result_.r);
        if (st != PGRES_COMMAND_OK && st != PGRES_TUPLES_OK) {
            DbError e = c_.failureOf(sql_, result_.r, "step");
            result_.reset();
            throw e;
        }
        c_.noteChanges(result_.r);
        row_ = -1;
    }
    return ++row_ < PQntuples(result_.r);
}

double PgStatement::getDouble(int col) const {
    if (isNull(col)) return 0;
    const char* p = PQgetvalue(result_.r, row_, col);
    const size_t n = static_cast<size_t>(PQgetlength(result_.r, row_, col));
    double v = 0;
    if (std::from_chars(p, p + n, v).ec == std::errc()) return v;
    if (!std::strcmp(p, "Infinity")) return HUGE_VAL;
    if (!std::strcmp(p, "-Infinity")) return -HUGE_VAL;
    return 0;
}

std::int64_t PgStatement::getInt(int col) const {
    if (isNull(col)) return 0;
    const char* p = PQgetvalue(result_.r, row_, col);
    if (p[0] == 't' && p[1] == 0) return 1;  // a boolean expression (SQLite gives 1/0)
    if (p[0] == 'f' && p[1] == 0) return 0;
    const size_t n = static_cast<size_t>(PQgetlength(result_.r, row_, col));
    std::int64_t v = 0;
    if (std::from_chars(p, p + n, v).ec == std::errc()) return v;
    return static_cast<std::int64_t>(getDouble(col));
}

void PgStatement::decodeBlob(int col) const {
    if (blobRow_ == row_ && blobCol_ == col) return;
    blob_.clear();
    blobRow_ = row_;
    blobCol_ = col;
    if (isNull(col)) return;
    const char* p = PQgetvalue(result_.r, row_, col);
    const size_t n = static_cast<size_t>(PQgetlength(result_.r, row_, col));
    if (n >= 2 && p[0] == '\\' && p[1] == 'x') {  // bytea's hex output
        blob_.resize((n - 2) / 2);
        for (size_t i = 0; i < blob_.size(); ++i)
            blob_[i] =
                static_cast<unsigned char>(hexValue(p[2 + 2 * i]) * 16 + hexValue(p[3 + 2 * i]));
    } else {
        blob_.assign(p, p + n);
    }
}

}  // namespace

std::unique_ptr<ConnectionImpl> openPostgres(const std::string& conninfo,
                                             const std::string& shownTarget, int lockTimeoutMs) {
    return std::make_unique<PgConnection>(conninfo, shownTarget, lockTimeoutMs);
}

}  // namespace flutter::db
