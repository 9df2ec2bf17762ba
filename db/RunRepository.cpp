#include "db/RunRepository.h"

#include "core/common/Error.h"
#include "db/RepoSupport.h"
#include "db/RowVersion.h"

#include <cerrno>
#include <csignal>
#include <unistd.h>

namespace flutter::db {

using lab::WindTunnelRun;

std::string processOwner() {
    char host[256] = {};
    if (::gethostname(host, sizeof host - 1) != 0) host[0] = 0;
    return std::string(host) + ":" + std::to_string(::getpid());
}

bool ownerAlive(const std::string& owner) {
    if (owner.empty()) return false;  // written by version <= 2: nobody owns it
    const auto colon = owner.rfind(':');
    if (colon == std::string::npos) return false;
    const std::string self = processOwner();
    if (owner.substr(0, colon) != self.substr(0, self.rfind(':')))
        return true;  // another host: its processes cannot be seen from here, so assume alive
    long pid = 0;
    try {
        pid = std::stol(owner.substr(colon + 1));
    } catch (...) {
        return false;
    }
    if (pid <= 0) return false;
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

bool ownerStopped(const std::string& owner, const std::string& lastBeat, double now) {
    if (owner.empty()) return true;             // written before owners were recorded
    if (owner == processOwner()) return false;  // this process: alive, whatever its beats
    if (!ownerAlive(owner)) return true;        // a process of this host that has ended
    // No beat recorded: stored by a program before schema 7, which does not beat; the rule of
    // then holds (a live process of this host, or any process of another host, keeps it).
    if (lastBeat.empty()) return false;
    try {
        return now - lab::isoTimeToSeconds(lastBeat, "heartbeat") > kHeartbeatTimeoutSeconds;
    } catch (const InputError&) {
        return false;  // unreadable: no evidence that the owner stopped
    }
}

namespace {
// Column list shared by INSERT, UPDATE and SELECT (same order as bindRun/readRun).
const char* const kCols[] = {"started_at",
                             "ended_at",
                             "status",
                             "abort_reason",
                             "velocity_mps",
                             "manometer_reading",
                             "manometer_unit",
                             "air_temperature_k",
                             "air_pressure_pa",
                             "air_density_kg_m3",
                             "root_angle_rad",
                             "output_unit",
                             "zero_bending_before",
                             "zero_torsion_before",
                             "zero_bending_after",
                             "zero_torsion_after",
                             "mean_bending",
                             "mean_torsion",
                             "osc_bending",
                             "osc_torsion",
                             "tip_deflection_mean_m",
                             "tip_deflection_amplitude_m",
                             "tip_twist_mean_rad",
                             "tip_twist_amplitude_rad",
                             "flutter_observed",
                             "divergence_observed",
                             "frequency_hz",
                             "simulated",
                             "owner",
                             "bending_calibration_id",
                             "torsion_calibration_id",
                             "notes",
                             "sw_version",
                             "written_at",
                             "written_by",
                             "heartbeat_at"};
constexpr int kNCols = sizeof kCols / sizeof kCols[0];

// Who owns a running run and its last heartbeat, as bindRun writes them.
struct Ownership {
    std::string owner, heartbeat;
};
// A run stored running gets this process as its owner and its first heartbeat, on the real
// clock (never a ScopedWriteTime's); a run that is not running has neither.
Ownership newOwnership(const WindTunnelRun& r) {
    if (r.status != lab::RunStatus::Running) return {};
    return {processOwner(), lab::nowIso()};
}

// Binds kCols starting at parameter `first`.
void bindRun(Statement& st, int first, const WindTunnelRun& r, const std::string& author,
             const Ownership& own) {
    int i = first;
    auto b = [&](const auto& v) { st.bind(i++, v); };
    b(r.startedAt);
    b(r.endedAt);
    b(lab::toString(r.status));
    b(r.abortReason);
    b(r.velocity);
    b(r.manometerReading);
    b(r.manometerUnit);
    b(r.airTemperature);
    b(r.airPressure);
    b(r.airDensity);
    b(r.rootAngle);
    b(lab::toString(r.outputUnit));
    for (const auto* v :
         {&r.zeroBendingBefore, &r.zeroTorsionBefore, &r.zeroBendingAfter, &r.zeroTorsionAfter,
          &r.meanBending, &r.meanTorsion, &r.oscBending, &r.oscTorsion, &r.tipDeflectionMean,
          &r.tipDeflectionAmplitude, &r.tipTwistMean, &r.tipTwistAmplitude})
        b(*v);
    b(r.flutterObserved);
    b(r.divergenceObserved);
    b(r.frequency);
    b(r.simulated);
    b(own.owner);
    st.bindId(i++, r.bendingCalibrationId);
    st.bindId(i++, r.torsionCalibrationId);
    b(r.notes);
    b(softwareVersion());
    b(writeTime());
    b(author);
    b(own.heartbeat);
}

WindTunnelRun readRun(const Statement& st) {
    WindTunnelRun r;
    r.id = st.getInt(0);
    r.seriesId = st.getInt(1);
    r.sequence = static_cast<int>(st.getInt(2));
    int i = 3;
    r.startedAt = st.getText(i++);
    r.endedAt = st.getText(i++);
    r.status = lab::runStatusFromString(st.getText(i++));
    r.abortReason = st.getText(i++);
    r.velocity = st.getDouble(i++);
    r.manometerReading = st.getOptDouble(i++);
    r.manometerUnit = st.getText(i++);
    r.airTemperature = st.getOptDouble(i++);
    r.airPressure = st.getOptDouble(i++);
    r.airDensity = st.getOptDouble(i++);
    r.rootAngle = st.getDouble(i++);
    r.outputUnit = lab::outputUnitFromString(st.getText(i++));
    for (auto* v :
         {&r.zeroBendingBefore, &r.zeroTorsionBefore, &r.zeroBendingAfter, &r.zeroTorsionAfter,
          &r.meanBending, &r.meanTorsion, &r.oscBending, &r.oscTorsion, &r.tipDeflectionMean,
          &r.tipDeflectionAmplitude, &r.tipTwistMean, &r.tipTwistAmplitude})
        *v = st.getOptDouble(i++);
    r.flutterObserved = st.getInt(i++) != 0;
    r.divergenceObserved = st.getInt(i++) != 0;
    r.frequency = st.getOptDouble(i++);
    r.simulated = st.getInt(i++) != 0;
    ++i;  // owner: read by abortInterrupted only
    r.bendingCalibrationId = st.getInt(i++);
    r.torsionCalibrationId = st.getInt(i++);
    r.notes = st.getText(i++);
    i += 4;  // sw_version, written_at, written_by, heartbeat_at
    r.rowVersion = st.getInt(i);
    return r;
}

// The rules of a run that need the database (docs/database.md, "Validation"): its series
// exists; the specimen its source names, if any, is the series' specimen; each calibration
// version it names exists, is of its channel and of the series' specimen.
void checkForeign(Connection& c, const WindTunnelRun& r) {
    const std::string p = "run " + std::to_string(r.sequence) + " ";
    Statement se(c, "SELECT t.name, coalesce(s.code, '') FROM test_series t"
                    " LEFT JOIN specimens s ON s.id = t.specimen_id WHERE t.id = ?");
    se.bind(1, r.seriesId);
    if (!se.step())
        throw InputError(p + "series id", std::to_string(r.seriesId),
                         "is not a series in the database");
    const std::string series = se.getText(0), code = se.getText(1);
    const std::string q = p + "of series '" + series + "' ";
    if (!r.specimenCode.empty() && r.specimenCode != code)
        throw InputError(q + "specimen", r.specimenCode,
                         "must be the series' specimen (" + (code.empty() ? "none" : code) + ")");
    for (auto [ch, id] : {std::pair<lab::GaugeChannel, std::int64_t>{lab::GaugeChannel::Bending,
                                                                     r.bendingCalibrationId},
                          {lab::GaugeChannel::Torsion, r.torsionCalibrationId}}) {
        if (id == 0) continue;
        const std::string f = q + lab::toString(ch) + " calibration id";
        Statement st(c, "SELECT s.code, c.channel FROM calibrations c"
                        " JOIN specimens s ON s.id = c.specimen_id WHERE c.id = ?");
        st.bind(1, id);
        if (!st.step())
            throw InputError(f, std::to_string(id), "is not a calibration in the database");
        if (st.getText(1) != lab::toString(ch))
            throw InputError(f, std::to_string(id),
                             "is a " + st.getText(1) + " calibration, not a " + lab::toString(ch) +
                                 " one");
        if (st.getText(0) != code)
            throw InputError(f, std::to_string(id),
                             "is a calibration of specimen " + st.getText(0) +
                                 ", not of the series' specimen " +
                                 (code.empty() ? "(none)" : code));
    }
}

std::string joined(const char* sep, bool assign) {
    std::string s;
    for (int k = 0; k < kNCols; ++k)
        s += (k ? sep : "") + std::string(kCols[k]) + (assign ? " = ?" : "");
    return s;
}
}  // namespace

RunRepository::RunRepository(Connection& c) : c_(c) {}
RunRepository::~RunRepository() = default;

std::int64_t RunRepository::insert(const WindTunnelRun& r, bool checkSequence) {
    Transaction tx(c_);
    checkForeign(c_, r);
    if (checkSequence) {
        auto runs = forSeries(r.seriesId);
        runs.push_back(r);
        lab::validateRunSequence(runs);
    } else {
        r.validate();
    }
    static const std::string sql = "INSERT INTO runs(series_id, sequence, " + joined(", ", false) +
                                   ") VALUES (?, ?" +
                                   [] {
                                       std::string q;
                                       for (int k = 0; k < kNCols; ++k) q += ", ?";
                                       return q;
                                   }() +
                                   ")";
    if (!insert_) insert_ = std::make_unique<Statement>(c_, sql.c_str());
    Statement& st = *insert_;
    st.bind(1, r.seriesId).bind(2, r.sequence);
    bindRun(st, 3, r, c_.author(), newOwnership(r));
    try {
        st.run();
    } catch (const DbError& e) {
        rethrowConstraint(
            e, "run " + std::to_string(r.sequence) + " of series id " + std::to_string(r.seriesId),
            std::to_string(r.sequence));
    }
    const std::int64_t id = c_.lastInsertId();
    tx.commit();
    return id;
}

std::int64_t RunRepository::update(const WindTunnelRun& r) {
    Transaction tx(c_);
    const auto runs = forSeries(r.seriesId);
    std::optional<WindTunnelRun> old;
    for (const auto& x : runs)
        if (x.id == r.id) old = x;
    if (!old)
        throw InputError("run id", std::to_string(r.id),
                         "is not a run of series id " + std::to_string(r.seriesId));
    checkUpdate(c_, "run " + std::to_string(r.id), old, r, [&](const WindTunnelRun& version) {
        checkForeign(c_, version);
        auto all = runs;
        for (auto& x : all)
            if (x.id == version.id) x = version;
        lab::validateRunSequence(all);
    });
    const std::int64_t version = claimNextVersion(
        c_, "runs", "id", r.id, r.rowVersion,
        "run " + std::to_string(old->sequence) + " of series id " + std::to_string(r.seriesId));
    // A run that stays running keeps its owner and heartbeat: a correction by another station
    // does not take the run over from the station recording it.
    Ownership own = newOwnership(r);
    if (old->status == lab::RunStatus::Running && r.status == lab::RunStatus::Running) {
        Statement o(c_, "SELECT owner, heartbeat_at FROM runs WHERE id = ?");
        o.bind(1, r.id);
        if (o.step()) own = {o.getText(0), o.getText(1)};
    }
    static const std::string sql = "UPDATE runs SET " + joined(", ", true) + " WHERE id = ?";
    Statement st(c_, sql.c_str());
    bindRun(st, 1, r, c_.author(), own);
    st.bind(kNCols + 1, r.id);
    st.run();
    tx.commit();
    return version;
}

void RunRepository::checkRules(const WindTunnelRun& r) { checkForeign(c_, r); }

std::vector<WindTunnelRun> RunRepository::query(const char* where, std::int64_t arg) {
    std::string sql = "SELECT id, series_id, sequence, " + joined(", ", false) +
                      ", row_version FROM runs " + where + " ORDER BY sequence";
    Statement st(c_, sql.c_str());
    st.bind(1, arg);
    std::vector<WindTunnelRun> v;
    while (st.step()) v.push_back(readRun(st));
    return v;
}

std::optional<WindTunnelRun> RunRepository::find(std::int64_t id) {
    auto v = query("WHERE id = ?", id);
    if (v.empty()) return std::nullopt;
    return v.front();
}

std::vector<WindTunnelRun> RunRepository::forSeries(std::int64_t seriesId) {
    return query("WHERE series_id = ?", seriesId);
}

int RunRepository::abortInterrupted(std::vector<std::int64_t>* ids) {
    std::vector<std::pair<std::int64_t, std::string>> dead;  // id, the heartbeat seen
    const double now = lab::isoTimeToSeconds(lab::nowIso(), "now");
    {
        Statement st(c_, "SELECT id, owner, heartbeat_at FROM runs WHERE status = 'running'");
        while (st.step())
            if (ownerStopped(st.getText(1), st.getText(2), now))
                dead.emplace_back(st.getInt(0), st.getText(2));
    }
    if (dead.empty()) return 0;  // the usual case: no write at all
    try {
        Transaction tx(c_);
        // Only a run whose heartbeat is still the one seen: an owner that beat meanwhile keeps it.
        Statement st(c_, "UPDATE runs SET status = 'aborted', abort_reason = 'interrupted', owner "
                         "= '', heartbeat_at = '', sw_version = ?, written_at = ?, written_by = ?,"
                         " row_version = row_version + 1"
                         " WHERE id = ? AND status = 'running' AND heartbeat_at = ?");
        std::vector<std::int64_t> done;
        for (const auto& [id, beat] : dead) {
            st.bindAll(softwareVersion(), writeTime(), c_.author(), id, beat).run();
            if (c_.changes() > 0) done.push_back(id);
        }
        tx.commit();
        if (ids) ids->insert(ids->end(), done.begin(), done.end());
        return static_cast<int>(done.size());
    } catch (const DbError& e) {
        // A station that may not write runs (an analyst's) leaves them to one that may.
        if (e.sqlState() == "42501") return 0;
        throw;
    }
}

int RunRepository::beat(const std::string& owner) {
    {
        Statement any(c_, "SELECT 1 FROM runs WHERE status = 'running' AND owner = ? LIMIT 1");
        any.bind(1, owner);
        if (!any.step()) return 0;  // nothing running: no write (and no write lock) at all
    }
    Statement st(c_, "UPDATE runs SET heartbeat_at = ? WHERE status = 'running' AND owner = ?");
    st.bindAll(lab::nowIso(), owner).run();
    return c_.changes();
}

bool RunRepository::beatRun(std::int64_t runId) {
    Statement st(c_, "UPDATE runs SET heartbeat_at = ? WHERE id = ? AND status = 'running'");
    st.bindAll(lab::nowIso(), runId).run();
    return c_.changes() > 0;
}

std::vector<lab::WindTunnelRun> RunRepository::runningOwnedBy(const std::string& owner) {
    std::vector<std::int64_t> ids;
    {
        Statement st(c_, "SELECT id FROM runs WHERE status = 'running' AND owner = ?"
                         " ORDER BY series_id, sequence");
        st.bindAll(owner);
        while (st.step()) ids.push_back(st.getInt(0));
    }
    std::vector<lab::WindTunnelRun> out;
    for (auto id : ids)
        if (auto r = find(id)) out.push_back(*r);
    return out;
}

void RunRepository::remove(std::int64_t id) {
    if (!find(id)) throw InputError("run id", std::to_string(id), "is not a run in the database");
    deleteRow(c_, "runs", id);  // time histories cascade
}

}  // namespace flutter::db
