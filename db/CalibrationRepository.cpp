#include "db/CalibrationRepository.h"

#include "core/common/Error.h"
#include "core/io/Json.h"
#include "db/RepoSupport.h"

namespace flutter::db {

using lab::Calibration;

namespace {
// The rules of a calibration version that need the database (docs/database.md, "Validation"):
// the gauge and the static test it names, if any, exist and are of its specimen (and the gauge
// of its channel).
void checkForeign(Connection& c, const Calibration& cal, std::int64_t specimenId) {
    const std::string p =
        "calibration of specimen " + cal.specimenCode + " " + lab::toString(cal.channel) + " ";
    if (cal.gaugeId) {
        Statement st(c, "SELECT specimen_id, channel FROM strain_gauges WHERE id = ?");
        st.bind(1, cal.gaugeId);
        if (!st.step())
            throw InputError(p + "gauge id", std::to_string(cal.gaugeId),
                             "is not a strain gauge in the database");
        if (st.getInt(0) != specimenId)
            throw InputError(p + "gauge id", std::to_string(cal.gaugeId),
                             "is a gauge of specimen " + specimenCodeOf(c, st.getInt(0)));
        if (st.getText(1) != lab::toString(cal.channel))
            throw InputError(p + "gauge id", std::to_string(cal.gaugeId),
                             "is a " + st.getText(1) + " gauge");
    }
    if (cal.staticTestId) {
        Statement st(c, "SELECT specimen_id FROM static_tests WHERE id = ?");
        st.bind(1, cal.staticTestId);
        if (!st.step())
            throw InputError(p + "static test id", std::to_string(cal.staticTestId),
                             "is not a static test in the database");
        if (st.getInt(0) != specimenId)
            throw InputError(p + "static test id", std::to_string(cal.staticTestId),
                             "is a static test of specimen " + specimenCodeOf(c, st.getInt(0)));
    }
}
}  // namespace

std::int64_t CalibrationRepository::insert(const Calibration& cal) {
    cal.validate();
    const std::int64_t sid = specimenIdOf(c_, cal.specimenCode, "calibration specimen");
    checkForeign(c_, cal, sid);
    Json pts = Json::Array{};
    for (const auto& [x, y] : cal.points) pts.push(Json::Array{x, y});
    Statement st(
        c_,
        "INSERT INTO calibrations(specimen_id, channel, gauge_id, static_test_id, slope, intercept,"
        " slope_std_error, intercept_std_error, r_squared, n, residual_std_error, points_json, "
        "operator,"
        " date, superseded_by, simulated, sw_version, written_at) VALUES "
        "(?,?,?,?,?,?,?,?,?,?,?,?,?,?,NULL,?,?,?)");
    st.bindAll(sid, lab::toString(cal.channel), nullptr, nullptr, cal.slope, cal.intercept,
               cal.slopeStdError, cal.interceptStdError, cal.rSquared, cal.n, cal.residualStdError,
               pts.dump(), cal.operatorName, cal.date, cal.simulated, softwareVersion(),
               writeTime());
    st.bindId(3, cal.gaugeId).bindId(4, cal.staticTestId);
    try {
        st.run();
    } catch (const DbError& e) {
        rethrowConstraint(e, "calibration of specimen " + cal.specimenCode + " gauge/static test",
                          std::to_string(cal.gaugeId) + "/" + std::to_string(cal.staticTestId));
    }
    return c_.lastInsertId();
}

std::int64_t CalibrationRepository::supersede(std::int64_t oldId, const Calibration& next) {
    auto old = find(oldId);
    if (!old) throw InputError("calibration id", std::to_string(oldId), "is not in the database");
    if (old->supersededBy)
        throw InputError("calibration id", std::to_string(oldId),
                         "is already superseded by " + std::to_string(old->supersededBy));
    if (old->specimenCode != next.specimenCode || old->channel != next.channel)
        throw InputError(
            "superseding calibration", next.specimenCode + " " + lab::toString(next.channel),
            "must be for the same specimen and channel as version " + std::to_string(oldId));
    Transaction tx(c_);
    const std::int64_t id = insert(next);
    Statement up(
        c_,
        "UPDATE calibrations SET superseded_by = ?, sw_version = ?, written_at = ? WHERE id = ?");
    up.bindAll(id, softwareVersion(), writeTime(), oldId).run();
    tx.commit();
    return id;
}

void CalibrationRepository::remove(std::int64_t id) {
    if (!find(id)) throw InputError("calibration id", std::to_string(id), "is not in the database");
    const std::string deps = dependentsOf(
        c_, id,
        {{"runs", "SELECT 'series ' || quote(s.name) || ' run ' || r.sequence FROM runs r JOIN "
                  "test_series s"
                  " ON s.id = r.series_id WHERE r.bending_calibration_id = ?1 OR "
                  "r.torsion_calibration_id = ?1"
                  " ORDER BY s.name, r.sequence"},
         {"(it supersedes) calibration versions",
          "SELECT CAST(id AS TEXT) FROM calibrations WHERE superseded_by = ? ORDER BY id"}});
    if (!deps.empty())
        throw InputError(
            "calibration id", std::to_string(id),
            "cannot be removed (versions are immutable; only an unused one that supersedes nothing"
            " may go): " +
                deps);
    deleteRow(c_, "calibrations", id);
}

std::vector<Calibration> CalibrationRepository::query(const std::string& where,
                                                      const std::vector<std::string>& args) {
    std::string sql =
        "SELECT c.id, s.code, c.channel, c.gauge_id, c.static_test_id, c.slope, c.intercept,"
        " c.slope_std_error, c.intercept_std_error, c.r_squared, c.n, c.residual_std_error,"
        " c.points_json, c.operator, c.date, c.superseded_by, c.simulated FROM calibrations c"
        " JOIN specimens s ON s.id = c.specimen_id " +
        where + " ORDER BY c.id";
    Statement st(c_, sql.c_str());
    for (size_t i = 0; i < args.size(); ++i) st.bind(static_cast<int>(i + 1), args[i]);
    std::vector<Calibration> v;
    while (st.step()) {
        Calibration c;
        c.id = st.getInt(0);
        c.specimenCode = st.getText(1);
        c.channel = lab::gaugeChannelFromString(st.getText(2));
        c.gaugeId = st.getInt(3);
        c.staticTestId = st.getInt(4);
        c.slope = st.getDouble(5);
        c.intercept = st.getDouble(6);
        c.slopeStdError = st.getDouble(7);
        c.interceptStdError = st.getDouble(8);
        c.rSquared = st.getDouble(9);
        c.n = static_cast<int>(st.getInt(10));
        c.residualStdError = st.getDouble(11);
        const Json pts = Json::parse(st.getText(12));
        for (const auto& p : pts.asArray("calibration points"))
            c.points.emplace_back(p.asArray()[0].asNumber(), p.asArray()[1].asNumber());
        c.operatorName = st.getText(13);
        c.date = st.getText(14);
        c.supersededBy = st.getInt(15);
        c.simulated = st.getInt(16) != 0;
        v.push_back(std::move(c));
    }
    return v;
}

std::optional<Calibration> CalibrationRepository::find(std::int64_t id) {
    auto v = query("WHERE c.id = ?", {std::to_string(id)});
    if (v.empty()) return std::nullopt;
    return v.front();
}

std::optional<Calibration> CalibrationRepository::current(const std::string& code,
                                                          lab::GaugeChannel ch) {
    auto v = query("WHERE s.code = ? AND c.channel = ? AND c.superseded_by IS NULL",
                   {code, lab::toString(ch)});
    if (v.empty()) return std::nullopt;
    return v.back();
}

std::vector<Calibration> CalibrationRepository::forSpecimen(const std::string& code) {
    return query("WHERE s.code = ?", {code});
}
std::vector<Calibration> CalibrationRepository::all() { return query("", {}); }

}  // namespace flutter::db
