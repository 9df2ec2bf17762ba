#include "db/RepoSupport.h"

#include "core/common/Error.h"

namespace flutter::db {

namespace {
thread_local std::string fixedWriteTime;  // empty: the clock
}

std::string writeTime() { return fixedWriteTime.empty() ? lab::nowIso() : fixedWriteTime; }

ScopedWriteTime::ScopedWriteTime(std::string iso) : previous_(std::move(fixedWriteTime)) {
    lab::isoTimeToSeconds(iso, "fixed write time");  // InputError when malformed
    fixedWriteTime = std::move(iso);
}
ScopedWriteTime::~ScopedWriteTime() { fixedWriteTime = std::move(previous_); }

std::int64_t specimenIdOf(Connection& c, const std::string& code, const std::string& field) {
    Statement st(c, "SELECT id FROM specimens WHERE code = ?");
    st.bind(1, code);
    if (!st.step()) throw InputError(field, code, "is not a specimen in the database");
    return st.getInt(0);
}

std::string specimenCodeOf(Connection& c, std::int64_t id) {
    Statement st(c, "SELECT code FROM specimens WHERE id = ?");
    st.bind(1, id);
    return st.step() ? st.getText(0) : std::string();
}

std::int64_t materialIdOf(Connection& c, const std::string& name, const std::string& field) {
    Statement st(c, "SELECT id FROM materials WHERE name = ?");
    st.bind(1, name);
    if (!st.step()) throw InputError(field, name, "is not a material in the database");
    return st.getInt(0);
}

void removeMetadata(Connection& c, const std::string& entity, std::int64_t id) {
    Statement st(c, "DELETE FROM metadata WHERE entity = ? AND entity_id = ?");
    st.bindAll(entity, id).run();
}

void deleteRow(Connection& c, const char* table, std::int64_t id) {
    Transaction tx(c);
    Statement del(c, (std::string("DELETE FROM ") + table + " WHERE id = ?").c_str());
    del.bind(1, id).run();
    removeMetadata(c, table, id);
    tx.commit();
}

std::string dependentsOf(Connection& c, std::int64_t id,
                         const std::vector<std::pair<std::string, std::string>>& queries) {
    std::string out;
    for (const auto& [label, sql] : queries) {
        Statement st(c, sql.c_str());
        st.bind(1, id);
        std::string names;
        int n = 0;
        while (st.step()) {
            if (n < 10) names += (n ? ", " : "") + st.getText(0);
            ++n;
        }
        if (n > 10) names += ", ... (" + std::to_string(n) + " in all)";
        if (n) out += (out.empty() ? "" : "; ") + label + " " + names;
    }
    return out;
}

void rethrowConstraint(const DbError& e, const std::string& field, const std::string& value) {
    const std::string w = e.what();
    if (w.find("UNIQUE") != std::string::npos)
        throw InputError(field, value, "already exists in the database");
    if (w.find("constraint") != std::string::npos || w.find("immutable") != std::string::npos)
        throw InputError(field, value, "violates a database rule: " + w);
    throw e;
}

}  // namespace flutter::db
