#include "TestDb.h"
#include "db/Database.h"
#include "db/Migrations.h"
#include "db/RunRepository.h"

#include <gtest/gtest.h>
#include <random>

using namespace flutter::db;
using dbtest::TempFile;

namespace {
std::int64_t count(Connection& c, const char* table) {
    Statement st(c, (std::string("SELECT count(*) FROM ") + table).c_str());  // fixed names only
    st.step();
    return st.getInt(0);
}

// A version-1 file filled through raw SQL, as version 1 of the program wrote it.
void buildVersion1(const std::string& path) {
    Connection c(path);
    migrateTo(c, 1);
    ASSERT_EQ(c.userVersion(), 1);
    Transaction t(c);
    auto ins = [&](const char* sql) { Statement(c, sql).run(); };
    ins("INSERT INTO materials(name, kind, e_l_pa, e_t_pa, nu_lt, g_lt_pa, density_kg_m3, "
        "ply_thickness_m, status,"
        " source, sw_version, written_at) VALUES ('AS4', 'ply', 98e9, 7.9e9, 0.28, 5.6e9, 1520, "
        "1.34e-4,"
        " 'nominal', 'v1', '0.0.1', '2025-01-01T00:00:00Z')");
    ins("INSERT INTO specimens(code, layup, kind, free_length_m, chord_m, plies, ply_material_id, "
        "fairing,"
        " fairing_start, thickness_ratio, sw_version, written_at) VALUES ('P-0290', '[0_2/90]s', "
        "'plate', 0.305,"
        " 0.076, 6, 1, 'none', 0.1667, 0, '0.0.1', '2025-01-01T00:00:00Z')");
    ins("INSERT INTO strain_gauges(specimen_id, channel, serial, gauge_factor, bridge_type, "
        "excitation_v,"
        " amplifier_gain, spanwise_position_m, sw_version, written_at) VALUES (1, 'bending', 'G1', "
        "2.1, 'full',"
        " 5, 100, 0.01, '0.0.1', '2025-01-01T00:00:00Z')");
    ins("INSERT INTO calibrations(specimen_id, channel, slope, intercept, slope_std_error, "
        "intercept_std_error,"
        " r_squared, n, residual_std_error, points_json, sw_version, written_at) VALUES (1, "
        "'bending', 0.01, 0,"
        " 1e-4, 1e-6, 0.999, 2, 1e-6, '[[0,0],[1,0.01]]', '0.0.1', '2025-01-01T00:00:00Z')");
    ins("INSERT INTO test_series(name, specimen_id, kind, sw_version, written_at) VALUES ('s', 1,"
        " 'constant_velocity', '0.0.1', '2025-01-01T00:00:00Z')");
    for (int i = 0; i < 5; ++i) {
        Statement st(
            c,
            "INSERT INTO runs(series_id, sequence, started_at, ended_at, status, velocity_mps,"
            " root_angle_rad, output_unit, bending_calibration_id, sw_version, written_at)"
            " VALUES (1, ?, ?, ?, 'complete', ?, 0.1, 'mV/V', 1, '0.0.1', '2025-01-01T00:00:00Z')");
        const std::string t0 = "2025-01-01T10:0" + std::to_string(i) + ":00Z";
        st.bindAll(i, t0, t0, 10.0 + i).run();
    }
    Statement th(c,
                 "INSERT INTO time_histories(run_id, channel, sample_rate_hz, sample_count, "
                 "samples, sw_version,"
                 " written_at) VALUES (1, 'bending', 100, 2, ?, '0.0.1', '2025-01-01T00:00:00Z')");
    const double s[2] = {1.0, 2.0};
    th.bindBlob(1, s, sizeof s).run();
    ins("INSERT INTO airfoil_frames(name, chord_m, mach, reduced_frequency, alpha_mean_deg, "
        "alpha_amplitude_deg,"
        " sw_version, written_at) VALUES ('8019', 0.61, 0.3, 0.1, 10, 10, '0.0.1', "
        "'2025-01-01T00:00:00Z')");
    t.commit();
}
}  // namespace

TEST(Migrations, Version1FileMigratesToLatestKeepingEveryRow) {
    TempFile f("v1");
    buildVersion1(f.path);
    Database db(f.path);  // migrates
    EXPECT_EQ(db.migratedFrom(), 1);
    EXPECT_EQ(db.schemaVersion(), kLatestSchemaVersion);
    auto& c = db.connection();
    EXPECT_EQ(count(c, "materials"), 1);
    EXPECT_EQ(count(c, "specimens"), 1);
    EXPECT_EQ(count(c, "strain_gauges"), 1);
    EXPECT_EQ(count(c, "calibrations"), 1);
    EXPECT_EQ(count(c, "test_series"), 1);
    EXPECT_EQ(count(c, "runs"), 5);
    EXPECT_EQ(count(c, "time_histories"), 1);
    EXPECT_EQ(count(c, "airfoil_frames"), 1);
    // Version 2's additions exist and the v1 runs read back through the current repository.
    EXPECT_EQ(count(c, "metadata"), 0);
    EXPECT_EQ(count(c, "predictions"), 0);
    auto runs = RunRepository(c).forSeries(1);
    ASSERT_EQ(runs.size(), 5u);
    EXPECT_EQ(runs[4].velocity, 14.0);
    EXPECT_FALSE(runs[4].simulated);
    EXPECT_EQ(runs[0].bendingCalibrationId, 1);
    EXPECT_EQ(checkDatabase(f.path).integrity, "ok");
}

