#include "db/MetadataRepository.h"

#include "core/common/Error.h"
#include "db/RepoSupport.h"

namespace flutter::db {

void MetadataRepository::set(const std::string& entity, std::int64_t id, const std::string& key,
                             const Json& v) {
    if (entity.empty()) throw InputError("metadata entity", "", "must not be empty");
    if (key.empty())
        throw InputError("metadata key of " + entity + " " + std::to_string(id), "",
                         "must not be empty");
    Statement st(c_, "INSERT OR REPLACE INTO metadata(entity, entity_id, key, value_json, "
                     "sw_version, written_at)"
                     " VALUES (?,?,?,?,?,?)");
    st.bindAll(entity, id, key, v.dump(), softwareVersion(), writeTime()).run();
}

std::optional<Json> MetadataRepository::get(const std::string& entity, std::int64_t id,
                                            const std::string& key) {
    Statement st(c_,
                 "SELECT value_json FROM metadata WHERE entity = ? AND entity_id = ? AND key = ?");
    st.bindAll(entity, id, key);
    if (!st.step()) return std::nullopt;
    return Json::parse(st.getText(0));
}

std::map<std::string, Json> MetadataRepository::all(const std::string& entity, std::int64_t id) {
    Statement st(
        c_, "SELECT key, value_json FROM metadata WHERE entity = ? AND entity_id = ? ORDER BY key");
    st.bindAll(entity, id);
    std::map<std::string, Json> m;
    while (st.step()) m[st.getText(0)] = Json::parse(st.getText(1));
    return m;
}

}  // namespace flutter::db
