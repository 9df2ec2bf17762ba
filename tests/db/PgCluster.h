#pragma once
// A throw-away PostgreSQL cluster for the tests (docs/database.md, "Testing against a server"):
// started on first use — initdb into a temporary folder (as the `postgres` system user when the
// tests run as root), pg_ctl listening on a Unix socket in that folder and on a free loopback
// port — and stopped and removed when the program ends.
// Each test gets a database of its own. Where the server cannot be started the PostgreSQL
// tests skip with the reason; with FLUTTERLAB_REQUIRE_POSTGRES=1 (CI) they fail instead.
#include <string>

namespace dbtest {

struct PgCluster {
    // True when the cluster runs (started now if it was not); `why` says why not.
    static bool available(std::string* why = nullptr);
    // The conninfo of a new database (key=value: host=<socket folder> port= dbname=): empty,
    // or a copy of the database `templateName` (no one may be connected to it).
    static std::string newDatabase(const std::string& tag, const std::string& templateName = {});
    // The dbname of a conninfo made by newDatabase.
    static std::string nameOf(const std::string& conninfo);
    // The conninfo of the maintenance database (for CREATE ROLE and the like).
    static std::string adminConninfo();
    // Runs SQL on the maintenance connection, or on `dbConninfo` when given.
    static void exec(const std::string& sql, const std::string& dbConninfo = {});
    // The socket folder and the TCP port.
    static std::string socketDir();
    static int port();
    static bool required();  // FLUTTERLAB_REQUIRE_POSTGRES=1
};

}  // namespace dbtest

// In a test body or SetUp: skips (or, when required, fails) unless the cluster runs.
#define REQUIRE_POSTGRES()                                                                         \
    do {                                                                                           \
        std::string why_;                                                                          \
        if (!dbtest::PgCluster::available(&why_)) {                                                \
            if (dbtest::PgCluster::required()) FAIL() << "PostgreSQL is required here: " << why_;  \
            GTEST_SKIP() << "PostgreSQL server could not be started: " << why_;                    \
        }                                                                                          \
    } while (0)
