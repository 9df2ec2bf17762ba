// The repositories enforce the records' rules on every insert and update (so CSV import, JSON
// import, the GUI and the CLI get one answer), and the rules that need the database in the same
// transaction. Records stored before a rule existed stay readable, `db check` lists them, an
// edit must make them valid, and writing back exactly the replaced version (undo) is allowed.
#include "Backends.h"
#include "Fixtures.h"
#include "TestDb.h"
#include "core/common/Error.h"
#include "db/Database.h"
#include "db/DemoDatabase.h"
#include "db/LabCsv.h"
#include "db/Migrations.h"
#include "db/RecordCheck.h"

#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::db;
using dbtest::TempFile;

namespace {
template <class F> std::string refusal(F f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(accepted)";
}
std::int64_t count(Connection& c, const char* table) {
    Statement st(c, (std::string("SELECT count(*) FROM ") + table).c_str());
    st.step();
    return st.getInt(0);
}
// Stores a specimen as an older program could have, bypassing today's rules.
void storeRaw(Connection& c, const std::string& code, const std::string& layup) {
    Statement st(c, "INSERT INTO specimens(code, layup, kind, free_length_m, chord_m, plies,"
                    " ply_material_id, fairing, fairing_start, thickness_ratio, k22c_provenance,"
                    " notes, sw_version, written_at) SELECT ?, ?, 'plate', 0.305, 0.076, 6, id,"
                    " 'none', 0.1667, 0, '', '', '0.0.1', '2025-01-01T00:00:00Z'"
                    " FROM materials WHERE kind = 'ply' LIMIT 1");
    st.bindAll(code, layup).run();
}
}  // namespace

namespace {
class RecordRulesRepository : public dbtest::BothBackends {};
INSTANTIATE_BOTH_BACKENDS(RecordRulesRepository);
}  // namespace

TEST_P(RecordRulesRepository, SpecimenWithABadLayupIsRefusedAtEntryAndNothingWritten) {
    const dbtest::Target f{target("rules_layup")};
    Database db(f.path);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    SpecimenRepository sr(c);
    auto s = structure::bundledSpecimen("P-0290");
    s.code = "P-NEW";
    s.layup = "[0_2/9O]s";  // letter O for zero: the GUI editor saved it before
    EXPECT_NE(refusal([&] {
                  sr.insert(s);
              }).find("specimen P-NEW layup = [0_2/9O]s: column 7: unexpected character 'O'"),
              std::string::npos);
    EXPECT_FALSE(sr.find("P-NEW"));
    // An update is held to the same rules; the stored record is unchanged.
    auto p = *sr.find("P-0290");
    p.layup = "[0_2/90";
    EXPECT_NE(refusal([&] { sr.update(p); }).find("specimen P-0290 layup = [0_2/90: column 8"),
              std::string::npos);
    EXPECT_EQ(sr.find("P-0290")->layup, "[0_2/90]s");
    p.layup = "[0_2/90]s";
    p.plies = 8;
    EXPECT_NE(refusal([&] { sr.update(p); }).find("must equal the 6 plies"), std::string::npos);
    s = structure::bundledSpecimen("P-0290");
    s.code = "A/B";  // a path separator: export could not keep it apart from "A_B"
    EXPECT_NE(refusal([&] { sr.insert(s); }).find("must not contain the path separators"),
              std::string::npos);
    EXPECT_EQ(count(c, "specimens"), 10);
}

