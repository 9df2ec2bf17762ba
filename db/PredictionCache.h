#pragma once
#include "core/io/Json.h"
#include "db/Connection.h"

#include <optional>
#include <string>

namespace flutter::db {

// Cached analysis results keyed by a hash of their inputs (table `predictions`). The key is
// the FNV-1a 64-bit hash of the canonical JSON text of the inputs plus the software version,
// so a new program version never reuses an old result.
class PredictionCache {
public:
    explicit PredictionCache(Connection& c) : c_(c) {}
    static std::string keyOf(const std::string& kind, const Json& inputs);
    // Stores (or replaces: a cache, not a measurement) the result for these inputs.
    void put(const std::string& kind, const Json& inputs, const Json& result);
    std::optional<Json> get(const std::string& kind, const Json& inputs);

private:
    Connection& c_;
};

}  // namespace flutter::db
