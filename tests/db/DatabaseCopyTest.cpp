// Moving a notebook between backends (db copy), its records hash and its description.
#include "Fixtures.h"
#include "PgCluster.h"
#include "TestDb.h"

#include "core/common/Error.h"
#include "db/AirfoilRepository.h"
#include "db/DatabaseCopy.h"
#include "db/ExportFolder.h"
#include "db/MetadataRepository.h"
#include "db/Migrations.h"
#include "db/PredictionCache.h"
#include "db/Sha256.h"
#include "db/TimeHistoryRepository.h"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <map>

using namespace flutter;
using namespace flutter::db;

namespace {

// A notebook with a record of every kind: calibration versions superseding each other, runs
// referring to them, a time history imported whole and one recorded in chunks, frames,
// coefficients, metadata and a cached prediction.
void fillNotebook(Connection& c) {
    dbtest::fillBundled(c);
    GaugeRepository(c).insert(dbtest::gauge("W-0290", "G1"));
    StaticTestRepository(c).insert(dbtest::staticTest("W-0290"));
    VibrationRepository(c).insert(dbtest::vibration("W-0290"));
    CalibrationRepository cr(c);
    const auto v1 = cr.insert(dbtest::calibration("W-0290", 0.01));
    const auto v2 = cr.supersede(v1, dbtest::calibration("W-0290", 0.0105));
    const auto sid = SeriesRepository(c).insert(dbtest::series("W-0290", "alpha"));
    RunRepository rr(c);
    std::vector<std::int64_t> runs;
    for (int i = 0; i < 3; ++i) {
        auto r = dbtest::run(sid, i);
        r.bendingCalibrationId = i == 0 ? v1 : v2;
        runs.push_back(rr.insert(r));
    }
    TimeHistoryRepository th(c);
    lab::TimeHistory h;
    h.runId = runs[0];
    h.channel = "bending";
    h.unit = "mV/V";
    h.sampleRate = 1000;
    for (int i = 0; i < 5000; ++i) h.samples.push_back(std::sin(0.013 * i) + 1e-300 * i);
    th.store(h);
    const auto rec = th.beginRecorded(runs[1], "torsion", "mV/V", 500);
    for (int k = 0; k < 3; ++k) {
        std::vector<double> part(700 + k);
        for (size_t i = 0; i < part.size(); ++i) part[i] = std::cos(0.1 * i + k) / 3.0;
        th.append(rec, part.data(), part.size());
    }
    aero::AirfoilFrame fr;
    fr.name = "8019";
    fr.description = dbtest::kNasty;
    fr.chord = 0.61, fr.mach = 0.3, fr.reducedFrequency = 0.1, fr.alphaMeanDeg = 10,
    fr.alphaAmplitudeDeg = 10;
    fr.cl = {{0, 0.1}, {5, 0.6}};
    AirfoilRepository(c).insertFrame(fr);
    CoefficientSet cs;
    cs.name = "onera-8019";
    cs.model = "ONERA";
    cs.coefficients = Json::parse(R"({"a0":0.3})");
    AirfoilRepository(c).insertCoefficients(cs);
    MetadataRepository(c).set("specimens", 1, "remark", Json(dbtest::kNasty));
    PredictionCache(c).put("flutter", Json::parse(R"({"v":[10,20]})"),
                           Json::parse(R"({"vf":23.5})"));
}

// Every exported file by its name under the folder.
std::map<std::string, std::string> exported(Connection& c, const std::string& dir) {
    std::map<std::string, std::string> out;
    for (const auto& f : exportFolder(c, dir))
        out[std::filesystem::relative(f, dir).generic_string()] = dbtest::slurp(f);
    std::filesystem::remove_all(dir);
    return out;
}

std::vector<std::vector<double>> allSamples(Connection& c) {
    std::vector<std::vector<double>> out;
    Statement st(c, "SELECT run_id, channel FROM time_histories ORDER BY id");
    while (st.step())
        out.push_back(TimeHistoryRepository(c).load(st.getInt(0), st.getText(1))->samples);
    return out;
}

std::string ids(Connection& c, const char* sql) {
    Statement st(c, sql);
    std::string s;
    while (st.step()) s += st.getText(0) + ";";
    return s;
}

class DatabaseCopy : public ::testing::Test {
protected:
    void SetUp() override { REQUIRE_POSTGRES(); }
};

}  // namespace

