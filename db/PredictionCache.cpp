#include "db/PredictionCache.h"

#include "db/RepoSupport.h"

#include <cstdio>

namespace flutter::db {

std::string PredictionCache::keyOf(const std::string& kind, const Json& inputs) {
    const std::string text = kind + '\n' + softwareVersion() + '\n' + inputs.dump();
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a 64
    for (unsigned char ch : text) {
        h ^= ch;
        h *= 1099511628211ull;
    }
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

void PredictionCache::put(const std::string& kind, const Json& inputs, const Json& result) {
    Statement st(
        c_,
        "INSERT OR REPLACE INTO predictions(input_hash, kind, inputs_json, result_json, sw_version,"
        " written_at) VALUES (?,?,?,?,?,?)");
    st.bindAll(keyOf(kind, inputs), kind, inputs.dump(), result.dump(), softwareVersion(),
               writeTime())
        .run();
}

std::optional<Json> PredictionCache::get(const std::string& kind, const Json& inputs) {
    Statement st(
        c_, "SELECT inputs_json, result_json FROM predictions WHERE input_hash = ? AND kind = ?");
    st.bindAll(keyOf(kind, inputs), kind);
    if (!st.step()) return std::nullopt;
    if (st.getText(0) != inputs.dump()) return std::nullopt;  // hash collision: not ours
    return Json::parse(st.getText(1));
}

}  // namespace flutter::db
