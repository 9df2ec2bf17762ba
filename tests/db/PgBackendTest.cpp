// The PostgreSQL backend against a real server (the throw-away cluster of PgCluster.h): its
// schema is the file's, column for column; the refusals of opening a file hold for a server
// database; passwords never leave the connection string's owner.
#include "Backends.h"
#include "Fixtures.h"
#include "PgCluster.h"
#include "TestDb.h"

#include "db/Backend.h"
#include "db/Database.h"
#include "db/Migrations.h"
#include "db/RowVersion.h"
#include "db/ServerTarget.h"
#include "db/TimeHistoryRepository.h"

#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <map>
#include <vector>

using namespace flutter;
using namespace flutter::db;

namespace {

struct Column {
    std::string name, type;
    bool notNull;
    bool operator==(const Column& o) const {
        return name == o.name && type == o.type && notNull == o.notNull;
    }
};
std::ostream& operator<<(std::ostream& os, const Column& c) {
    return os << c.name << " " << c.type << (c.notNull ? " NOT NULL" : "");
}

// The file's columns, with SQLite's types named as the dialect maps them (db/PgDialect.h).
std::map<std::string, std::vector<Column>> fileColumns(Connection& c) {
    std::map<std::string, std::vector<Column>> out;
    Statement t(c, "SELECT name FROM sqlite_schema WHERE type = 'table' ORDER BY name");
    while (t.step()) {
        const std::string table = t.getText(0);
        Statement cols(c, ("SELECT name, type, \"notnull\", pk FROM pragma_table_info('" + table +
                           "') ORDER BY cid")
                              .c_str());  // a name from sqlite_schema
        while (cols.step()) {
            const std::string ty = cols.getText(1);
            const std::string mapped = ty == "INTEGER" ? "bigint"
                                       : ty == "REAL"  ? "double precision"
                                       : ty == "BLOB"  ? "bytea"
                                       : ty == "TEXT"  ? "text"
                                                       : "?" + ty;
            // A primary key is NOT NULL on the server (SQLite allows NULL in a composite or
            // text one, but every write here gives the key).
            out[table].push_back({cols.getText(0), mapped, cols.getInt(2) != 0 || cols.getInt(3)});
        }
    }
    return out;
}

std::map<std::string, std::vector<Column>> serverColumns(Connection& c) {
    std::map<std::string, std::vector<Column>> out;
    Statement cols(c, "SELECT table_name, column_name, data_type, is_nullable = 'NO' "
                      "FROM information_schema.columns WHERE table_schema = current_schema() "
                      "ORDER BY table_name, ordinal_position");
    while (cols.step())
        out[cols.getText(0)].push_back({cols.getText(1), cols.getText(2), cols.getInt(3) != 0});
    return out;
}

class PgBackend : public ::testing::Test {
protected:
    void SetUp() override { REQUIRE_POSTGRES(); }
};

}  // namespace

TEST_F(PgBackend, TheServerSchemaIsTheFileSchemaColumnForColumn) {
    dbtest::TempFile f("schema");
    Database file(f.path);
    OpenOptions init;
    init.initServer = true;
    Database server(dbtest::PgCluster::newDatabase("schema"), init);
    EXPECT_EQ(server.schemaVersion(), kLatestSchemaVersion);
    auto a = fileColumns(file.connection());
    auto b = serverColumns(server.connection());
    // The server keeps its schema version in a table (a file in PRAGMA user_version).
    ASSERT_EQ(b.count("schema_version"), 1u);
    b.erase("schema_version");
    ASSERT_EQ(a.size(), b.size());
    for (const auto& [table, cols] : a) {
        ASSERT_EQ(b.count(table), 1u) << table;
        EXPECT_EQ(cols, b[table]) << table;
    }
}

TEST_F(PgBackend, OpeningRefusesWhatAFileOpeningRefuses) {
    // An empty server database is not created on opening: `db init` makes it FlutterLab's.
    const std::string empty = dbtest::PgCluster::newDatabase("empty");
    const std::string e1 = dbtest::errorOf([&] { Database db(empty); });
    EXPECT_NE(e1.find("empty server database"), std::string::npos) << e1;
    EXPECT_NE(e1.find("flutterlab db init"), std::string::npos) << e1;
    // Another application's database.
    const std::string foreign = dbtest::PgCluster::newDatabase("foreign");
    dbtest::PgCluster::exec("CREATE TABLE inventory (id integer)", foreign);
    OpenOptions init;
    init.initServer = true;
    const std::string e2 = dbtest::errorOf([&] { Database db(foreign, init); });
    EXPECT_NE(e2.find("not a FlutterLab database"), std::string::npos) << e2;
    // A newer schema.
    const std::string newer = dbtest::PgCluster::newDatabase("newer");
    { Database db(newer, init); }
    dbtest::PgCluster::exec("UPDATE schema_version SET version = 99", newer);
    const std::string e3 = dbtest::errorOf([&] { Database db(newer); });
    EXPECT_NE(e3.find("newer FlutterLab (schema version 99"), std::string::npos) << e3;
}