TEST(Migrations, OlderSchemaIsReportedNotMigratedWhenAskedNotTo) {
    TempFile f("v1b");
    buildVersion1(f.path);
    OpenOptions o;
    o.migrate = false;
    EXPECT_THROW(Database(f.path, o), DbError);
    EXPECT_EQ(inspectDatabaseFile(f.path), 1);
    auto r = checkDatabase(f.path);
    EXPECT_EQ(r.schemaVersion, 1);
    EXPECT_TRUE(r.ok);
}

namespace {
// Opening must refuse with a message containing `word` and leave the file's bytes unchanged.
void expectRefusedUntouched(const std::string& path, const std::string& word) {
    const std::string before = dbtest::slurp(path);
    try {
        Database db(path);
        ADD_FAILURE() << "opened " << path;
    } catch (const DbError& e) {
        EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
    EXPECT_THROW(checkDatabase(path), DbError);
    EXPECT_EQ(dbtest::slurp(path), before) << "file was modified";
}
}  // namespace

TEST(Migrations, RefusesNewerForeignAndDamagedFilesLeavingThemUntouched) {
    TempFile good("good");
    {
        Database db(good.path);
        Transaction t(db.connection());
        for (int i = 0; i < 300; ++i) {
            Statement st(
                db.connection(),
                "INSERT INTO metadata(entity, entity_id, key, value_json, sw_version,"
                " written_at) VALUES ('x', ?, 'k', '\"padding padding padding\"', 'v', 't')");
            st.bind(1, i).run();
        }
        t.commit();
    }
    const std::string bytes = dbtest::slurp(good.path);
    ASSERT_GT(bytes.size(), 8192u);

    TempFile newer("newer");
    {
        Connection c(newer.path);
        migrateTo(c);
        c.setUserVersion(kLatestSchemaVersion + 1);
    }
    expectRefusedUntouched(newer.path, "newer FlutterLab");

    TempFile foreign("foreign");
    {
        Connection c(foreign.path);
        c.exec("CREATE TABLE t(x); INSERT INTO t VALUES (1)");
    }
    expectRefusedUntouched(foreign.path, "not a FlutterLab database");

    TempFile text("text");
    dbtest::spit(text.path, "name,kind\nAS4,ply\n");
    expectRefusedUntouched(text.path, "not an SQLite database");

    TempFile zero("zero");
    dbtest::spit(zero.path, std::string(bytes.size(), '\0'));
    expectRefusedUntouched(zero.path, "not an SQLite database");

    std::mt19937 rng(42);
    TempFile noise("noise");
    std::string r(bytes.size(), '\0');
    for (auto& ch : r) ch = static_cast<char>(rng());
    dbtest::spit(noise.path, r);
    expectRefusedUntouched(noise.path, "not an SQLite database");

    // Random bytes behind a valid header, and a truncated file: corrupt, refused.
    TempFile scrambled("scrambled");
    std::string s = bytes;
    for (size_t i = 4096; i < s.size(); ++i) s[i] = static_cast<char>(rng());
    dbtest::spit(scrambled.path, s);
    expectRefusedUntouched(scrambled.path, "corrupt");

    TempFile truncated("truncated");
    dbtest::spit(truncated.path, bytes.substr(0, bytes.size() / 2 + 100));
    expectRefusedUntouched(truncated.path, "truncated");
    // The truncation is caught from the header alone, also where quick_check is skipped (large
    // files).
    OpenOptions big;
    big.quickCheckLimitBytes = 0;
    EXPECT_THROW(Database(truncated.path, big), DbError);
    EXPECT_NO_THROW(Database(good.path, big));

    TempFile tiny("tiny");
    dbtest::spit(tiny.path, bytes.substr(0, 50));
    expectRefusedUntouched(tiny.path, "not an SQLite database");

    // An empty file is refused when creating is not allowed; nothing else is written.
    TempFile empty("empty");
    dbtest::spit(empty.path, "");
    OpenOptions o;
    o.create = false;
    EXPECT_THROW(Database(empty.path, o), DbError);
    EXPECT_EQ(dbtest::slurp(empty.path), "");
}
