#include "db/StaticTestRepository.h"

#include "core/common/Error.h"
#include "db/RepoSupport.h"
#include "db/RowVersion.h"

namespace flutter::db {

using lab::StaticTest;
using lab::StaticTestPoint;

namespace {
std::string what(const StaticTest& t) {
    return "static test '" + t.label + "' of specimen " + t.specimenCode;
}

void insertPoints(Connection& c, std::int64_t testId, const std::vector<StaticTestPoint>& pts,
                  const std::string& what) {
    Statement st(
        c,
        "INSERT INTO static_points(static_test_id, sequence, load_n, weights_kg, pointer_leading_m,"
        " pointer_trailing_m, bending_output, torsion_output, deflection_m, twist_rad, sw_version,"
        " written_at) VALUES (?,?,?,?,?,?,?,?,?,?,?,?)");
    const std::string v = softwareVersion(), t = writeTime();
    for (const auto& p : pts) {
        st.bindAll(testId, p.sequence, p.load, p.weights, p.pointerLeading, p.pointerTrailing,
                   p.bendingOutput, p.torsionOutput, p.deflection, p.twist, v, t);
        try {
            st.run();
        } catch (const DbError& e) {
            rethrowConstraint(e, what + " point sequence", std::to_string(p.sequence));
        }
    }
}

// Binds the test's columns (specimen_id, label, date, operator, load_chord_position,
// output_unit, notes, simulated, load_kind, sw_version, written_at) from parameter 1: shared
// by INSERT and UPDATE.
void bindTest(Statement& st, std::int64_t specimenId, const StaticTest& t) {
    st.bindAll(specimenId, t.label, t.date, t.operatorName, t.loadChordPosition,
               lab::toString(t.outputUnit), t.notes, t.simulated, lab::toString(t.loadKind),
               softwareVersion(), writeTime());
}
}  // namespace

std::int64_t StaticTestRepository::insert(const StaticTest& t) {
    t.validate();
    const std::int64_t sid = specimenIdOf(c_, t.specimenCode, what(t) + " specimen");
    Transaction tx(c_);
    Statement st(
        c_, "INSERT INTO static_tests(specimen_id, label, date, operator, load_chord_position, "
            "output_unit,"
            " notes, simulated, load_kind, sw_version, written_at, written_by)"
            " VALUES (?,?,?,?,?,?,?,?,?,?,?,?)");
    bindTest(st, sid, t);
    st.bind(12, c_.author());
    try {
        st.run();
    } catch (const DbError& e) {
        rethrowConstraint(e, what(t) + " label", t.label);
    }
    const std::int64_t id = c_.lastInsertId();
    insertPoints(c_, id, t.points, what(t));
    tx.commit();
    return id;
}

void StaticTestRepository::addPoints(std::int64_t testId,
                                     const std::vector<StaticTestPoint>& points) {
    auto t = find(testId);
    if (!t) throw InputError("static test id", std::to_string(testId), "is not in the database");
    t->points.insert(t->points.end(), points.begin(), points.end());
    t->validate();
    Transaction tx(c_);
    claimNextVersion(c_, "static_tests", "id", testId, 0, what(*t));  // points added, no edit
    insertPoints(c_, testId, points, what(*t));
    tx.commit();
}

std::int64_t StaticTestRepository::update(const StaticTest& t) {
    const auto old = find(t.id);
    if (!old)
        throw InputError(what(t) + " id", std::to_string(t.id),
                         "is not a static test in the database");
    checkUpdate(c_, "static test " + std::to_string(t.id), old, t,
                [](const StaticTest& x) { x.validate(); });
    if (old->specimenCode != t.specimenCode) {
        Statement st(c_, "SELECT count(*) FROM calibrations WHERE static_test_id = ?");
        st.bind(1, t.id);
        st.step();
        if (st.getInt(0) > 0)  // a calibration version is of its static test's specimen
            throw InputError(what(t) + " specimen", t.specimenCode,
                             "cannot change while calibration versions name the test");
    }
    const std::int64_t sid = specimenIdOf(c_, t.specimenCode, what(t) + " specimen");
    Transaction tx(c_);
    const std::int64_t version =
        claimNextVersion(c_, "static_tests", "id", t.id, t.rowVersion, what(*old));
    Statement st(
        c_, "UPDATE static_tests SET specimen_id = ?, label = ?, date = ?, operator = ?,"
            " load_chord_position = ?, output_unit = ?, notes = ?, simulated = ?, load_kind = ?,"
            " sw_version = ?, written_at = ? WHERE id = ?");
    bindTest(st, sid, t);
    st.bind(12, t.id);
    try {
        st.run();
    } catch (const DbError& e) {
        rethrowConstraint(e, what(t) + " label", t.label);
    }
    Statement del(c_, "DELETE FROM static_points WHERE static_test_id = ?");
    del.bind(1, t.id).run();
    insertPoints(c_, t.id, t.points, what(t));
    tx.commit();
    return version;
}

void StaticTestRepository::remove(std::int64_t id) {
    const auto t = find(id);
    if (!t)
        throw InputError("static test id", std::to_string(id),
                         "is not a static test in the database");
    const std::string deps = dependentsOf(
        c_, id,
        {{"calibration versions",
          "SELECT CAST(id AS TEXT) FROM calibrations WHERE static_test_id = ? ORDER BY id"}});
    if (!deps.empty())
        throw InputError(what(*t), std::to_string(id), "cannot be removed: used by " + deps);
    deleteRow(c_, "static_tests", id);  // points cascade
}

std::optional<std::int64_t> StaticTestRepository::findId(const std::string& code,
                                                         const std::string& label) {
    Statement st(c_, "SELECT t.id FROM static_tests t JOIN specimens s ON s.id = t.specimen_id"
                     " WHERE s.code = ? AND t.label = ?");
    st.bindAll(code, label);
    if (!st.step()) return std::nullopt;
    return st.getInt(0);
}

std::vector<StaticTest> StaticTestRepository::query(const char* where, const std::string* arg) {
    std::string sql =
        "SELECT t.id, s.code, t.label, t.date, t.operator, t.load_chord_position, t.output_unit,"
        " t.notes, t.simulated, t.load_kind, t.row_version FROM static_tests t JOIN specimens s ON "
        "s.id = "
        "t.specimen_id ";
    sql += where;
    sql += " ORDER BY s.code, t.label";
    Statement st(c_, sql.c_str());
    if (arg) st.bind(1, *arg);
    std::vector<StaticTest> v;
    while (st.step()) {
        StaticTest t;
        t.id = st.getInt(0);
        t.specimenCode = st.getText(1);
        t.label = st.getText(2);
        t.date = st.getText(3);
        t.operatorName = st.getText(4);
        t.loadChordPosition = st.getDouble(5);
        t.outputUnit = lab::outputUnitFromString(st.getText(6));
        t.notes = st.getText(7);
        t.simulated = st.getInt(8) != 0;
        t.loadKind = lab::staticLoadKindFromString(st.getText(9), what(t) + " load kind");
        t.rowVersion = st.getInt(10);
        v.push_back(t);
    }
    Statement pts(
        c_, "SELECT sequence, load_n, weights_kg, pointer_leading_m, pointer_trailing_m, "
            "bending_output,"
            " torsion_output, deflection_m, twist_rad FROM static_points WHERE static_test_id = ?"
            " ORDER BY sequence");
    for (auto& t : v) {
        pts.bind(1, t.id);
        while (pts.step()) {
            StaticTestPoint p;
            p.sequence = static_cast<int>(pts.getInt(0));
            p.load = pts.getOptDouble(1);
            p.weights = pts.getOptDouble(2);
            p.pointerLeading = pts.getOptDouble(3);
            p.pointerTrailing = pts.getOptDouble(4);
            p.bendingOutput = pts.getDouble(5);
            p.torsionOutput = pts.getDouble(6);
            p.deflection = pts.getOptDouble(7);
            p.twist = pts.getOptDouble(8);
            t.points.push_back(p);
        }
        pts.reset();
    }
    return v;
}

std::optional<StaticTest> StaticTestRepository::find(std::int64_t id) {
    const std::string s = std::to_string(id);
    auto v = query("WHERE t.id = CAST(? AS INTEGER)", &s);
    if (v.empty()) return std::nullopt;
    return v.front();
}
std::vector<StaticTest> StaticTestRepository::forSpecimen(const std::string& code) {
    return query("WHERE s.code = ?", &code);
}
std::vector<StaticTest> StaticTestRepository::all() { return query("", nullptr); }

}  // namespace flutter::db