TEST_F(PgBackend, AFailedMigrationStepRollsBackWhole) {
    const std::string t = dbtest::PgCluster::newDatabase("migfail");
    {
        Connection c(Backend::Postgres, t);
        migrateTo(c, 5);
        // Something in the way of step 6 (it creates run_modes).
        c.exec("CREATE TABLE run_modes (x integer)");
    }
    const std::string e = dbtest::errorOf([&] { Database db(t); });
    EXPECT_NE(e.find("run_modes"), std::string::npos) << e;
    Connection c(Backend::Postgres, t);
    EXPECT_EQ(c.userVersion(), 5);
    Statement st(c, "SELECT to_regclass('run_identifications') IS NULL");
    ASSERT_TRUE(st.step());
    EXPECT_EQ(st.getInt(0), 1);  // step 6's first table is not left behind
}

TEST_F(PgBackend, Version5ServerDatabaseMigratesToTheLatestKeepingItsRecords) {
    const std::string t = dbtest::PgCluster::newDatabase("mig56");
    {
        dbtest::TempFile latest("mig56_src");
        {
            Database src(latest.path);
            dbtest::fillBundled(src.connection());
        }
        Connection from(latest.path);
        Connection c(Backend::Postgres, t);
        migrateTo(c, 5);
        dbtest::copyRowsIntoOlderSchema(from, c, {"materials", "specimens"});
    }
    OpenOptions noMigrate;
    noMigrate.migrate = false;
    const std::string e = dbtest::errorOf([&] { Database db(t, noMigrate); });
    EXPECT_NE(e.find("has schema version 5"), std::string::npos) << e;
    Database db(t);
    EXPECT_EQ(db.migratedFrom(), 5);
    EXPECT_EQ(db.schemaVersion(), kLatestSchemaVersion);
    const auto specimens = SpecimenRepository(db.connection()).all();
    ASSERT_EQ(specimens.size(), 10u);
    // Step 7 gave every record its first version, by no recorded author.
    EXPECT_EQ(specimens.front().rowVersion, 1);
    const auto stamp = rowStamp(db.connection(), "specimens", "code", specimens.front().code);
    ASSERT_TRUE(stamp);
    EXPECT_EQ(stamp->author, "");
}

TEST(ServerTarget, WhatMayBeOpenedWithoutBeingCreated) {
    dbtest::TempFile f("openable");
    EXPECT_FALSE(isOpenableTarget(f.path));  // absent: not created by an opening
    dbtest::spit(f.path, "x");
    EXPECT_TRUE(isOpenableTarget(f.path));  // a file (whether it is a database is checked then)
    EXPECT_FALSE(isOpenableTarget(dbtest::tempDir()));                    // a folder
    EXPECT_TRUE(isOpenableTarget("postgresql://lab-server/flutterlab"));  // the server says
    EXPECT_TRUE(isOpenableTarget("host=lab-server dbname=flutterlab"));
}

TEST(ServerTarget, FilesAndConnectionStringsAreToldApart) {
    EXPECT_TRUE(isServerTarget("postgresql://lab-server/flutterlab"));
    EXPECT_TRUE(isServerTarget("postgres://lab-server:5433/flutterlab?sslmode=require"));
    EXPECT_TRUE(isServerTarget("host=lab-server dbname=flutterlab"));
    EXPECT_TRUE(isServerTarget("dbname=flutterlab"));
    EXPECT_TRUE(isServerTarget("service=lab"));
    EXPECT_FALSE(isServerTarget("demo.flab"));
    EXPECT_FALSE(isServerTarget("/data/lab/notebook.flab"));
    EXPECT_FALSE(isServerTarget("runs=3.flab"));  // a file named with '=': not a libpq key
    EXPECT_FALSE(isServerTarget("C:/postgresql/x.flab"));
}

