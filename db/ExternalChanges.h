#pragma once
// Whether another connection — another program, another station — has changed the records since
// we last looked (docs/database.md, "Several programs at once"). For a SQLite file: PRAGMA
// data_version, which changes when another connection commits and never for our own writes
// (one statement per poll); when it has changed, a signature of the records (rows and last
// write of each record table) tells a change of records from the chunks a recording appends,
// its identified modes and the prediction cache, which change no record a view shows. For a
// server database: LISTEN/NOTIFY — the record tables' triggers notify (db/PgDialect.cpp,
// schema 7) and a poll counts the notifications other sessions sent, without a query.
#include "db/Connection.h"

#include <cstdint>
#include <string>

namespace flutter::db {

class ExternalChanges {
public:
    explicit ExternalChanges(Connection& c);
    // True when another connection has changed a record since the construction or the last
    // poll() that returned true.
    bool poll();
    // Our own connection has just written: its writes are no one else's change. A server that
    // notifies needs nothing (our session's own notifications are not counted); otherwise the
    // baseline signature is taken again (on a file only when no other connection has
    // committed since the last poll), so the next poll reports only what others write.
    void acknowledgeOwnWrites();
    // True when a server notifies this connection of other sessions' writes.
    bool listening() const { return listening_; }

private:
    std::int64_t version();
    std::string signature();
    Connection& c_;
    std::int64_t version_ = 0;
    std::string signature_;
    bool listening_ = false;
};

}  // namespace flutter::db
