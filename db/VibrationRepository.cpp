#include "db/VibrationRepository.h"

#include "core/common/Error.h"
#include "db/RepoSupport.h"
#include "db/RowVersion.h"

namespace flutter::db {

using lab::VibrationTest;

namespace {
std::string what(const VibrationTest& t) {
    return "vibration test " + std::to_string(t.id) + " of specimen " + t.specimenCode;
}
}  // namespace

void VibrationRepository::insertModes(std::int64_t id, const VibrationTest& t) {
    const std::string v = softwareVersion(), w = writeTime();
    Statement mode(c_,
                   "INSERT INTO vibration_modes(vibration_test_id, sequence, label, frequency_hz,"
                   " damping_ratio, sw_version, written_at) VALUES (?,?,?,?,?,?,?)");
    Statement node(
        c_, "INSERT INTO node_line_points(mode_id, sequence, spanwise_m, chordwise_m, sw_version,"
            " written_at) VALUES (?,?,?,?,?,?)");
    Statement shape(
        c_, "INSERT INTO vibration_mode_points(mode_id, sequence, x_m, y_m, amplitude, sw_version,"
            " written_at) VALUES (?,?,?,?,?,?,?)");
    for (size_t i = 0; i < t.modes.size(); ++i) {
        const auto& m = t.modes[i];
        mode.bindAll(id, static_cast<int>(i), m.label, m.frequency, m.dampingRatio, v, w).run();
        const std::int64_t mid = c_.lastInsertId();
        for (size_t k = 0; k < m.nodeLine.size(); ++k)
            node.bindAll(mid, static_cast<int>(k), m.nodeLine[k].spanwise, m.nodeLine[k].chordwise,
                         v, w)
                .run();
        for (size_t k = 0; k < m.shapePoints.size(); ++k) {
            const auto& p = m.shapePoints[k];
            shape.bindAll(mid, static_cast<int>(k), p.x, p.y, p.amplitude, v, w).run();
        }
    }
}

std::int64_t VibrationRepository::insert(const VibrationTest& t) {
    t.validate();
    const std::int64_t sid = specimenIdOf(c_, t.specimenCode, "vibration test specimen");
    Transaction tx(c_);
    Statement st(
        c_, "INSERT INTO vibration_tests(specimen_id, method, date, operator, notes, simulated,"
            " sw_version, written_at, written_by) VALUES (?,?,?,?,?,?,?,?,?)");
    st.bindAll(sid, lab::toString(t.method), t.date, t.operatorName, t.notes, t.simulated,
               softwareVersion(), writeTime(), c_.author())
        .run();
    const std::int64_t id = c_.lastInsertId();
    insertModes(id, t);
    tx.commit();
    return id;
}

std::int64_t VibrationRepository::update(const VibrationTest& t) {
    const auto old = find(t.id);
    checkUpdate(c_, "vibration test " + std::to_string(t.id), old, t,
                [](const VibrationTest& x) { x.validate(); });
    if (!old)
        throw InputError(what(t) + " id", std::to_string(t.id),
                         "is not a vibration test in the database");
    const std::int64_t sid = specimenIdOf(c_, t.specimenCode, what(t) + " specimen");
    Transaction tx(c_);
    const std::int64_t version =
        claimNextVersion(c_, "vibration_tests", "id", t.id, t.rowVersion, what(*old));
    Statement st(
        c_,
        "UPDATE vibration_tests SET specimen_id = ?, method = ?, date = ?, operator = ?, notes = ?,"
        " simulated = ?, sw_version = ?, written_at = ? WHERE id = ?");
    st.bindAll(sid, lab::toString(t.method), t.date, t.operatorName, t.notes, t.simulated,
               softwareVersion(), writeTime(), t.id)
        .run();
    Statement del(
        c_,
        "DELETE FROM vibration_modes WHERE vibration_test_id = ?");  // node/shape points cascade
    del.bind(1, t.id).run();
    insertModes(t.id, t);
    tx.commit();
    return version;
}

void VibrationRepository::remove(std::int64_t id) {
    if (!find(id))
        throw InputError("vibration test id", std::to_string(id),
                         "is not a vibration test in the database");
    deleteRow(c_, "vibration_tests", id);  // modes, node and shape points cascade
}

std::vector<VibrationTest> VibrationRepository::query(const char* where, const std::string* arg) {
    std::vector<VibrationTest> out;
    std::string sql = "SELECT t.id, s.code, t.method, t.date, t.operator, t.notes, t.simulated, "
                      "t.row_version FROM vibration_tests t"
                      " JOIN specimens s ON s.id = t.specimen_id ";
    sql += where;
    sql += " ORDER BY t.id";
    Statement st(c_, sql.c_str());
    if (arg) st.bind(1, *arg);
    while (st.step()) {
        VibrationTest t;
        t.id = st.getInt(0);
        t.specimenCode = st.getText(1);
        t.method = lab::vibrationMethodFromString(st.getText(2));
        t.date = st.getText(3);
        t.operatorName = st.getText(4);
        t.notes = st.getText(5);
        t.simulated = st.getInt(6) != 0;
        t.rowVersion = st.getInt(7);
        out.push_back(t);
    }
    Statement modes(c_, "SELECT id, label, frequency_hz, damping_ratio FROM vibration_modes"
                        " WHERE vibration_test_id = ? ORDER BY sequence");
    Statement nodes(
        c_,
        "SELECT spanwise_m, chordwise_m FROM node_line_points WHERE mode_id = ? ORDER BY sequence");
    Statement shape(c_, "SELECT x_m, y_m, amplitude FROM vibration_mode_points WHERE mode_id = ? "
                        "ORDER BY sequence");
    for (auto& t : out) {
        modes.bind(1, t.id);
        while (modes.step()) {
            lab::VibrationMode m;
            m.label = modes.getText(1);
            m.frequency = modes.getDouble(2);
            m.dampingRatio = modes.getOptDouble(3);
            nodes.bind(1, modes.getInt(0));
            while (nodes.step()) m.nodeLine.push_back({nodes.getDouble(0), nodes.getDouble(1)});
            nodes.reset();
            shape.bind(1, modes.getInt(0));
            while (shape.step())
                m.shapePoints.push_back(
                    {shape.getDouble(0), shape.getDouble(1), shape.getDouble(2)});
            shape.reset();
            t.modes.push_back(m);
        }
        modes.reset();
    }
    return out;
}

std::optional<VibrationTest> VibrationRepository::find(std::int64_t id) {
    const std::string s = std::to_string(id);
    auto v = query("WHERE t.id = CAST(? AS INTEGER)", &s);
    if (v.empty()) return std::nullopt;
    return v.front();
}
std::vector<VibrationTest> VibrationRepository::forSpecimen(const std::string& code) {
    return query("WHERE s.code = ?", &code);
}
std::vector<VibrationTest> VibrationRepository::all() { return query("", nullptr); }

}  // namespace flutter::db
