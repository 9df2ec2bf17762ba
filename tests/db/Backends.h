#pragma once
// Tests run against both backends (docs/database.md, "Backends"): TEST_P on a fixture derived
// from BothBackends, instantiated by INSTANTIATE_BOTH_BACKENDS(Suite) with the names "sqlite"
// and "postgres". target() gives a new, empty FlutterLab database of the backend under test.
#include "PgCluster.h"
#include "TestDb.h"

#include "db/Database.h"

#include <gtest/gtest.h>
#include <memory>
#include <string>
#include <vector>

namespace dbtest {

enum class Kind { Sqlite, Postgres };

// A database target (file path or conninfo) by the name the file tests used (f.path).
struct Target {
    std::string path;
};

inline std::string backendName(const ::testing::TestParamInfo<Kind>& i) {
    return i.param == Kind::Sqlite ? "sqlite" : "postgres";
}

class BothBackends : public ::testing::TestWithParam<Kind> {
protected:
    void SetUp() override {
        if (GetParam() == Kind::Postgres) REQUIRE_POSTGRES();
    }
    bool postgres() const { return GetParam() == Kind::Postgres; }
    // A new FlutterLab database: a temporary file (created on opening, as --db FILE is), or a
    // new server database with the FlutterLab schema (as `flutterlab db init` makes it).
    std::string target(const std::string& tag) {
        if (!postgres()) {
            files_.push_back(std::make_unique<TempFile>(tag));
            return files_.back()->path;
        }
        // A copy of one database that `db init` made (a copy is faster than the schema's DDL).
        static const std::string initialised = [] {
            const std::string t = PgCluster::newDatabase("flutterlab_template");
            flutter::db::OpenOptions o;
            o.initServer = true;
            flutter::db::Database init(t, o);
            return PgCluster::nameOf(t);
        }();
        return PgCluster::newDatabase(tag, initialised);
    }
    // A new server database without the FlutterLab schema, or an absent file.
    std::string emptyTarget(const std::string& tag) {
        if (postgres()) return PgCluster::newDatabase(tag);
        files_.push_back(std::make_unique<TempFile>(tag));
        return files_.back()->path;
    }

private:
    std::vector<std::unique_ptr<TempFile>> files_;
};

}  // namespace dbtest

#define INSTANTIATE_BOTH_BACKENDS(Suite)                                                           \
    INSTANTIATE_TEST_SUITE_P(, Suite,                                                              \
                             ::testing::Values(dbtest::Kind::Sqlite, dbtest::Kind::Postgres),      \
                             dbtest::backendName)
