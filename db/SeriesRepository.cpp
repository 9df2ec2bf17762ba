#include "db/SeriesRepository.h"

#include "core/common/Error.h"
#include "db/RepoSupport.h"
#include "db/RowVersion.h"

namespace flutter::db {

using lab::TestSeries;

namespace {
// Binds (name, specimen_id, kind, tunnel, date, operator, model_options_json,
// notes, simulated, sw_version, written_at) from parameter 1, shared by INSERT and UPDATE, and
// runs.
void bindAndRun(Connection& c, Statement& st, const TestSeries& s) {
    const std::int64_t sid =
        s.specimenCode.empty()
            ? 0
            : specimenIdOf(c, s.specimenCode, "series '" + s.name + "' specimen");
    st.bindAll(s.name, nullptr, lab::toString(s.kind), s.tunnel, s.date, s.operatorName,
               s.modelOptionsJson, s.notes, s.simulated, softwareVersion(), writeTime());
    st.bindId(2, sid);
    try {
        st.run();
    } catch (const DbError& e) {
        rethrowConstraint(e, "series name", s.name);
    }
}
}  // namespace

std::int64_t SeriesRepository::insert(const TestSeries& s) {
    Statement st(c_, "INSERT INTO test_series(name, specimen_id, kind, tunnel, date, operator, "
                     "model_options_json,"
                     " notes, simulated, sw_version, written_at, written_by)"
                     " VALUES (?,?,?,?,?,?,?,?,?,?,?,?)");
    s.validate();
    st.bind(12, c_.author());
    bindAndRun(c_, st, s);
    return c_.lastInsertId();
}

std::int64_t SeriesRepository::update(const TestSeries& s) {
    const auto old = find(s.id);
    if (!old)
        throw InputError("series '" + s.name + "' id", std::to_string(s.id),
                         "is not a series in the database");
    checkUpdate(c_, "series " + std::to_string(s.id), old, s,
                [](const TestSeries& x) { x.validate(); });
    if (old->specimenCode != s.specimenCode) {  // its runs were recorded on the old specimen
        Statement st(c_, "SELECT count(*) FROM runs WHERE series_id = ?");
        st.bind(1, s.id);
        st.step();
        if (st.getInt(0) > 0)
            throw InputError("series '" + s.name + "' specimen", s.specimenCode,
                             "cannot change while the series has runs (recorded on specimen " +
                                 (old->specimenCode.empty() ? "(none)" : old->specimenCode) + ")");
    }
    Transaction t(c_);
    const std::int64_t version =
        claimNextVersion(c_, "test_series", "id", s.id, s.rowVersion, "series '" + old->name + "'");
    Statement st(c_, "UPDATE test_series SET name = ?, specimen_id = ?, kind = ?, tunnel = ?, date "
                     "= ?, operator = ?,"
                     " model_options_json = ?, notes = ?, simulated = ?, sw_version = ?, "
                     "written_at = ? WHERE id = ?");
    st.bind(12, s.id);
    bindAndRun(c_, st, s);
    t.commit();
    return version;
}

void SeriesRepository::remove(std::int64_t id) {
    const auto s = find(id);
    if (!s) throw InputError("series id", std::to_string(id), "is not a series in the database");
    const std::string deps = dependentsOf(
        c_, id,
        {{"runs", "SELECT CAST(sequence AS TEXT) FROM runs WHERE series_id = ? ORDER BY sequence"},
         {"airfoil frames",
          "SELECT quote(name) FROM airfoil_frames WHERE series_id = ? ORDER BY name"},
         {"coefficient sets",
          "SELECT quote(name) FROM coefficient_sets WHERE series_id = ? ORDER BY name"}});
    if (!deps.empty())
        throw InputError("series '" + s->name + "'", std::to_string(id),
                         "cannot be removed: used by " + deps);
    deleteRow(c_, "test_series", id);
}

std::vector<TestSeries> SeriesRepository::query(const char* where, const std::string* arg) {
    std::string sql =
        "SELECT t.id, t.name, coalesce(s.code, ''), t.kind, t.tunnel, t.date, t.operator,"
        " t.model_options_json, t.notes, t.simulated, t.row_version FROM test_series t LEFT JOIN "
        "specimens s ON "
        "s.id = t.specimen_id ";
    sql += where;
    sql += " ORDER BY t.id";
    Statement st(c_, sql.c_str());
    if (arg) st.bind(1, *arg);
    std::vector<TestSeries> v;
    while (st.step()) {
        TestSeries s;
        s.id = st.getInt(0);
        s.name = st.getText(1);
        s.specimenCode = st.getText(2);
        s.kind = lab::seriesKindFromString(st.getText(3));
        s.tunnel = st.getText(4);
        s.date = st.getText(5);
        s.operatorName = st.getText(6);
        s.modelOptionsJson = st.getText(7);
        s.notes = st.getText(8);
        s.simulated = st.getInt(9) != 0;
        s.rowVersion = st.getInt(10);
        v.push_back(s);
    }
    return v;
}

std::optional<TestSeries> SeriesRepository::find(const std::string& name) {
    auto v = query("WHERE t.name = ?", &name);
    if (v.empty()) return std::nullopt;
    return v.front();
}
std::optional<TestSeries> SeriesRepository::find(std::int64_t id) {
    const std::string s = std::to_string(id);
    auto v = query("WHERE t.id = CAST(? AS INTEGER)", &s);
    if (v.empty()) return std::nullopt;
    return v.front();
}
std::vector<TestSeries> SeriesRepository::forSpecimen(const std::string& code) {
    return query("WHERE s.code = ?", &code);
}
std::vector<TestSeries> SeriesRepository::all() { return query("", nullptr); }

}  // namespace flutter::db
