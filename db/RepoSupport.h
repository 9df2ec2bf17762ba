#pragma once
// Helpers shared by the repositories (internal to db/).
#include "core/common/Error.h"
#include "core/lab/LabRecords.h"
#include "core/laminate/Material.h"
#include "core/structure/Specimen.h"
#include "db/Connection.h"

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace flutter::db {

// The software version stamped on every write: "0.1.0+githash". Defined in RepoSupport.cpp, the
// one file of db/ that includes the generated version header (it changes with every commit).
std::string softwareVersion();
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

// Every field of a record as exact text (numbers round-trip): equal texts, equal records. The
// database id is included; fields that are not stored (a run's specimenCode) are not.
std::string fingerprint(const structure::Specimen& s);
std::string fingerprint(const laminate::PlyMaterial& m);
std::string fingerprint(const laminate::IsotropicMaterial& m);
std::string fingerprint(const lab::StrainGauge& g);
std::string fingerprint(const lab::StaticTest& t);
std::string fingerprint(const lab::VibrationTest& t);
std::string fingerprint(const lab::TestSeries& s);
std::string fingerprint(const lab::WindTunnelRun& r);

// Records stored before a rule existed may break it (docs/database.md, "Validation"). An
// update must leave the record valid, except that it may write back exactly a version that an
// earlier update through this connection replaced while that version broke a rule (the GUI's
// undo of an edit). `record` names the record ("specimen P-0290"); `check` throws InputError
// when a version breaks a rule (the record's validate() and its rules that need the database).
bool isReplacedVersion(Connection& c, const std::string& record, const std::string& print);
void rememberReplacedVersion(Connection& c, const std::string& record, const std::string& print);
template <class T, class Check>
void checkUpdate(Connection& c, const std::string& record, const std::optional<T>& stored,
                 const T& next, Check check) {
    if (!isReplacedVersion(c, record, fingerprint(next))) check(next);
    if (!stored) return;
    try {
        check(*stored);
    } catch (const InputError&) {
        rememberReplacedVersion(c, record, fingerprint(*stored));
    }
}

// Rethrows a UNIQUE/CHECK/FOREIGN KEY failure as InputError naming the record and field.
[[noreturn]] void rethrowConstraint(const DbError& e, const std::string& field,
                                    const std::string& value);

}  // namespace flutter::db
