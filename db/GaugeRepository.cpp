#include "db/GaugeRepository.h"

#include "core/common/Error.h"
#include "db/RepoSupport.h"
#include "db/RowVersion.h"

namespace flutter::db {

using lab::StrainGauge;

namespace {
// Binds the gauge's columns (specimen_id, channel, model, serial, gauge_factor, bridge_type,
// excitation_v, amplifier_gain, spanwise_position_m, location, calibration_due, sw_version,
// written_at) from parameter 1 and runs: shared by INSERT and UPDATE.
void bindAndRun(Statement& st, std::int64_t sid, const StrainGauge& g,
                std::optional<std::int64_t> id, const std::string& author = {}) {
    st.bindAll(sid, lab::toString(g.channel), g.model, g.serial, g.gaugeFactor,
               lab::toString(g.bridge), g.excitation, g.amplifierGain, g.spanwisePosition,
               g.location, g.calibrationDue, softwareVersion(), writeTime());
    if (id)
        st.bind(14, *id);  // UPDATE: the gauge's id
    else
        st.bind(14, author);  // INSERT: its author
    try {
        st.run();
    } catch (const DbError& e) {
        rethrowConstraint(e, "strain gauge of specimen " + g.specimenCode + " serial", g.serial);
    }
}
}  // namespace

std::int64_t GaugeRepository::insert(const StrainGauge& g) {
    g.validate();
    const std::int64_t sid =
        specimenIdOf(c_, g.specimenCode, "strain gauge '" + g.serial + "' specimen");
    Statement st(
        c_,
        "INSERT INTO strain_gauges(specimen_id, channel, model, serial, gauge_factor, bridge_type,"
        " excitation_v, amplifier_gain, spanwise_position_m, location, calibration_due, sw_version,"
        " written_at, written_by) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
    bindAndRun(st, sid, g, std::nullopt, c_.author());
    return c_.lastInsertId();
}

std::int64_t GaugeRepository::update(const StrainGauge& g) {
    const auto old = find(g.id);
    if (!old)
        throw InputError("strain gauge '" + g.serial + "' id", std::to_string(g.id),
                         "is not a strain gauge in the database");
    checkUpdate(c_, "strain gauge " + std::to_string(g.id), old, g,
                [](const StrainGauge& x) { x.validate(); });
    if (old->specimenCode != g.specimenCode || old->channel != g.channel) {
        Statement st(c_, "SELECT count(*) FROM calibrations WHERE gauge_id = ?");
        st.bind(1, g.id);
        st.step();
        if (st.getInt(0) > 0)  // a calibration version is of its gauge's specimen and channel
            throw InputError("strain gauge '" + g.serial + "' specimen/channel",
                             g.specimenCode + "/" + lab::toString(g.channel),
                             "cannot change while calibration versions name the gauge");
    }
    const std::int64_t sid =
        specimenIdOf(c_, g.specimenCode, "strain gauge '" + g.serial + "' specimen");
    Transaction tx(c_);
    const std::int64_t version =
        claimNextVersion(c_, "strain_gauges", "id", g.id, g.rowVersion,
                         "strain gauge '" + old->serial + "' of specimen " + old->specimenCode);
    Statement st(c_, "UPDATE strain_gauges SET specimen_id = ?, channel = ?, model = ?, serial = "
                     "?, gauge_factor = ?,"
                     " bridge_type = ?, excitation_v = ?, amplifier_gain = ?, spanwise_position_m "
                     "= ?, location = ?,"
                     " calibration_due = ?, sw_version = ?, written_at = ? WHERE id = ?");
    bindAndRun(st, sid, g, g.id);
    tx.commit();
    return version;
}

void GaugeRepository::remove(std::int64_t id) {
    const auto g = find(id);
    if (!g)
        throw InputError("strain gauge id", std::to_string(id),
                         "is not a strain gauge in the database");
    const std::string deps = dependentsOf(
        c_, id,
        {{"calibration versions",
          "SELECT CAST(id AS TEXT) FROM calibrations WHERE gauge_id = ? ORDER BY id"}});
    if (!deps.empty())
        throw InputError("strain gauge '" + g->serial + "' of specimen " + g->specimenCode,
                         std::to_string(id), "cannot be removed: used by " + deps);
    deleteRow(c_, "strain_gauges", id);
}

std::optional<StrainGauge> GaugeRepository::find(std::int64_t id) {
    const std::string key = std::to_string(id);
    auto v = query("WHERE g.id = CAST(? AS INTEGER)", &key);
    if (v.empty()) return std::nullopt;
    return v.front();
}

std::vector<StrainGauge> GaugeRepository::query(const char* where, const std::string* code) {
    std::string sql = "SELECT g.id, s.code, g.channel, g.model, g.serial, g.gauge_factor, "
                      "g.bridge_type, g.excitation_v,"
                      " g.amplifier_gain, g.spanwise_position_m, g.location, g.calibration_due, "
                      "g.row_version FROM strain_gauges g"
                      " JOIN specimens s ON s.id = g.specimen_id ";
    sql += where;
    sql += " ORDER BY s.code, g.serial";
    Statement st(c_, sql.c_str());
    if (code) st.bind(1, *code);
    std::vector<StrainGauge> v;
    while (st.step()) {
        StrainGauge g;
        g.id = st.getInt(0);
        g.specimenCode = st.getText(1);
        g.channel = lab::gaugeChannelFromString(st.getText(2));
        g.model = st.getText(3);
        g.serial = st.getText(4);
        g.gaugeFactor = st.getDouble(5);
        g.bridge = lab::bridgeTypeFromString(st.getText(6));
        g.excitation = st.getDouble(7);
        g.amplifierGain = st.getDouble(8);
        g.spanwisePosition = st.getDouble(9);
        g.location = st.getText(10);
        g.calibrationDue = st.getText(11);
        g.rowVersion = st.getInt(12);
        v.push_back(g);
    }
    return v;
}

std::vector<StrainGauge> GaugeRepository::forSpecimen(const std::string& code) {
    return query("WHERE s.code = ?", &code);
}
std::vector<StrainGauge> GaugeRepository::all() { return query("", nullptr); }

}  // namespace flutter::db
