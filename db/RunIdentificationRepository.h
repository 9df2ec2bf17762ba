#pragma once
#include "core/lab/RunIdentification.h"
#include "db/Connection.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace flutter::db {

// The identification stored with each run (tables run_identifications and run_modes, schema 6;
// docs/modal-identification.md, "Stored with the run"). One per run: storing another replaces
// it. The schema removes it when the run's time history changes, so a stored identification
// always describes the samples stored with it.
class RunIdentificationRepository {
public:
    explicit RunIdentificationRepository(Connection& c) : c_(c) {}
    // Validates, checks that the run is stored and has a time history, and replaces the run's
    // identification in one transaction. Returns its id.
    std::int64_t store(const lab::RunIdentification& r);
    std::optional<lab::RunIdentification> forRun(std::int64_t runId);
    // The series' runs that have one, by run sequence.
    std::vector<lab::RunIdentification> forSeries(std::int64_t seriesId);
    // Removes the run's identification; false when it had none.
    bool remove(std::int64_t runId);

private:
    std::vector<lab::RunIdentifiedMode> modes(std::int64_t identificationId);
    std::vector<lab::RunIdentification> query(const char* sql, std::int64_t key);
    Connection& c_;
};

}  // namespace flutter::db