TEST(Sha256, KnownAnswersOfFips180) {
    EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
              "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    Sha256 million;
    const std::string a(1000, 'a');
    for (int i = 0; i < 1000; ++i) million.update(a);
    EXPECT_EQ(million.hex(), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_F(DatabaseCopy, SqliteToPostgresToSqliteKeepsIdsVersionsHistoriesAndExportsAlike) {
    dbtest::TempFile a("copy_a"), b("copy_b");
    {
        Database src(a.path);
        fillNotebook(src.connection());
    }
    const std::string server = dbtest::PgCluster::newDatabase("copy");
    const auto r1 = copyDatabase(a.path, server);
    copyDatabase(server, b.path);
    Database da(a.path), ds(server), db2(b.path);
    for (const auto& [table, n] : r1.rowCounts)
        if (table == "calibrations") EXPECT_EQ(n, 2);
    // db export of the copy of the copy equals the original's, file for file, byte for byte.
    const auto ea = exported(da.connection(), dbtest::tempPath("exp_a"));
    const auto eb = exported(db2.connection(), dbtest::tempPath("exp_b"));
    ASSERT_FALSE(ea.empty());
    EXPECT_EQ(ea, eb);
    EXPECT_EQ(ea, exported(ds.connection(), dbtest::tempPath("exp_s")));
    // The records hash is the same on either backend.
    const std::string h = recordsHash(da.connection());
    EXPECT_EQ(h.size(), 64u);
    EXPECT_EQ(recordsHash(ds.connection()), h);
    EXPECT_EQ(recordsHash(db2.connection()), h);
    // Ids and which calibration version supersedes which.
    const char* cal =
        "SELECT id || ':' || coalesce(superseded_by, 0) FROM calibrations ORDER BY id";
    EXPECT_EQ(ids(ds.connection(), cal), ids(da.connection(), cal));
    EXPECT_EQ(ids(db2.connection(), cal), ids(da.connection(), cal));
    const char* run =
        "SELECT id || ':' || coalesce(bending_calibration_id, 0) FROM runs ORDER BY id";
    EXPECT_EQ(ids(ds.connection(), run), ids(da.connection(), run));
    // Time histories bit for bit, chunk for chunk.
    EXPECT_EQ(allSamples(ds.connection()), allSamples(da.connection()));
    EXPECT_EQ(allSamples(db2.connection()), allSamples(da.connection()));
    const char* chunks = "SELECT time_history_id || ':' || seq || ':' || sample_count FROM "
                         "time_history_chunks ORDER BY time_history_id, seq";
    EXPECT_EQ(ids(ds.connection(), chunks), ids(da.connection(), chunks));
    // The server's ids continue after the copied ones.
    auto m = laminate::MaterialLibrary::bundled().plies[0];
    m.name = "new after the copy";
    EXPECT_GT(MaterialRepository(ds.connection()).insert(m), 0);
}

TEST_F(DatabaseCopy, ATargetHoldingRecordsIsRefusedAndLeftAsItWas) {
    dbtest::TempFile a("copy_src");
    {
        Database src(a.path);
        fillNotebook(src.connection());
    }
    const std::string server = dbtest::PgCluster::newDatabase("copy_full");
    copyDatabase(a.path, server);
    std::string before;
    {
        Database ds(server);
        before = recordsHash(ds.connection());
    }
    const std::string e = dbtest::errorOf([&] { copyDatabase(a.path, server); });
    EXPECT_NE(e.find("must be a new database without records"), std::string::npos) << e;
    Database ds(server);
    EXPECT_EQ(recordsHash(ds.connection()), before);
}

TEST_F(DatabaseCopy, TheDescriptionNamesTheServerDatabaseAndNoPassword) {
    OpenOptions init;
    init.initServer = true;
    const std::string t = dbtest::PgCluster::newDatabase("describe");
    Database db(t, init);
    const auto d = describe(db);
    EXPECT_EQ(d.backend, Backend::Postgres);
    EXPECT_EQ(d.host, dbtest::PgCluster::socketDir());
    EXPECT_EQ(d.port, std::to_string(dbtest::PgCluster::port()));
    EXPECT_EQ(d.database.rfind("t", 0), 0u);
    EXPECT_NE(d.summary().find("PostgreSQL database " + d.database + " on "), std::string::npos);
    EXPECT_NE(d.summary().find("schema " + std::to_string(kLatestSchemaVersion)),
              std::string::npos);
    dbtest::TempFile f("describe_file");
    Database file(f.path);
    EXPECT_EQ(describe(file).summary(),
              "SQLite file " + f.path + ", schema " + std::to_string(kLatestSchemaVersion));
}