TEST_P(RecordRulesRepository, ImportSpecimensRefusesEachBadLayupWithItsColumn) {
    const dbtest::Target f{target("rules_import")};
    Database db(f.path);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    const std::string header = "id,layup,kind,free_length_m,chord_m,plies,fairing,"
                               "fairing_start_fraction,notes\n";
    for (const char* layup : {"[0_2/90", "[0/q]s", "[]s", "[999]s", "[0_0]s", "[90.5/0]s"}) {
        const std::string csv =
            header + "X-1," + std::string(layup) + ",plate,0.305,0.076,0,none,,\n";
        const std::string got = refusal([&] { importCsv(c, CsvEntity::Specimens, csv); });
        EXPECT_NE(got.find("specimen X-1 layup = " + std::string(layup) + ": column "),
                  std::string::npos)
            << layup << " -> " << got;
    }
    // The lab format is held to the same rule.
    const std::string lab = "code,layup,kind,free_length_mm,chord_mm\nX-2,[0/q]s,plate,305,76\n";
    EXPECT_NE(refusal([&] {
                  importCsv(c, CsvEntity::Specimens, lab);
              }).find("specimen X-2 layup = [0/q]s: column 4: unexpected character 'q'"),
              std::string::npos);
    EXPECT_EQ(count(c, "specimens"), 10);
}

TEST_P(RecordRulesRepository, RunCalibrationsMustBeOfTheSeriesSpecimen) {
    const dbtest::Target f{target("rules_run")};
    Database db(f.path);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    CalibrationRepository cr(c);
    const auto wBend = cr.insert(dbtest::calibration("W-0290", 0.01));
    auto pk = dbtest::calibration("P-0290", 0.02);
    const auto pBend = cr.insert(pk);
    pk.channel = lab::GaugeChannel::Torsion;
    const auto pTors = cr.insert(pk);
    const auto sid = SeriesRepository(c).insert(dbtest::series("P-0290", "P sweep"));
    RunRepository rr(c);
    auto r = dbtest::run(sid, 1);
    r.bendingCalibrationId = wBend;  // accepted before: a P-0290 run on W-0290's calibration
    EXPECT_EQ(refusal([&] { rr.insert(r); }),
              "run 1 of series 'P sweep' bending calibration id = " + std::to_string(wBend) +
                  ": is a calibration of specimen W-0290, not of the series' specimen P-0290");
    r.bendingCalibrationId = pTors;
    EXPECT_NE(refusal([&] { rr.insert(r); }).find("is a torsion calibration, not a bending one"),
              std::string::npos);
    r.bendingCalibrationId = 999;
    EXPECT_NE(refusal([&] { rr.insert(r); }).find("999: is not a calibration in the database"),
              std::string::npos);
    EXPECT_EQ(count(c, "runs"), 0);
    r.bendingCalibrationId = pBend;
    r.torsionCalibrationId = pTors;
    r.id = rr.insert(r);
    // An update is held to the same rule.
    r.bendingCalibrationId = wBend;
    EXPECT_NE(refusal([&] { rr.update(r); }).find("is a calibration of specimen W-0290"),
              std::string::npos);
    EXPECT_EQ(rr.find(r.id)->bendingCalibrationId, pBend);
    // A run that names its specimen must name the series'.
    auto r2 = dbtest::run(sid, 2);
    r2.specimenCode = "W-0290";
    EXPECT_EQ(refusal([&] { rr.insert(r2); }),
              "run 2 of series 'P sweep' specimen = W-0290: must be the series' specimen "
              "(P-0290)");
    // The series cannot move to another specimen under its runs.
    auto s = *SeriesRepository(c).find(sid);
    s.specimenCode = "W-0290";
    EXPECT_NE(refusal([&] {
                  SeriesRepository(c).update(s);
              }).find("cannot change while the series has runs (recorded on specimen P-0290)"),
              std::string::npos);
}

TEST_P(RecordRulesRepository, CalibrationGaugeAndStaticTestMustBeOfItsSpecimen) {
    const dbtest::Target f{target("rules_cal")};
    Database db(f.path);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    const auto g = GaugeRepository(c).insert(dbtest::gauge("W-0290", "G1"));
    const auto t = StaticTestRepository(c).insert(dbtest::staticTest("W-0290"));
    auto k = dbtest::calibration("P-0290", 0.02);
    k.gaugeId = g;
    EXPECT_NE(refusal([&] {
                  CalibrationRepository(c).insert(k);
              }).find("gauge id = " + std::to_string(g) + ": is a gauge of specimen W-0290"),
              std::string::npos);
    k.gaugeId = 0;
    k.staticTestId = t;
    EXPECT_NE(refusal([&] {
                  CalibrationRepository(c).insert(k);
              }).find("is a static test of specimen W-0290"),
              std::string::npos);
    EXPECT_EQ(count(c, "calibrations"), 0);
}

