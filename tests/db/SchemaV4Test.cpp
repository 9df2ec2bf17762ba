// Schema version 4: the fitted K22^C (2-13) stored with the specimen — value, standard error,
// the static tests it came from and the Ritz modes of the fit (SpecimenRepository::
// storeCubicTorsion / cubicTorsionRecord) — and the migration 3 -> 4.
#include "Fixtures.h"
#include "TestDb.h"
#include "core/common/Error.h"
#include "db/Database.h"
#include "db/Migrations.h"
#include "db/RepoSupport.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"

#include <cmath>
#include <functional>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::db;
using dbtest::errorOf;
using dbtest::TempFile;

namespace {

// A version-3 file with one specimen whose K22^C was typed in by hand.
void buildVersion3(const std::string& path) {
    Connection c(path);
    migrateTo(c, 3);
    ASSERT_EQ(c.userVersion(), 3);
    Statement(c, "INSERT INTO materials(name, kind, e_l_pa, e_t_pa, nu_lt, g_lt_pa, density_kg_m3,"
                 " ply_thickness_m, status, sw_version, written_at) VALUES ('AS4', 'ply', 98e9,"
                 " 7.9e9, 0.28, 5.6e9, 1520, 1.34e-4, 'nominal', 'v3', 'x')")
        .run();
    Statement(c, "INSERT INTO specimens(code, layup, kind, free_length_m, chord_m, plies,"
                 " ply_material_id, fairing, fairing_start, thickness_ratio, k22c, k22c_provenance,"
                 " sw_version, written_at) VALUES ('P-0290', '[0_2/90]s', 'plate', 0.305, 0.076, 6,"
                 " 1, 'none', 0.1667, 0, 12.5, 'typed in from the thesis', 'v3', 'x')")
        .run();
}

calibration::CubicTorsionRecord record(std::vector<std::int64_t> tests) {
    calibration::CubicTorsionRecord r;
    r.value = 1.5e5;
    r.standardError = 5.5e3;
    r.staticTests = std::move(tests);
    r.modes = 5;
    r.points = 8;
    return r;
}

struct TwoSpecimenDb {
    TempFile f{"v4"};
    Database db{f.path};
    Connection& c = db.connection();
    std::int64_t w1 = 0, w2 = 0, p1 = 0;  // static tests of W-0290 (2) and P-0290 (1)
    TwoSpecimenDb() {
        dbtest::fillBundled(c);
        StaticTestRepository st(c);
        auto t = dbtest::staticTest("W-0290");
        w1 = st.insert(t);
        t.label = "moment 1";
        w2 = st.insert(t);
        p1 = st.insert(dbtest::staticTest("P-0290"));
    }
};
}  // namespace

TEST(SchemaV4, Version3FileMigratesAndKeepsAHandGivenK22cWithoutAFit) {
    TempFile f("v3");
    buildVersion3(f.path);
    Database db(f.path);
    EXPECT_EQ(db.migratedFrom(), 3);
    EXPECT_EQ(db.schemaVersion(), kLatestSchemaVersion);  // 3 -> 4 -> 5
    SpecimenRepository sr(db.connection());
    const auto s = sr.find("P-0290");
    ASSERT_TRUE(s);
    EXPECT_EQ(s->cubicTorsionStiffness, 12.5);
    EXPECT_EQ(s->cubicTorsionProvenance, "typed in from the thesis");
    // No standard error, static tests or modes: not a fit.
    EXPECT_FALSE(sr.cubicTorsionRecord("P-0290"));
    Statement st(db.connection(),
                 "SELECT k22c_std_error IS NULL, k22c_static_tests, k22c_modes IS NULL"
                 " FROM specimens");
    ASSERT_TRUE(st.step());
    EXPECT_EQ(st.getInt(0), 1);
    EXPECT_EQ(st.getText(1), "");
    EXPECT_EQ(st.getInt(2), 1);
}

TEST(SchemaV4, MigrationStepIsOneTransaction) {
    // A version-3 file on which the step to 4 fails half-way (a column the step adds exists
    // already) stays at version 3 with none of the step's columns.
    TempFile f("v3fail");
    buildVersion3(f.path);
    Connection c(f.path);
    c.exec("ALTER TABLE specimens ADD COLUMN k22c_modes INTEGER");
    EXPECT_THROW(migrate3to4(c), DbError);
    EXPECT_EQ(c.userVersion(), 3);
    EXPECT_THROW(Statement(c, "SELECT k22c_std_error FROM specimens"), DbError);
}

