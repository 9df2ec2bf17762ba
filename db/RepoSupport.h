#pragma once
// Helpers shared by the repositories (internal to db/).
#include "core/lab/LabRecords.h"
#include "db/Connection.h"
#include "flutterlab/Version.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace flutter::db {

// The software version stamped on every write: "0.1.0+githash".
inline std::string softwareVersion() { return std::string(kVersion) + "+" + kGitHash; }
// The time stamp of every write (`written_at`): the clock, unless a ScopedWriteTime on this
// thread fixes it (the demo database is built at the rig's date, so that rebuilding it gives
// the same file, and the same SHA-256 in its reports' title blocks).
std::string writeTime();
class ScopedWriteTime {
public:
    explicit ScopedWriteTime(std::string iso);
    ~ScopedWriteTime();
    ScopedWriteTime(const ScopedWriteTime&) = delete;
    ScopedWriteTime& operator=(const ScopedWriteTime&) = delete;

private:
    std::string previous_;
};

// Id of a stored specimen; throws InputError naming `field` when it is not in the database.
std::int64_t specimenIdOf(Connection& c, const std::string& code,
                          const std::string& field = "specimen");
std::string specimenCodeOf(Connection& c, std::int64_t id);
std::int64_t materialIdOf(Connection& c, const std::string& name, const std::string& field);

// Deletes the metadata rows of one entity (when it is removed).
void removeMetadata(Connection& c, const std::string& entity, std::int64_t id);
// Deletes row `id` of `table` (a fixed table name, never user text; its children cascade)
// and its metadata, in one transaction.
void deleteRow(Connection& c, const char* table, std::int64_t id);

// "static tests 'a', 'b'; series 'S'": the dependents found by each (label, SQL with one
// integer parameter returning a name column). Empty when nothing depends.
std::string dependentsOf(Connection& c, std::int64_t id,
                         const std::vector<std::pair<std::string, std::string>>& queries);

// Rethrows a UNIQUE/CHECK/FOREIGN KEY failure as InputError naming the record and field.
[[noreturn]] void rethrowConstraint(const DbError& e, const std::string& field,
                                    const std::string& value);

}  // namespace flutter::db
