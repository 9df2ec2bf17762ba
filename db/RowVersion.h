#pragma once
// Row versions and their authors (schema 7; docs/database.md, "Several writers"): every record
// an editor changes carries the version of its last write (1 when first written, one more with
// each update) and who wrote it. An update names the version it edited; when another station
// has written the record since, the update is refused with who did and when, and nothing is
// written — never silently overwritten.
#include "db/Connection.h"

#include <cstdint>
#include <optional>
#include <string>

namespace flutter::db {

struct RowStamp {
    std::int64_t version = 0;
    std::string author;     // written_by: stationAuthor() of the last writer
    std::string writtenAt;  // UTC, ISO 8601
};

// An edit of a version that is no longer the stored one.
class ConflictError : public DbError {
public:
    ConflictError(const std::string& record, std::int64_t editedVersion, RowStamp stored);
    const std::string& record() const { return record_; }
    std::int64_t editedVersion() const { return edited_; }
    const RowStamp& stored() const { return stored_; }

private:
    std::string record_;
    std::int64_t edited_;
    RowStamp stored_;
};

// The stamp of the row of `table` whose `keyColumn` is `key`; nullopt when there is none.
// `table` and `keyColumn` are fixed names (kVersionedTables), never user text.
std::optional<RowStamp> rowStamp(Connection& c, const char* table, const char* keyColumn,
                                 std::int64_t key);
std::optional<RowStamp> rowStamp(Connection& c, const char* table, const char* keyColumn,
                                 const std::string& key);

// Claims the next version of that row for this connection's write (call it inside the
// update's transaction, before writing the fields): the stored version must be `edited`, the
// version the editor read (0: a record not read from the database, claimed without checking).
// Stamps the connection's author. Throws ConflictError when the stored version differs, naming
// `record` ("series 'S-1'"), its author and time; InputError when the row does not exist.
// Returns the new version.
std::int64_t claimNextVersion(Connection& c, const char* table, const char* keyColumn,
                              std::int64_t key, std::int64_t edited, const std::string& record);
std::int64_t claimNextVersion(Connection& c, const char* table, const char* keyColumn,
                              const std::string& key, std::int64_t edited,
                              const std::string& record);

}  // namespace flutter::db