TEST(SchemaV4, StoredFitRoundTripsWithItsStaticTests) {
    TwoSpecimenDb t;
    SpecimenRepository sr(t.c);
    sr.storeCubicTorsion("W-0290", record({t.w1, t.w2}));
    const auto s = sr.find("W-0290");
    ASSERT_TRUE(s);
    EXPECT_EQ(s->cubicTorsionStiffness, 1.5e5);  // what the model's --cubic uses
    EXPECT_NE(s->cubicTorsionProvenance.find("fitted to static tests " + std::to_string(t.w1) +
                                             ", " + std::to_string(t.w2)),
              std::string::npos)
        << s->cubicTorsionProvenance;
    const auto r = sr.cubicTorsionRecord("W-0290");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->value, 1.5e5);
    EXPECT_EQ(r->standardError, 5.5e3);
    EXPECT_EQ(r->staticTests, (std::vector<std::int64_t>{t.w1, t.w2}));
    EXPECT_EQ(r->modes, 5);
    EXPECT_EQ(r->points, 8);  // 4 + 4 points stored in the two tests
    // The other specimens keep theirs (none).
    EXPECT_FALSE(sr.cubicTorsionRecord("P-0290"));
    EXPECT_FALSE(sr.find("P-0290")->cubicTorsionStiffness);
}

TEST(SchemaV4, UpdatingTheValueByHandClearsTheFitAndOtherUpdatesKeepIt) {
    TwoSpecimenDb t;
    SpecimenRepository sr(t.c);
    sr.storeCubicTorsion("W-0290", record({t.w1}));
    auto s = *sr.find("W-0290");
    s.notes = "re-measured mass";
    s.rowVersion = sr.update(s);
    ASSERT_TRUE(sr.cubicTorsionRecord("W-0290"));
    EXPECT_EQ(sr.cubicTorsionRecord("W-0290")->staticTests, std::vector<std::int64_t>{t.w1});
    s.cubicTorsionStiffness = 2e5;
    s.cubicTorsionProvenance = "typed in";
    sr.update(s);
    EXPECT_EQ(sr.find("W-0290")->cubicTorsionStiffness, 2e5);
    EXPECT_FALSE(sr.cubicTorsionRecord("W-0290"));  // the fit no longer describes the value
}

TEST(SchemaV4, BadFitRecordsNameTheFieldAndWriteNothing) {
    TwoSpecimenDb t;
    SpecimenRepository sr(t.c);
    const std::string before = fingerprint(*sr.find("W-0290"));
    auto bad = record({t.w1});
    bad.standardError = -1;
    EXPECT_NE(errorOf([&] { sr.storeCubicTorsion("W-0290", bad); }).find("K22^C standard error"),
              std::string::npos);
    bad = record({});
    EXPECT_NE(errorOf([&] { sr.storeCubicTorsion("W-0290", bad); }).find("K22^C static tests"),
              std::string::npos);
    bad = record({t.w1, t.w1});
    EXPECT_NE(errorOf([&] { sr.storeCubicTorsion("W-0290", bad); }).find("more than once"),
              std::string::npos);
    bad = record({t.w1});
    bad.modes = 1;
    EXPECT_NE(errorOf([&] { sr.storeCubicTorsion("W-0290", bad); }).find("K22^C Ritz modes"),
              std::string::npos);
    bad = record({t.w1});
    bad.value = std::nan("");
    EXPECT_NE(errorOf([&] { sr.storeCubicTorsion("W-0290", bad); }).find("K22^C"),
              std::string::npos);
    // Another specimen's static test, and an unknown specimen.
    const std::string other = errorOf([&] { sr.storeCubicTorsion("W-0290", record({t.p1})); });
    EXPECT_NE(other.find("is not a static test of specimen W-0290"), std::string::npos) << other;
    EXPECT_NE(errorOf([&] { sr.storeCubicTorsion("X-1", record({t.w1})); }).find("X-1"),
              std::string::npos);
    EXPECT_EQ(fingerprint(*sr.find("W-0290")), before);
    EXPECT_FALSE(sr.cubicTorsionRecord("W-0290"));
}

TEST(SchemaV4, AFitThatDidNotConvergeMakesNoRecord) {
    calibration::StiffnessCorrelation fit;
    fit.n = 10;
    fit.status.stop(SolverReason::MaxIterations, "iteration limit");
    EXPECT_THROW(calibration::cubicTorsionRecord(fit, {1}, 5), InputError);
    fit.status.converged = true;
    fit.status.stop(SolverReason::Converged, "converged");
    fit.cubicTorsion = 1e5;
    fit.cubicTorsionSE = 1e3;
    const auto r = calibration::cubicTorsionRecord(fit, {3, 4}, 5);
    EXPECT_EQ(r.value, 1e5);
    EXPECT_EQ(r.points, 10);
}
