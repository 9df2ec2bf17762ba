#include "db/RowVersion.h"

#include "core/common/Error.h"
#include "db/RepoSupport.h"

namespace flutter::db {

ConflictError::ConflictError(const std::string& record, std::int64_t editedVersion, RowStamp stored)
    : DbError(record + " was changed by " +
              (stored.author.empty() ? std::string("an earlier FlutterLab (no author recorded)")
                                     : stored.author) +
              " at " + stored.writtenAt + " after you read it (stored version " +
              std::to_string(stored.version) + ", you edited version " +
              std::to_string(editedVersion) +
              "); nothing was saved: reload it and make your change again"),
      record_(record), edited_(editedVersion), stored_(std::move(stored)) {}

namespace {
template <class Key>
std::optional<RowStamp> stampOf(Connection& c, const char* table, const char* keyColumn,
                                const Key& key) {
    Statement st(c, ("SELECT row_version, written_by, written_at FROM " + std::string(table) +
                     " WHERE " + keyColumn + " = ?")
                        .c_str());  // fixed names
    st.bind(1, key);
    if (!st.step()) return std::nullopt;
    return RowStamp{st.getInt(0), st.getText(1), st.getText(2)};
}

template <class Key>
std::int64_t claim(Connection& c, const char* table, const char* keyColumn, const Key& key,
                   std::int64_t edited, const std::string& record) {
    std::string sql = "UPDATE " + std::string(table) +
                      " SET row_version = row_version + 1, written_by = ?, written_at = ? WHERE " +
                      keyColumn + " = ?";
    if (edited != 0) sql += " AND row_version = ?";
    Statement st(c, sql.c_str());  // fixed names
    st.bind(1, c.author());
    st.bind(2, writeTime());
    st.bind(3, key);
    if (edited != 0) st.bind(4, edited);
    st.run();
    const bool claimed = c.changes() > 0;
    const auto now = stampOf(c, table, keyColumn, key);
    if (!now) throw InputError(record, "", "is not in the database (removed meanwhile?)");
    if (!claimed) throw ConflictError(record, edited, *now);
    return now->version;
}
}  // namespace

std::optional<RowStamp> rowStamp(Connection& c, const char* table, const char* keyColumn,
                                 std::int64_t key) {
    return stampOf(c, table, keyColumn, key);
}
std::optional<RowStamp> rowStamp(Connection& c, const char* table, const char* keyColumn,
                                 const std::string& key) {
    return stampOf(c, table, keyColumn, key);
}

std::int64_t claimNextVersion(Connection& c, const char* table, const char* keyColumn,
                              std::int64_t key, std::int64_t edited, const std::string& record) {
    return claim(c, table, keyColumn, key, edited, record);
}
std::int64_t claimNextVersion(Connection& c, const char* table, const char* keyColumn,
                              const std::string& key, std::int64_t edited,
                              const std::string& record) {
    return claim(c, table, keyColumn, key, edited, record);
}

}  // namespace flutter::db
