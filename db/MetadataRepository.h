#pragma once
#include "core/io/Json.h"
#include "db/Connection.h"

#include <map>
#include <optional>
#include <string>

namespace flutter::db {

// Key/value metadata with JSON values per entity (table `metadata`), instead of ad-hoc
// columns. `entity` is a table name ("specimens", "runs", ...), `id` the row id there.
class MetadataRepository {
public:
    explicit MetadataRepository(Connection& c) : c_(c) {}
    void set(const std::string& entity, std::int64_t id, const std::string& key, const Json& value);
    std::optional<Json> get(const std::string& entity, std::int64_t id, const std::string& key);
    std::map<std::string, Json> all(const std::string& entity, std::int64_t id);

private:
    Connection& c_;
};

}  // namespace flutter::db
