#include "db/ExternalChanges.h"

#include "db/Backend.h"
#include "db/Migrations.h"
#include "db/PgDialect.h"

namespace flutter::db {

namespace {
// The tables of the records the views show (not time_histories, time_history_chunks,
// run_identifications, run_modes, predictions: a recording's chunks and derived data).
constexpr const char* kSignatureSql =
    "SELECT (SELECT count(*) || '/' || coalesce(max(written_at), '') FROM materials) || ';' ||"
    " (SELECT count(*) || '/' || coalesce(max(written_at), '') FROM specimens) || ';' ||"
    " (SELECT count(*) || '/' || coalesce(max(written_at), '') FROM strain_gauges) || ';' ||"
    " (SELECT count(*) || '/' || coalesce(max(written_at), '') FROM calibrations) || ';' ||"
    " (SELECT count(*) || '/' || coalesce(max(written_at), '') FROM static_tests) || ';' ||"
    " (SELECT count(*) || '/' || coalesce(max(written_at), '') FROM vibration_tests) || ';' ||"
    " (SELECT count(*) || '/' || coalesce(max(written_at), '') FROM test_series) || ';' ||"
    " (SELECT count(*) || '/' || coalesce(max(written_at), '') FROM runs) || ';' ||"
    " (SELECT count(*) || '/' || coalesce(max(written_at), '') FROM airfoil_frames) || ';' ||"
    " (SELECT count(*) || '/' || coalesce(max(written_at), '') FROM coefficient_sets) || ';' ||"
    " (SELECT count(*) || '/' || coalesce(max(written_at), '') FROM metadata)";
}  // namespace

ExternalChanges::ExternalChanges(Connection& c)
    : c_(c), version_(version()), signature_(signature()) {
    if (c_.backend() == Backend::Postgres && c_.userVersion() >= pg::kNotifyingSchemaVersion)
        listening_ = c_.impl().listen(pg::kChangesChannel);
}

std::int64_t ExternalChanges::version() {
    // A server database has no data_version: each poll compares the signature (which then
    // also sees this connection's own writes).
    if (c_.backend() == Backend::Postgres) return version_ + 1;
    Statement st(c_, "PRAGMA data_version");
    st.step();
    return st.getInt(0);
}

std::string ExternalChanges::signature() {
    Statement st(c_, kSignatureSql);
    st.step();
    return st.getText(0);
}

void ExternalChanges::acknowledgeOwnWrites() {
    if (listening_) return;
    // A file: unless another connection has committed since the last poll (the next poll then
    // reports it), the signature with our writes is the new baseline — read between two looks
    // at data_version, so that a commit by another connection meanwhile is not taken into it.
    const bool file = c_.backend() == Backend::Sqlite;
    if (file && version() != version_) return;
    std::string s = signature();
    if (file && version() != version_) return;
    signature_ = std::move(s);
}

bool ExternalChanges::poll() {
    if (listening_) return c_.impl().notificationsFromOthers() > 0;
    const std::int64_t v = version();
    if (v == version_) return false;
    version_ = v;
    std::string s = signature();
    if (s == signature_) return false;
    signature_ = std::move(s);
    return true;
}

}  // namespace flutter::db
