#pragma once
#include "core/lab/LabRecords.h"
#include "db/Connection.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace flutter::db {

// "host:pid" of this process: the owner recorded for a run stored `running`.
std::string processOwner();
// False when `owner` is empty or names a process of this host that is not alive.
bool ownerAlive(const std::string& owner);

// The heartbeat of a running run's owner (schema 7; docs/database.md, "Several writers"): the
// owner stamps heartbeat_at every kHeartbeatIntervalSeconds (the recorder with each chunk it
// writes, the GUI on a timer) on the runs it has running; a run is recovered only once its
// owner has not beaten for kHeartbeatTimeoutSeconds, on whichever machine the owner runs.
// Stations' clocks are taken to agree to well within the timeout (NTP).
inline constexpr double kHeartbeatIntervalSeconds = 10;
inline constexpr double kHeartbeatTimeoutSeconds = 60;
// Whether the owner of a running run has stopped: no owner recorded (written by version
// <= 2), a process of this host that is no longer alive, or an owner on any host whose last
// heartbeat (`lastBeat`, ISO 8601 UTC) is more than kHeartbeatTimeoutSeconds before `now`
// (seconds since 1970). No beat recorded (a program before schema 7 stored the run; it does
// not beat): a live process of this host or one of another host has not stopped, as before.
// This process never has stopped.
bool ownerStopped(const std::string& owner, const std::string& lastBeat, double now);

// Wind-tunnel runs (table `runs`), unique by (series, sequence).
class RunRepository {
public:
    explicit RunRepository(Connection& c);
    ~RunRepository();
    // Validates the run, and the series' runs with it (monotone time stamps); returns the id.
    // checkSequence=false skips reloading the series (for importers that validated the whole
    // sequence, stored runs included, themselves); the run itself is always validated.
    std::int64_t insert(const lab::WindTunnelRun& r, bool checkSequence = true);
    // Finishes a running run: status complete or aborted (with reason), end time and results.
    // By r.id; validates; ConflictError (db/RowVersion.h) when r.rowVersion is no longer the
    // stored version. Returns the new version.
    std::int64_t update(const lab::WindTunnelRun& r);
    // The run's rules that need the database (insert and update check them): its series
    // exists; the specimen it names, if any, is the series'; its calibration versions exist,
    // are of their channel and of the series' specimen. InputError naming the field.
    void checkRules(const lab::WindTunnelRun& r);
    std::optional<lab::WindTunnelRun> find(std::int64_t id);
    std::vector<lab::WindTunnelRun> forSeries(std::int64_t seriesId);  // by sequence
    // Removes a run with its time histories (and metadata); InputError when the id is unknown.
    void remove(std::int64_t id);
    // Recovery on opening: marks a `running` run `aborted` with reason "interrupted" when its
    // owner ("host:pid", column `owner`, written when a run is stored running) has stopped
    // (ownerStopped: no owner, a process of this host that has ended, or no heartbeat for
    // kHeartbeatTimeoutSeconds). Runs of an owner still beating are left alone, and so are all
    // runs where the server refuses this user the write (an analyst's station). Returns how
    // many were aborted (their ids in `ids` when given).
    int abortInterrupted(std::vector<std::int64_t>* ids = nullptr);
    // The owner's heartbeat on every run it has running; returns how many (and writes nothing
    // when there are none). A beat changes no record: no row version, no written_at, no
    // notification to other stations.
    int beat(const std::string& owner = processOwner());
    // The heartbeat of one running run (the recorder's, with each chunk); false when the run
    // is no longer running (recovered elsewhere as interrupted).
    bool beatRun(std::int64_t runId);
    // Runs still `running` that `owner` (processOwner()) stored: the ones this program must
    // finish before it quits or opens another database. By sequence within their series.
    std::vector<lab::WindTunnelRun> runningOwnedBy(const std::string& owner);

private:
    std::vector<lab::WindTunnelRun> query(const char* where, std::int64_t arg);
    Connection& c_;
    std::unique_ptr<Statement> insert_;  // prepared once per repository (bulk imports)
};

}  // namespace flutter::db
