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
    void update(const lab::WindTunnelRun& r);  // by r.id; validates
    // The run's rules that need the database (insert and update check them): its series
    // exists; the specimen it names, if any, is the series'; its calibration versions exist,
    // are of their channel and of the series' specimen. InputError naming the field.
    void checkRules(const lab::WindTunnelRun& r);
    std::optional<lab::WindTunnelRun> find(std::int64_t id);
    std::vector<lab::WindTunnelRun> forSeries(std::int64_t seriesId);  // by sequence
    // Removes a run with its time histories (and metadata); InputError when the id is unknown.
    void remove(std::int64_t id);
    // Recovery on opening: marks a `running` run `aborted` with reason "interrupted" when its
    // owner ("host:pid", column `owner`, written when a run is stored running) is empty
    // (written by version <= 2) or is a process of this host that is no longer alive. Runs of
    // a live process, or of another host, are left alone. Returns how many were aborted (their
    // ids in `ids` when given).
    int abortInterrupted(std::vector<std::int64_t>* ids = nullptr);
    // Runs still `running` that `owner` (processOwner()) stored: the ones this program must
    // finish before it quits or opens another database. By sequence within their series.
    std::vector<lab::WindTunnelRun> runningOwnedBy(const std::string& owner);

private:
    std::vector<lab::WindTunnelRun> query(const char* where, std::int64_t arg);
    Connection& c_;
    std::unique_ptr<Statement> insert_;  // prepared once per repository (bulk imports)
};

}  // namespace flutter::db