TEST(ServerTarget, PasswordsAreStrippedFromEveryPrintedForm) {
    EXPECT_EQ(printableTarget("postgresql://ana:s3cr%40t@lab-server:5432/flutterlab"),
              "postgresql://ana@lab-server:5432/flutterlab");
    EXPECT_EQ(printableTarget("postgresql://lab-server/flutterlab?password=s3cret&sslmode=require"),
              "postgresql://lab-server/flutterlab?sslmode=require");
    EXPECT_EQ(printableTarget("postgres://ana:pw@h/db?password=x"), "postgres://ana@h/db");
    EXPECT_EQ(printableTarget("host=lab-server password=s3cret dbname=flutterlab"),
              "host=lab-server dbname=flutterlab");
    EXPECT_EQ(printableTarget("host=h password = 'it\\'s a secret' user=ana"), "host=h user=ana");
    EXPECT_EQ(printableTarget("postgresql://lab-server/flutterlab"),
              "postgresql://lab-server/flutterlab");
    EXPECT_EQ(printableTarget("notebook.flab"), "notebook.flab");
    EXPECT_TRUE(targetHasPassword("postgresql://ana:pw@h/db"));
    EXPECT_TRUE(targetHasPassword("host=h password=pw"));
    EXPECT_FALSE(targetHasPassword("postgresql://ana@h/db"));
    EXPECT_FALSE(targetHasPassword("host=h user=ana"));
}

TEST_F(PgBackend, APasswordInTheConnectionStringIsRefusedAndNeverShown) {
    const std::string t = dbtest::PgCluster::newDatabase("pw");
    const std::string e = dbtest::errorOf([&] { Database db(t + " password=Hunter2-secret"); });
    EXPECT_NE(e.find("password"), std::string::npos) << e;
    EXPECT_NE(e.find("~/.pgpass"), std::string::npos) << e;
    EXPECT_EQ(e.find("Hunter2"), std::string::npos) << e;
    // A server that cannot be reached: the message names the target without the password.
    const std::string e2 = dbtest::errorOf([] {
        Connection c(Backend::Postgres, "host=/nonexistent-socket-dir port=1 password=Hunter2");
    });
    EXPECT_NE(e2.find("cannot connect"), std::string::npos) << e2;
    EXPECT_EQ(e2.find("Hunter2"), std::string::npos) << e2;
}

// Samples reach the server by binary COPY: what is stored is what was sent, bit for bit
// (awkward doubles included), the chunk triggers hold for COPY as for INSERT, and the column
// is kept uncompressed out of line.
TEST_F(PgBackend, SamplesGoByBinaryCopyAndTheChunkRulesHoldForIt) {
    OpenOptions init;
    init.initServer = true;
    Database db(dbtest::PgCluster::newDatabase("copy"), init);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    const auto sid = SeriesRepository(c).insert(dbtest::series("W-0290", "copied"));
    const auto rid = RunRepository(c).insert(dbtest::run(sid, 1));
    lab::TimeHistory h;
    h.runId = rid;
    h.channel = "bending";
    h.unit = "mV/V";
    h.sampleRate = 2000;
    h.samples = {-0.0, 1e-310, 0.1, -1.7976931348623157e308, 3.0, 1.0 / 3.0};
    for (int i = 0; i < 20000; ++i) h.samples.push_back(std::sin(0.37 * i) * 1e-3 * i);
    TimeHistoryRepository repo(c);
    const auto id = repo.store(h);
    const auto back = repo.load(rid, "bending");
    ASSERT_TRUE(back);
    ASSERT_EQ(back->samples.size(), h.samples.size());
    EXPECT_EQ(std::memcmp(back->samples.data(), h.samples.data(), h.samples.size() * 8), 0);
    EXPECT_EQ(repo.info(rid, "bending")->samples, static_cast<std::int64_t>(h.samples.size()));

    // A chunk that does not start where the stored samples end is refused through COPY too.
    const std::string blob(16, '\0');
    const std::string version = "test", at = "2026-12-18T00:00:00Z";
    const std::string e = dbtest::errorOf([&] {
        c.impl().copyRows(
            "time_history_chunks",
            "time_history_id, seq, first_sample, sample_count, samples, "
            "sw_version, written_at",
            {{CopyValue::of(id), CopyValue::of(std::int64_t(1)), CopyValue::of(std::int64_t(7)),
              CopyValue::of(std::int64_t(2)), CopyValue::bytes(blob.data(), blob.size()),
              CopyValue::of(version), CopyValue::of(at)}});
    });
    EXPECT_NE(e.find("must start where the stored samples end"), std::string::npos) << e;
    EXPECT_EQ(repo.info(rid, "bending")->samples, static_cast<std::int64_t>(h.samples.size()));

    Statement st(c, "SELECT attstorage FROM pg_attribute WHERE attrelid = "
                    "'time_history_chunks'::regclass AND attname = 'samples'");
    ASSERT_TRUE(st.step());
    EXPECT_EQ(st.getText(0), "e");  // EXTERNAL: out of line, never compressed
}