TEST_P(RecordRulesRepository, RunsCsvNamingAnotherSpecimenForTheSeriesIsRefusedAtItsRow) {
    const dbtest::Target f{target("rules_runs_csv")};
    Database db(f.path);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    const std::string head = "series,specimen,series_kind,sequence,started_at,status,"
                             "velocity_m_s,root_angle_deg,output_unit\n";
    std::string csv = head + "S,P-0290,constant_root_angle,0,2026-03-01T10:00:00Z,running,10,5,V\n";
    for (int i = 1; i <= 7; ++i)  // rows 2-8 (lines 3-9) name W-0290: filed under P-0290 before
        csv += "S,W-0290,constant_root_angle," + std::to_string(i) + ",2026-03-01T10:0" +
               std::to_string(i) + ":00Z,running,10,5,V\n";
    const std::string got = refusal([&] { importCsv(c, CsvEntity::Runs, csv); });
    EXPECT_NE(got.find("line 3 specimen = W-0290: must be the specimen of series 'S' on its "
                       "first row (P-0290)"),
              std::string::npos)
        << got;
    EXPECT_EQ(count(c, "runs"), 0);
    EXPECT_EQ(count(c, "test_series"), 0);
}

TEST(RecordRulesRepositoryFile, StoredRecordsBreakingARuleStayReadableAndDbCheckListsThem) {
    TempFile f("rules_legacy");
    {
        Database db(f.path);
        auto& c = db.connection();
        dbtest::fillBundled(c);
        storeRaw(c, "OLD-1", "[0_2/90");
        EXPECT_EQ(SpecimenRepository(c).find("OLD-1")->layup, "[0_2/90");  // still readable
        const auto problems = checkRecords(c);
        ASSERT_EQ(problems.size(), 1u);
        EXPECT_EQ(problems[0].record, "specimen OLD-1");
        EXPECT_NE(problems[0].rule.find("specimen OLD-1 layup = [0_2/90: column 8"),
                  std::string::npos);
    }
    const auto report = checkDatabase(f.path);
    EXPECT_FALSE(report.ok);
    ASSERT_EQ(report.invalidRecords.size(), 1u);
    EXPECT_EQ(report.invalidRecords[0].first, "specimen OLD-1");
}

TEST_P(RecordRulesRepository, AnEditMustMakeAStoredRecordValidButUndoMayRestoreIt) {
    const dbtest::Target f{target("rules_undo")};
    Database db(f.path);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    storeRaw(c, "OLD-1", "[0/q]s");
    SpecimenRepository sr(c);
    const auto before = *sr.find("OLD-1");
    auto edited = before;
    edited.notes = "re-measured";  // the layup is still bad: refused
    EXPECT_NE(refusal([&] { sr.update(edited); }).find("layup = [0/q]s: column 4"),
              std::string::npos);
    edited.layup = "[0_2/90]s";  // the 6 plies stored
    std::int64_t version = 0;
    EXPECT_NO_THROW(version = sr.update(edited));
    EXPECT_EQ(sr.find("OLD-1")->layup, "[0_2/90]s");
    // Undo writes back exactly the version it replaced, bad layup and all (as an edit of the
    // version the edit stored).
    auto undo = before;
    undo.rowVersion = version;
    EXPECT_NO_THROW(version = sr.update(undo));
    EXPECT_EQ(sr.find("OLD-1")->layup, "[0/q]s");
    // Anything else that breaks the rule is still refused.
    auto other = before;
    other.rowVersion = version;
    other.notes = "changed";
    EXPECT_THROW(sr.update(other), InputError);
}

