#pragma once
// What --db names (docs/database.md, "PostgreSQL"): a FlutterLab file, or a PostgreSQL server
// database given as a libpq URI (postgresql://lab-server/flutterlab) or key=value string
// (host=lab-server dbname=flutterlab). Passwords are never taken from the command line: libpq
// finds them in ~/.pgpass, PGPASSWORD or a service file.
#include <string>

namespace flutter::db {

// True when `target` is a libpq URI (postgresql:// or postgres://) or a key=value connection
// string whose first key is one of libpq's; false for a file path.
bool isServerTarget(const std::string& target);

// The rule of opening a database that is not to be created (the GUI's `flutterlab FILE`,
// `--db FILE`, the last database reopened, File > Open): a server connection string (the server
// says on connecting whether the database is there) or an existing regular file.
bool isOpenableTarget(const std::string& target);

// `target` with any password removed (a URI's user:password@ and password= parameters, a
// key=value string's password=...), fit for messages, logs and reports. A file path as it is.
std::string printableTarget(const std::string& target);

// True when the connection string carries a password (refused on the command line).
bool targetHasPassword(const std::string& target);

}  // namespace flutter::db
