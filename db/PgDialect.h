#pragma once
// The PostgreSQL dialect (docs/database.md, "PostgreSQL"): everything in which the server's SQL
// differs from the SQLite SQL the repositories write. Internal to db/.
//  - parameters: SQLite's `?` become $1, $2, ... (outside quoted text);
//  - upsert: SQLite's INSERT OR REPLACE becomes INSERT ... ON CONFLICT (key) DO UPDATE;
//  - SQLite's quote(column) (names in messages) becomes the same quoting spelled out;
//  - types: INTEGER → BIGINT (64-bit ids and counts, as SQLite's), REAL → DOUBLE PRECISION,
//    BLOB → BYTEA, TEXT → TEXT COLLATE "C" (compared and sorted byte for byte, as SQLite does,
//    whatever the server's locale), `id INTEGER PRIMARY KEY` → an identity column;
//  - the schema version: a one-row schema_version table (PRAGMA user_version of a file);
//  - the application id: the flutterlab_info row 'application_id' (PRAGMA application_id);
//  - the schema's triggers in PL/pgSQL, and NOTIFY of every write of a record (schema 7);
//  - a writing transaction takes one advisory lock, so that writers take turns as they do on
//    a file (SQLite's BEGIN IMMEDIATE) while readers never wait.
#include <string>

namespace flutter::db {
class Connection;
class ConnectionImpl;
}  // namespace flutter::db

namespace flutter::db::pg {

// The schema version at which PostgreSQL databases begin: `db init` creates this schema in
// one step (there were no server databases of older versions); later steps run one by one.
inline constexpr int kBaseSchemaVersion = 5;

// From schema 7 the record tables notify channel kChangesChannel of every write (payload: the
// table), so that other stations refresh their views (db/ExternalChanges.h). A running run's
// heartbeat alone notifies nobody.
inline constexpr int kNotifyingSchemaVersion = 7;
inline constexpr const char* kChangesChannel = "flutterlab_changes";

// BEGIN of a writing transaction (the advisory lock's key is "FLab", the application id).
inline constexpr const char* kBeginWrite = "BEGIN; SELECT pg_advisory_xact_lock(1179406690)";

// The repositories' SQLite statement as the server's (see above).
std::string translate(const char* sqliteSql);
// SQLite column types of a CREATE TABLE as the server's (see above).
std::string ddl(const std::string& sqliteDdl);

int schemaVersion(ConnectionImpl& c);
void setSchemaVersion(ConnectionImpl& c, int v);
// The value of the 'application_id' row; 0 when the database has no FlutterLab info table.
long long applicationId(ConnectionImpl& c);

// The schema version of a FlutterLab server database; 0 for an empty database when
// `allowEmpty` (db init). Throws DbError naming the database for one that is not FlutterLab's
// (tables but no FlutterLab info, or another application id) and for an empty one otherwise.
int refuseForeignServer(Connection& c, bool allowEmpty);

// Migrates a server database from `from` (0: empty, or kBaseSchemaVersion and later) one step
// towards `to`, each step in one transaction with its new version.
void migrateStep(Connection& c, int to);

}  // namespace flutter::db::pg
