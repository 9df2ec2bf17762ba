#pragma once
#include "db/Connection.h"

namespace flutter::db {

// PRAGMA application_id of every FlutterLab database: ASCII "FLab".
inline constexpr int kApplicationId = 0x464C6162;
// The schema version this program writes (PRAGMA user_version).
inline constexpr int kLatestSchemaVersion = 7;

// Migrates the open database from its user_version up to `target` (≤ kLatestSchemaVersion),
// one step N → N+1 at a time, each step (DDL, data changes and the new user_version) in one
// transaction: a crash leaves the file at version N or N+1, never in between.
// Returns the version it started from.
int migrateTo(Connection& c, int target = kLatestSchemaVersion);

// The individual steps (exposed for the migration tests).
void migrate0to1(Connection& c);  // base schema
void migrate1to2(
    Connection& c);  // key/value metadata, prediction cache, coefficient sets, simulated flag
// simulated columns (back-filled from version 2's words), divergence_observed and owner on runs,
// vibration_mode_points, removable unused calibration versions
void migrate2to3(Connection& c);
// the fitted K22^C's standard error, static tests and Ritz modes on specimens
void migrate3to4(Connection& c);
// a channel's samples in chunks (time_history_chunks) written while recording; origin of a
// time history (imported or recorded)
void migrate4to5(Connection& c);
// the modes identified from a run's time history, stored with the run (run_identifications,
// run_modes), removed when the history changes
void migrate5to6(Connection& c);
// a row version and its author on every record an editor changes (an edit of a version changed
// meanwhile is refused), and the heartbeat of a running run's owner
void migrate6to7(Connection& c);

// The SQL of step 6 → 7 in SQLite's words; the server's dialect translates it (db/PgDialect.h).
const char* schemaStep7Sql();

// The tables whose records carry a row version and its author (schema 7), as the
// repositories name them.
inline constexpr const char* kVersionedTables[] = {
    "materials",       "specimens",   "strain_gauges", "static_tests",
    "vibration_tests", "test_series", "runs"};

}  // namespace flutter::db