TEST_P(RecordRulesRepository, RecordsOfEveryKindFromTheFixturesBreakNoRule) {
    const dbtest::Target f{target("rules_demo")};
    Database db(f.path);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    GaugeRepository(c).insert(dbtest::gauge("P-0290", "A1"));
    StaticTestRepository(c).insert(dbtest::staticTest("P-0290"));
    VibrationRepository(c).insert(dbtest::vibration("P-0290"));
    const auto sid = SeriesRepository(c).insert(dbtest::series("P-0290", "S"));
    for (int i = 0; i < 3; ++i) RunRepository(c).insert(dbtest::run(sid, i));
    EXPECT_TRUE(checkRecords(c).empty());
}

TEST(RecordRulesRepositoryFile, TheDemoDatabaseBreaksNoRule) {
    TempFile f("rules_demo");
    buildDemoDatabase(f.path, "/nonexistent/frames", nullptr);
    const auto report = checkDatabase(f.path);
    for (const auto& [record, rule] : report.invalidRecords)
        ADD_FAILURE() << record << ": " << rule;
    EXPECT_TRUE(report.ok);
}

TEST(RecordRulesRepositoryFile, AVersion1FileBreakingTodaysRulesMigratesAndIsListed) {
    TempFile f("rules_v1");
    {
        Connection c(f.path);
        migrateTo(c, 1);
        Transaction t(c);
        auto ins = [&](const char* sql) { Statement(c, sql).run(); };
        ins("INSERT INTO materials(name, kind, e_l_pa, e_t_pa, nu_lt, g_lt_pa, density_kg_m3,"
            " ply_thickness_m, status, source, sw_version, written_at) VALUES ('AS4', 'ply',"
            " 98e9, 7.9e9, 0.28, 5.6e9, 1520, 1.34e-4, 'nominal', 'v1', '0.0.1', '2025-01-01')");
        for (const char* sp : {"'P-1', '[0/q]s'", "'W-1', '[0_2/90]s'"})
            ins((std::string("INSERT INTO specimens(code, layup, kind, free_length_m, chord_m,"
                             " plies, ply_material_id, fairing, fairing_start, thickness_ratio,"
                             " sw_version, written_at) VALUES (") +
                 sp + ", 'plate', 0.305, 0.076, 0, 1, 'none', 0.1667, 0, '0.0.1', '2025-01-01')")
                    .c_str());
        ins("INSERT INTO calibrations(specimen_id, channel, slope, intercept, slope_std_error,"
            " intercept_std_error, r_squared, n, residual_std_error, points_json, sw_version,"
            " written_at) VALUES (2, 'bending', 0.01, 0, 1e-4, 1e-6, 0.999, 2, 1e-6,"
            " '[[0,0],[1,0.01]]', '0.0.1', '2025-01-01')");
        ins("INSERT INTO test_series(name, specimen_id, kind, sw_version, written_at) VALUES"
            " ('s', 1, 'constant_velocity', '0.0.1', '2025-01-01')");
        ins("INSERT INTO runs(series_id, sequence, started_at, ended_at, status, velocity_mps,"
            " root_angle_rad, output_unit, bending_calibration_id, sw_version, written_at)"
            " VALUES (1, 0, '2025-01-01T10:00:00Z', '2025-01-01T10:00:00Z', 'complete', 10,"
            " 0.1, 'mV/V', 1, '0.0.1', '2025-01-01')");
        t.commit();
    }
    {
        Database db(f.path);  // migrates: the old rows are not held to today's rules
        EXPECT_EQ(db.migratedFrom(), 1);
        EXPECT_EQ(SpecimenRepository(db.connection()).find("P-1")->layup, "[0/q]s");
        EXPECT_EQ(RunRepository(db.connection()).forSeries(1).at(0).bendingCalibrationId, 1);
    }
    const auto report = checkDatabase(f.path);
    ASSERT_EQ(report.invalidRecords.size(), 2u);
    EXPECT_EQ(report.invalidRecords[0].first, "specimen P-1");
    EXPECT_EQ(report.invalidRecords[1].second,
              "run 0 of series 's' bending calibration id = 1: is a calibration of specimen W-1,"
              " not of the series' specimen P-1");
}
