#pragma once
// Whole-notebook operations that work on either backend (docs/database.md, "PostgreSQL"):
// a description of the open database for reports, the hash of its records, and `db copy`.
#include "db/Database.h"

#include <cstdint>
#include <string>

namespace flutter::db {

// What a report names as its source.
struct DatabaseDescription {
    Backend backend = Backend::Sqlite;
    std::string location;  // the file path, or the connection string without a password
    std::string host;      // a server's host (or socket folder); empty for a file
    std::string port;
    std::string database;  // a server's database name; empty for a file
    int schemaVersion = 0;
    // "SQLite file demo.flab, schema 6" / "PostgreSQL database flutterlab on lab-server:5432,
    // schema 6" (never a password).
    std::string summary() const;
};
DatabaseDescription describe(Database& db);

// SHA-256 (lower-case hex) of the canonical export of every record (exportFolder: one CSV per
// entity, one CSV per airfoil frame, one JSON document per specimen), each file as its name,
// its length and its bytes, in name order. The same records give the same hash on either
// backend; it stands where a file's SHA-256 stood for a server database.
std::string recordsHash(Connection& c);

struct CopyReport {
    std::vector<std::pair<std::string, std::int64_t>> rowCounts;  // table → rows copied
};

// Copies every record of `from` into `to` (each a file path or a server connection string) in
// one transaction on the target, keeping ids, calibration versions (and which supersedes
// which) and time histories (chunk for chunk). The source is opened read-only and must have
// the latest schema; the target is created (a file) or initialised (an empty server
// database) and must hold no records. Nothing is written to the target's records on failure.
CopyReport copyDatabase(const std::string& from, const std::string& to);

}  // namespace flutter::db
