// Schema version 3 and the session-2 db API: migration 2 -> 3 with the back-fill of the
// `simulated` columns, saveCopy, update/remove on the repositories, run owner and recovery.
#include "Fixtures.h"
#include "TestDb.h"
#include "core/common/Error.h"
#include "db/Database.h"
#include "db/GaugeRepository.h"
#include "db/LabCsv.h"
#include "db/Migrations.h"
#include "db/RepoSupport.h"
#include "db/SpecimenJson.h"
#include "db/TimeHistoryRepository.h"

#include <cmath>
#include <functional>
#include <gtest/gtest.h>
#include <sys/stat.h>

using namespace flutter;
using namespace flutter::db;
using dbtest::errorOf;
using dbtest::TempFile;

namespace {
std::int64_t scalar(Connection& c, const char* sql) {
    Statement st(c, sql);
    st.step();
    return st.getInt(0);
}
bool exists(const std::string& p) {
    struct stat st {};
    return ::stat(p.c_str(), &st) == 0;
}

// A version-2 file made by the version-2 migration path, holding what version 2 of the rig
// wrote: records marked simulated by words only, and one real record of each kind.
void buildVersion2(const std::string& path) {
    Connection c(path);
    migrateTo(c, 2);
    ASSERT_EQ(c.userVersion(), 2);
    Transaction t(c);
    auto ins = [&](const char* sql) { Statement(c, sql).run(); };
    ins("INSERT INTO materials(name, kind, e_l_pa, e_t_pa, nu_lt, g_lt_pa, density_kg_m3, "
        "ply_thickness_m, status,"
        " sw_version, written_at) VALUES ('AS4', 'ply', 98e9, 7.9e9, 0.28, 5.6e9, 1520, 1.34e-4, "
        "'nominal', 'v2', 'x')");
    ins("INSERT INTO specimens(code, layup, kind, free_length_m, chord_m, plies, ply_material_id, "
        "fairing,"
        " fairing_start, thickness_ratio, sw_version, written_at) VALUES ('P-0290', '[0_2/90]s', "
        "'plate', 0.305,"
        " 0.076, 6, 1, 'none', 0.1667, 0, 'v2', 'x')");
    // static tests 1 (SIMULATED label), 2 (notes only), 3 (operator only), 4 (real)
    ins("INSERT INTO static_tests(specimen_id, label, operator, load_chord_position, output_unit, "
        "notes, sw_version,"
        " written_at) VALUES (1, 'SIMULATED force 1', 'simulated rig', 0.5, 'V', 'simulated = "
        "true. rig', 'v2', 'x'),"
        " (1, 'moment A', '', 0.5, 'V', 'simulated = true. Simulated rig (never data)', 'v2', 'x'),"
        " (1, 'moment B', 'Simulated Rig', 0.5, 'V', '', 'v2', 'x'),"
        " (1, 'bending 1', 'J. Dunn', 0.25, 'mV/V', 'a real test; not simulated', 'v2', 'x')");
    ins("INSERT INTO calibrations(specimen_id, channel, static_test_id, slope, intercept, "
        "slope_std_error,"
        " intercept_std_error, r_squared, n, residual_std_error, points_json, operator, "
        "sw_version, written_at)"
        " VALUES (1, 'bending', 1, 0.01, 0, 1e-4, 1e-6, 0.999, 2, 1e-6, '[[0,0],[1,0.01]]', "
        "'simulated rig', 'v2', 'x'),"
        " (1, 'torsion', 2, 0.02, 0, 1e-4, 1e-6, 0.999, 2, 1e-6, '[[0,0],[1,0.02]]', '', 'v2', "
        "'x'),"
        " (1, 'bending', 4, 0.03, 0, 1e-4, 1e-6, 0.999, 2, 1e-6, '[[0,0],[1,0.03]]', 'K. D.', "
        "'v2', 'x')");
    ins("INSERT INTO vibration_tests(specimen_id, method, operator, notes, sw_version, written_at) "
        "VALUES"
        " (1, 'sweep', 'simulated rig', 'simulated = true. SIMULATED vibration test', 'v2', 'x'),"
        " (1, 'pluck', 'J. Dunn', '', 'v2', 'x')");
    ins("INSERT INTO vibration_modes(vibration_test_id, sequence, label, frequency_hz, sw_version, "
        "written_at)"
        " VALUES (1, 0, 'mode 1', 4.1, 'v2', 'x'), (2, 0, '1B', 4.3, 'v2', 'x')");
    ins("INSERT INTO test_series(name, specimen_id, kind, operator, notes, sw_version, written_at) "
        "VALUES"
        " ('SIMULATED P-0290 root angle 2 deg', 1, 'constant_root_angle', 'simulated rig', "
        "'simulated = true.', 'v2', 'x'),"
        " ('real sweep', 1, 'constant_velocity', 'J. Dunn', '', 'v2', 'x')");
    ins("INSERT INTO runs(series_id, sequence, started_at, ended_at, status, abort_reason, "
        "velocity_mps,"
        " root_angle_rad, output_unit, simulated, sw_version, written_at) VALUES"
        " (1, 1, '2026-01-01T10:00:00Z', '2026-01-01T10:00:00Z', 'complete', '', 30, 0.03, 'V', 1, "
        "'v2', 'x'),"
        " (1, 2, '2026-01-01T10:10:00Z', '2026-01-01T10:10:00Z', 'aborted',"
        "  'simulated: tip twist beyond 30 deg at t = 1.2 s (the simulated wing diverged)', 37, "
        "0.03, 'V', 1, 'v2', 'x'),"
        " (2, 1, '2026-01-02T10:00:00Z', '', 'running', '', 20, 0, 'mV/V', 0, 'v2', 'x')");
    t.commit();
}
}  // namespace

TEST(SchemaV3, Version2FileMigratesAndBackFillsTheSimulatedColumns) {
    TempFile f("v2");
    buildVersion2(f.path);
    Database db(f.path);
    EXPECT_EQ(db.migratedFrom(), 2);
    EXPECT_EQ(db.schemaVersion(), kLatestSchemaVersion);  // 2 -> 3 -> 4
    auto& c = db.connection();
    // Every row kept.
    EXPECT_EQ(scalar(c, "SELECT count(*) FROM static_tests"), 4);
    EXPECT_EQ(scalar(c, "SELECT count(*) FROM calibrations"), 3);
    EXPECT_EQ(scalar(c, "SELECT count(*) FROM runs"), 3);
    EXPECT_EQ(scalar(c, "SELECT count(*) FROM vibration_mode_points"), 0);
    // Back-fill: by label, by notes, by operator (any case); the real test says "not simulated"
    // in words that are not the version-2 marker and stays 0.
    auto statics = StaticTestRepository(c).forSpecimen("P-0290");
    ASSERT_EQ(statics.size(), 4u);
    for (const auto& t : statics) EXPECT_EQ(t.simulated, t.label != "bending 1") << t.label;
    // Load kind back-filled from the words version 2's calibration went by ("moment", "couple").
    for (const auto& t : statics)
        EXPECT_EQ(t.loadKind, t.label.rfind("moment", 0) == 0 ? lab::StaticLoadKind::Couple
                                                              : lab::StaticLoadKind::Force)
            << t.label;
    auto cals = CalibrationRepository(c).all();
    ASSERT_EQ(cals.size(), 3u);
    EXPECT_TRUE(cals[0].simulated);   // operator "simulated rig"
    EXPECT_TRUE(cals[1].simulated);   // fitted to a simulated static test
    EXPECT_FALSE(cals[2].simulated);  // fitted to the real one
    auto vib = VibrationRepository(c).forSpecimen("P-0290");
    ASSERT_EQ(vib.size(), 2u);
    EXPECT_TRUE(vib[0].simulated);
    EXPECT_FALSE(vib[1].simulated);
    EXPECT_TRUE(SeriesRepository(c).find("SIMULATED P-0290 root angle 2 deg")->simulated);
    EXPECT_FALSE(SeriesRepository(c).find("real sweep")->simulated);
    // Divergence back-filled from version 2's abort reason; the other runs are not diverged.
    auto runs = RunRepository(c).forSeries(1);
    ASSERT_EQ(runs.size(), 2u);
    EXPECT_FALSE(runs[0].divergenceObserved);
    EXPECT_TRUE(runs[1].divergenceObserved);
    // The running run written by version 2 has no owner: recovery aborted it on opening.
    EXPECT_EQ(db.interruptedRuns(), 1);
    EXPECT_EQ(RunRepository(c).forSeries(2).at(0).status, lab::RunStatus::Aborted);
    // Calibrations stay immutable after the trigger was recreated, simulated included.
    EXPECT_THROW(
        Statement(c, "UPDATE calibrations SET superseded_by = 3, simulated = 0 WHERE id = 1").run(),
        DbError);
    EXPECT_THROW(
        Statement(c, "UPDATE calibrations SET superseded_by = 3, slope = 1 WHERE id = 1").run(),
        DbError);
    Statement(c, "UPDATE calibrations SET superseded_by = 3 WHERE id = 1")
        .run();  // the one change allowed
    EXPECT_EQ(CalibrationRepository(c).find(1)->supersededBy, 3);
    EXPECT_TRUE(CalibrationRepository(c).find(1)->simulated);
    EXPECT_EQ(checkDatabase(f.path).integrity, "ok");
    EXPECT_EQ(checkDatabase(f.path).foreignKeyViolations, 0);
}

TEST(SchemaV3, MigrationStepIsOneTransaction) {
    // A version-2 file whose step to 3 fails half-way (a table the step creates already
    // exists) stays at version 2 with none of the new columns.
    TempFile f("v2fail");
    buildVersion2(f.path);
    {
        Connection c(f.path);
        c.exec("CREATE TABLE vibration_mode_points (x INTEGER)");
        EXPECT_THROW(migrate2to3(c), DbError);
        EXPECT_EQ(c.userVersion(), 2);
        EXPECT_THROW(Statement(c, "SELECT simulated FROM static_tests"), DbError);
    }
}

TEST(SchemaV3, NewRecordFieldsRoundTrip) {
    TempFile f("fields");
    Database db(f.path);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    auto t = dbtest::staticTest("W-0290");
    t.simulated = true;
    const auto tid = StaticTestRepository(c).insert(t);
    EXPECT_TRUE(StaticTestRepository(c).find(tid)->simulated);
    auto v = dbtest::vibration("W-0290");
    v.simulated = true;
    v.modes[1].shapePoints = {{0.1, 0.01, 0.25}, {0.2, 0.05, -0.5}, {0.3, 0.07, 1.0}};
    const auto vid = VibrationRepository(c).insert(v);
    const auto vb = VibrationRepository(c).find(vid);
    ASSERT_TRUE(vb);
    EXPECT_TRUE(vb->simulated);
    EXPECT_TRUE(vb->modes[0].shapePoints.empty());
    ASSERT_EQ(vb->modes[1].shapePoints.size(), 3u);
    EXPECT_EQ(vb->modes[1].shapePoints[1].x, 0.2);
    EXPECT_EQ(vb->modes[1].shapePoints[1].y, 0.05);
    EXPECT_EQ(vb->modes[1].shapePoints[1].amplitude, -0.5);
    auto k = dbtest::calibration("W-0290", 0.01);
    k.simulated = true;
    EXPECT_TRUE(CalibrationRepository(c).find(CalibrationRepository(c).insert(k))->simulated);
    auto s = dbtest::series("W-0290", "sim");
    s.simulated = true;
    const auto sid = SeriesRepository(c).insert(s);
    EXPECT_TRUE(SeriesRepository(c).find(sid)->simulated);
    auto r = dbtest::run(sid, 1);
    r.divergenceObserved = true;
    EXPECT_TRUE(RunRepository(c).find(RunRepository(c).insert(r))->divergenceObserved);
    // A non-finite shape amplitude is refused like any other field.
    v.modes[1].shapePoints[0].amplitude = std::nan("");
    EXPECT_THROW(VibrationRepository(c).insert(v), InputError);
}

TEST(SchemaV3, SaveCopyIsACompleteConsistentFileAndAtomic) {
    TempFile f("orig"), copy("copy");
    Database db(f.path);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    const auto sid = SeriesRepository(c).insert(dbtest::series("W-0290", "s"));
    for (int i = 1; i <= 3; ++i) RunRepository(c).insert(dbtest::run(sid, i));
    saveCopy(db, copy.path);
    EXPECT_FALSE(exists(copy.path + ".tmp-" + std::to_string(::getpid())));
    {
        const auto rep = checkDatabase(copy.path);
        EXPECT_TRUE(rep.ok);
        EXPECT_EQ(rep.integrity, "ok");
        EXPECT_EQ(rep.schemaVersion, kLatestSchemaVersion);
        EXPECT_EQ(rep.rowCounts, checkDatabase(f.path).rowCounts);
        Database other(copy.path);
        const auto a = RunRepository(c).forSeries(sid),
                   b = RunRepository(other.connection()).forSeries(sid);
        ASSERT_EQ(a.size(), b.size());
        for (size_t i = 0; i < a.size(); ++i) {
            EXPECT_EQ(a[i].startedAt, b[i].startedAt);
            EXPECT_EQ(a[i].velocity, b[i].velocity);
            EXPECT_EQ(a[i].notes, b[i].notes);
        }
    }
    // An existing destination is replaced by the complete new copy.
    RunRepository(c).insert(dbtest::run(sid, 4));
    saveCopy(db, copy.path);
    {
        Database other(copy.path);
        EXPECT_EQ(RunRepository(other.connection()).forSeries(sid).size(), 4u);
    }
    // The open file itself is refused; a missing directory fails with the path and leaves nothing.
    EXPECT_THROW(saveCopy(db, f.path), InputError);
    const std::string nowhere = dbtest::tempDir() + "/no_such_dir_flutterlab/copy.flab";
    const std::string msg = errorOf([&] { saveCopy(db, nowhere); });
    EXPECT_NE(msg.find(nowhere), std::string::npos) << msg;
    EXPECT_FALSE(exists(nowhere));
    EXPECT_FALSE(exists(nowhere + ".tmp-" + std::to_string(::getpid())));
    // A destination that cannot be written (a directory) leaves the directory as it was.
    const std::string dir =
        dbtest::tempDir() + "/flutterlab_copy_dir_" + std::to_string(::getpid());
    ::mkdir(dir.c_str(), 0700);
    EXPECT_THROW(saveCopy(db, dir), DbError);
    struct stat st {};
    EXPECT_TRUE(::stat(dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode));
    EXPECT_FALSE(exists(dir + ".tmp-" + std::to_string(::getpid())));
    ::rmdir(dir.c_str());
}

namespace {

// Materials update by name.
void updateMaterials(Connection& c) {
    MaterialRepository mr(c);
    auto ply = mr.library().plies.at(0);
    ply.E_L *= 1.05;
    ply.source = dbtest::kNasty;
    mr.update(ply);
    EXPECT_EQ(mr.findPly(ply.name)->E_L, ply.E_L);
    EXPECT_EQ(mr.findPly(ply.name)->source, dbtest::kNasty);
    auto badPly = ply;
    badPly.E_T = -1;
    EXPECT_THROW(mr.update(badPly), InputError);
    EXPECT_EQ(mr.findPly(ply.name)->E_T, ply.E_T);
    auto unknown = ply;
    unknown.name = "unobtainium";
    EXPECT_THROW(mr.update(unknown), InputError);
    auto iso = mr.library().isotropic.at(0);
    auto isoAsPly = ply;
    isoAsPly.name = iso.name;
    EXPECT_THROW(mr.update(isoAsPly), InputError);  // kind mismatch
    iso.density *= 1.1;
    mr.update(iso);
    EXPECT_EQ(mr.findIsotropic(iso.name)->density, iso.density);
}

// Specimens update by code.
void updateSpecimen(Connection& c) {
    SpecimenRepository sr(c);
    auto sp = *sr.find("W-0290");
    sp.measuredMass = 0.123;
    sp.notes = "re-weighed";
    sp.rowVersion = sr.update(sp);  // the edited copy is now the stored version
    EXPECT_EQ(sr.find("W-0290")->measuredMass, 0.123);
    auto badSp = sp;
    badSp.chord = 0;
    badSp.notes = "must not be written";
    EXPECT_THROW(sr.update(badSp), InputError);
    EXPECT_EQ(sr.find("W-0290")->notes, "re-weighed");
    auto noMat = sp;
    noMat.plyMaterial = "unobtainium";
    EXPECT_THROW(sr.update(noMat), InputError);
}

// Static tests update by id, points replaced.
void updateStaticTests(Connection& c) {
    StaticTestRepository tr(c);
    auto t = dbtest::staticTest("W-0290");
    t.id = tr.insert(t);
    t.points.pop_back();
    t.points[1].bendingOutput = 9.5;
    t.label = "bending 1 (redone)";
    tr.update(t);
    auto tb = tr.find(t.id);
    ASSERT_EQ(tb->points.size(), 3u);
    EXPECT_EQ(tb->points[1].bendingOutput, 9.5);
    EXPECT_EQ(tb->label, "bending 1 (redone)");
    auto badT = t;
    badT.loadChordPosition = 1.5;
    badT.points.clear();
    EXPECT_THROW(tr.update(badT), InputError);
    EXPECT_EQ(tr.find(t.id)->points.size(), 3u);
    badT = t;
    badT.id = 999;
    EXPECT_THROW(tr.update(badT), InputError);
    // A second test taking the first one's label is refused and writes nothing (its points stay).
    auto t2 = dbtest::staticTest("W-0290");
    t2.label = "bending 2";
    t2.id = tr.insert(t2);
    auto clash = t2;
    clash.label = t.label;
    clash.points.clear();
    EXPECT_THROW(tr.update(clash), InputError);
    EXPECT_EQ(tr.find(t2.id)->points.size(), 4u);
    EXPECT_EQ(tr.find(t2.id)->label, "bending 2");
}

// Vibration test by id: modes, node lines and shape points replaced.
void updateVibrationTest(Connection& c) {
    VibrationRepository vr(c);
    auto v = dbtest::vibration("W-0290");
    v.id = vr.insert(v);
    v.modes.pop_back();
    v.modes[0].shapePoints = {{0.1, 0.02, 1.0}};
    vr.update(v);
    auto vb = vr.find(v.id);
    ASSERT_EQ(vb->modes.size(), 1u);
    EXPECT_EQ(vb->modes[0].shapePoints.size(), 1u);
    EXPECT_EQ(scalar(c, "SELECT count(*) FROM node_line_points"), 0);  // mode 1T's went with it
    auto badV = v;
    badV.modes[0].frequency = -3;
    EXPECT_THROW(vr.update(badV), InputError);
    EXPECT_EQ(vr.find(v.id)->modes[0].frequency, 4.5);
}

// Series update by id.
void updateSeries(Connection& c) {
    SeriesRepository ser(c);
    auto s = dbtest::series("W-0290", "s1");
    s.id = ser.insert(s);
    ser.insert(dbtest::series("W-0290", "s2"));
    s.name = "s1 renamed";
    s.tunnel = "Wright Brothers";
    ser.update(s);
    EXPECT_EQ(ser.find(s.id)->tunnel, "Wright Brothers");
    auto badS = s;
    badS.modelOptionsJson = "not json";
    EXPECT_THROW(ser.update(badS), InputError);
    badS = s;
    badS.name = "s2";  // taken
    EXPECT_THROW(ser.update(badS), InputError);
    EXPECT_EQ(ser.find(s.id)->name, "s1 renamed");
}

}  // namespace

TEST(SchemaV3, UpdatesRoundTripAndInvalidUpdatesWriteNothing) {
    TempFile f("upd");
    Database db(f.path);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    ASSERT_NO_FATAL_FAILURE(updateMaterials(c));
    ASSERT_NO_FATAL_FAILURE(updateSpecimen(c));
    ASSERT_NO_FATAL_FAILURE(updateStaticTests(c));
    ASSERT_NO_FATAL_FAILURE(updateVibrationTest(c));
    ASSERT_NO_FATAL_FAILURE(updateSeries(c));
}

TEST(SchemaV3, RemoveRefusesWithDependentsAndNamesThem) {
    TempFile f("rm");
    Database db(f.path);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    StaticTestRepository tr(c);
    auto t = dbtest::staticTest("W-0290");
    t.id = tr.insert(t);
    auto k = dbtest::calibration("W-0290", 0.01);
    k.staticTestId = t.id;
    CalibrationRepository cr(c);
    const auto k1 = cr.insert(k);
    const auto k2 = cr.supersede(k1, dbtest::calibration("W-0290", 0.011));
    SeriesRepository ser(c);
    const auto sid = ser.insert(dbtest::series("W-0290", "tunnel 1"));
    auto r = dbtest::run(sid, 7);
    r.bendingCalibrationId = k2;
    const auto rid = RunRepository(c).insert(r);
    Statement(c, "INSERT INTO time_histories(run_id, channel, sample_rate_hz, sample_count, "
                 "sw_version,"
                 " written_at) VALUES (1, 'bending', 100, 0, 'v', 'w')")
        .run();

    // Specimen: names its static test, calibrations and series.
    const std::string sp = errorOf([&] { SpecimenRepository(c).remove("W-0290"); });
    EXPECT_NE(sp.find("static tests 'bending 1'"), std::string::npos) << sp;
    EXPECT_NE(sp.find("series 'tunnel 1'"), std::string::npos) << sp;
    EXPECT_NE(sp.find("calibration versions"), std::string::npos) << sp;
    // Material used by specimens: names them.
    const auto spec = *SpecimenRepository(c).find("W-0290");
    const std::string mat = errorOf([&] { MaterialRepository(c).remove(spec.plyMaterial); });
    EXPECT_NE(mat.find("W-0290"), std::string::npos) << mat;
    // Static test used by calibration k1.
    const std::string st = errorOf([&] { tr.remove(t.id); });
    EXPECT_NE(st.find("calibration versions " + std::to_string(k1)), std::string::npos) << st;
    // Series with runs.
    const std::string se = errorOf([&] { ser.remove(sid); });
    EXPECT_NE(se.find("runs 7"), std::string::npos) << se;
    // Calibration used by a run / superseding another.
    const std::string c2 = errorOf([&] { cr.remove(k2); });
    EXPECT_NE(c2.find("'tunnel 1' run 7"), std::string::npos) << c2;
    EXPECT_NE(c2.find(std::to_string(k1)), std::string::npos) << c2;
    EXPECT_EQ(cr.all().size(), 2u);
    // Unknown ids and names.
    EXPECT_THROW(RunRepository(c).remove(999), InputError);
    EXPECT_THROW(VibrationRepository(c).remove(999), InputError);
    EXPECT_THROW(MaterialRepository(c).remove("unobtainium"), InputError);
    EXPECT_THROW(SpecimenRepository(c).remove("X-0000"), InputError);
    EXPECT_THROW(cr.remove(999), InputError);
    EXPECT_EQ(tr.all().size(), 1u);

    // Unwinding in dependency order removes everything, with cascades and metadata.
    Statement(c, "INSERT INTO metadata(entity, entity_id, key, value_json, sw_version, written_at)"
                 " VALUES ('runs', 1, 'k', '1', 'v', 'w')")
        .run();
    RunRepository(c).remove(rid);
    EXPECT_EQ(scalar(c, "SELECT count(*) FROM time_histories"), 0);
    EXPECT_EQ(scalar(c, "SELECT count(*) FROM metadata"), 0);
    ser.remove(sid);
    // No run uses k2 now, but it still supersedes k1: refused until k1 (superseded by k2,
    // superseding nothing) is gone.
    EXPECT_THROW(cr.remove(k2), InputError);
    cr.remove(k1);
    cr.remove(k2);
    tr.remove(t.id);
    EXPECT_EQ(scalar(c, "SELECT count(*) FROM static_points"), 0);
    auto v = dbtest::vibration("W-0290");
    v.modes[0].shapePoints = {{0.1, 0, 1}};
    VibrationRepository(c).remove(VibrationRepository(c).insert(v));
    EXPECT_EQ(scalar(c, "SELECT count(*) FROM vibration_mode_points"), 0);
    SpecimenRepository(c).remove("W-0290");
    EXPECT_FALSE(SpecimenRepository(c).find("W-0290"));
    EXPECT_EQ(checkDatabase(f.path).foreignKeyViolations, 0);
}

TEST(SchemaV3, RecoveryAbortsOnlyRunsOfDeadOwnersOnThisHost) {
    TempFile f("owner");
    std::int64_t live = 0, dead = 0, elsewhere = 0, none = 0;
    {
        Database db(f.path);
        auto& c = db.connection();
        dbtest::fillBundled(c);
        const auto sid = SeriesRepository(c).insert(dbtest::series("W-0290", "s"));
        RunRepository rr(c);
        std::int64_t* ids[] = {&live, &dead, &elsewhere, &none};
        for (int i = 0; i < 4; ++i) {
            auto r = dbtest::run(sid, i + 1);
            r.status = lab::RunStatus::Running;
            r.endedAt.clear();
            *ids[i] = rr.insert(r);
        }
        // Stored running by this process: owned by it.
        Statement q(c, "SELECT owner FROM runs WHERE id = ?");
        q.bind(1, live);
        ASSERT_TRUE(q.step());
        EXPECT_EQ(q.getText(0), processOwner());
        const std::string self = processOwner(), host = self.substr(0, self.rfind(':'));
        Statement own(c, "UPDATE runs SET owner = ? WHERE id = ?");
        own.bindAll(host + ":" + std::to_string(dbtest::deadPid()), dead).run();
        own.reset();
        own.bindAll("some-other-host-" + host + ":1", elsewhere).run();
        own.reset();
        own.bindAll("", none).run();
    }
    Database db(f.path);
    EXPECT_EQ(db.interruptedRuns(), 2);
    RunRepository rr(db.connection());
    EXPECT_EQ(rr.find(live)->status, lab::RunStatus::Running);
    EXPECT_EQ(rr.find(elsewhere)->status, lab::RunStatus::Running);
    EXPECT_EQ(rr.find(dead)->status, lab::RunStatus::Aborted);
    EXPECT_EQ(rr.find(dead)->abortReason, "interrupted");
    EXPECT_EQ(rr.find(none)->status, lab::RunStatus::Aborted);
    // Completing a run clears its owner.
    auto done = *rr.find(live);
    done.status = lab::RunStatus::Complete;
    done.endedAt = "2026-03-01T12:00:00Z";
    rr.update(done);
    Statement q(db.connection(), "SELECT owner FROM runs WHERE id = ?");
    q.bind(1, live);
    ASSERT_TRUE(q.step());
    EXPECT_EQ(q.getText(0), "");
    EXPECT_FALSE(ownerAlive(""));
    EXPECT_TRUE(ownerAlive(processOwner()));
}

TEST(SchemaV3, StaticTestLoadChordPositionMustLieInTheChord) {
    auto t = dbtest::staticTest("W-0290");
    for (double p : {0.0, 0.25, 1.0}) {
        t.loadChordPosition = p;
        EXPECT_NO_THROW(t.validate()) << p;
    }
    for (double p : {-0.01, 1.0000001, 2.5, std::nan(""), HUGE_VAL}) {
        t.loadChordPosition = p;
        try {
            t.validate();
            ADD_FAILURE() << "accepted " << p;
        } catch (const InputError& e) {
            EXPECT_NE(e.field().find("load chord position"), std::string::npos) << e.field();
            EXPECT_EQ(e.value(), InputError::str(p));
            EXPECT_NE(e.rule().find("[0, 1]"), std::string::npos) << e.rule();
        }
    }
    // And the repository refuses it (nothing written).
    TempFile f("chord");
    Database db(f.path);
    dbtest::fillBundled(db.connection());
    t.loadChordPosition = 1.5;
    EXPECT_THROW(StaticTestRepository(db.connection()).insert(t), InputError);
    EXPECT_TRUE(StaticTestRepository(db.connection()).all().empty());
}

namespace {

// Mode shapes by CSV: mode by number and by label, mm, the test's specimen checked.
void modeShapesImportByCsv(Connection& c, std::int64_t vid) {
    const std::string shapes = "specimen,test,mode,x_mm,y_mm,amplitude\n"
                               "W-0290," +
                               std::to_string(vid) +
                               ",1,100,0,0.5\n"
                               "," +
                               std::to_string(vid) +
                               ",1T,200,38,-1\n"
                               "W-0290," +
                               std::to_string(vid) + ",1T,200,76,1\n";
    EXPECT_EQ(importCsv(c, CsvEntity::ModeShapes, shapes).records, 3);
    auto v = VibrationRepository(c).find(vid);
    ASSERT_EQ(v->modes[0].shapePoints.size(), 1u);
    EXPECT_NEAR(v->modes[0].shapePoints[0].x, 0.1, 1e-15);
    ASSERT_EQ(v->modes[1].shapePoints.size(), 2u);
    EXPECT_NEAR(v->modes[1].shapePoints[1].y, 0.076, 1e-15);
    EXPECT_EQ(v->modes[1].shapePoints[0].amplitude, -1);
    // Bad rows write nothing: unknown test, mode out of range, wrong specimen, bad number.
    const std::vector<std::string> bads = {"9999,1,0,0,1", std::to_string(vid) + ",3,0,0,1",
                                           std::to_string(vid) + ",1,0,0,x"};
    for (const auto& bad : bads) {
        EXPECT_THROW(
            importCsv(c, CsvEntity::ModeShapes, "test,mode,x_mm,y_mm,amplitude\n" + bad + "\n"),
            InputError)
            << bad;
    }
    EXPECT_THROW(importCsv(c, CsvEntity::ModeShapes,
                           "specimen,test,mode,x_mm,y_mm,amplitude\nP-0290," + std::to_string(vid) +
                               ",1,0,0,1\n"),
                 InputError);
    EXPECT_EQ(VibrationRepository(c).find(vid)->modes[0].shapePoints.size(), 1u);
}

// CSV export -> import into a second database carries the flags.
void csvCarriesTheFlags(Connection& c, Connection& other, const lab::StaticTest& t,
                        std::int64_t vid) {
    const auto sp =
        importCsv(other, CsvEntity::StaticPoints, exportCsv(c, CsvEntity::StaticPoints));
    EXPECT_EQ(sp.simulated, 4);
    const auto rr = importCsv(other, CsvEntity::Runs, exportCsv(c, CsvEntity::Runs));
    EXPECT_EQ(rr.simulated, 1);
    EXPECT_TRUE(StaticTestRepository(other).all().at(0).simulated);
    EXPECT_EQ(StaticTestRepository(other).all().at(0).loadKind, lab::StaticLoadKind::Couple);
    {  // an unknown load kind is refused, naming the column
        std::string bad = exportCsv(c, CsvEntity::StaticPoints);
        for (size_t at; (at = bad.find(",couple")) != std::string::npos;)
            bad.replace(at, 7, ",torque");
        for (size_t at; (at = bad.find(t.label)) != std::string::npos;)
            bad.replace(at, t.label.size(), "other label");
        try {
            importCsv(other, CsvEntity::StaticPoints, bad);
            ADD_FAILURE() << "load kind 'torque' accepted";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("load_kind"), std::string::npos) << e.what();
        }
    }
    const auto s2 = SeriesRepository(other).find("sim series");
    ASSERT_TRUE(s2);
    EXPECT_TRUE(s2->simulated);
    const auto r2 = RunRepository(other).forSeries(s2->id).at(0);
    EXPECT_TRUE(r2.simulated);
    EXPECT_TRUE(r2.divergenceObserved);
    const std::string exported = exportCsv(c, CsvEntity::ModeShapes);
    EXPECT_NE(exported.find("W-0290," + std::to_string(vid) + ",2,200,76,1"), std::string::npos)
        << exported;
}

// Specimen JSON (format version 2) round-trips flags and shape points.
void specimenJsonCarriesTheFlags(Connection& c) {
    auto k = dbtest::calibration("W-0290", 0.01);
    k.simulated = true;
    CalibrationRepository(c).insert(k);
    const std::string doc = exportSpecimenJson(c, "W-0290");
    TempFile j("json");
    Database dj(j.path);
    auto& cj = dj.connection();
    importSpecimenJson(cj, doc);
    EXPECT_EQ(exportSpecimenJson(cj, "W-0290"), doc);
    EXPECT_TRUE(CalibrationRepository(cj).all().at(0).simulated);
    EXPECT_EQ(VibrationRepository(cj).forSpecimen("W-0290").at(0).modes[1].shapePoints.size(), 2u);
}

}  // namespace

TEST(SchemaV3, CsvAndSpecimenJsonCarryTheNewFieldsAndModeShapesImport) {
    TempFile a("csva"), b("csvb");
    Database da(a.path), dbb(b.path);
    auto& c = da.connection();
    dbtest::fillBundled(c);
    dbtest::fillBundled(dbb.connection());
    auto t = dbtest::staticTest("W-0290");
    t.simulated = true;
    t.loadKind = lab::StaticLoadKind::Couple;
    StaticTestRepository(c).insert(t);
    auto s = dbtest::series("W-0290", "sim series");
    s.simulated = true;
    const auto sid = SeriesRepository(c).insert(s);
    auto r = dbtest::run(sid, 1);
    r.simulated = r.divergenceObserved = true;
    r.status = lab::RunStatus::Aborted;
    r.abortReason = "the wing diverged";
    RunRepository(c).insert(r);
    const auto vid = VibrationRepository(c).insert(dbtest::vibration("W-0290"));
    ASSERT_NO_FATAL_FAILURE(modeShapesImportByCsv(c, vid));
    ASSERT_NO_FATAL_FAILURE(csvCarriesTheFlags(c, dbb.connection(), t, vid));
    ASSERT_NO_FATAL_FAILURE(specimenJsonCarriesTheFlags(c));
}

TEST(SchemaV3, StrainGaugesUpdateAndRemoveLikeTheOtherEntities) {
    TempFile f("gauges");
    Database db(f.path);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    GaugeRepository gauges(c);
    const auto a = gauges.insert(dbtest::gauge("P-0290", "A1"));
    const auto b = gauges.insert(dbtest::gauge("P-0290", "B2"));
    // Update round-trips; an invalid update, an unknown id and a taken serial write nothing.
    auto g = *gauges.find(a);
    g.gaugeFactor = 2.11;
    g.location = "root, lower surface";
    g.rowVersion = gauges.update(g);
    EXPECT_EQ(gauges.find(a)->gaugeFactor, 2.11);
    EXPECT_EQ(gauges.find(a)->location, "root, lower surface");
    auto bad = g;
    bad.gaugeFactor = -1;
    EXPECT_THROW(gauges.update(bad), InputError);
    auto unknown = g;
    unknown.id = 9999;
    EXPECT_THROW(gauges.update(unknown), InputError);
    auto taken = g;
    taken.serial = "B2";
    EXPECT_THROW(gauges.update(taken), InputError);
    EXPECT_EQ(gauges.find(a)->serial, "A1");
    EXPECT_EQ(gauges.find(a)->gaugeFactor, 2.11);
    // A gauge a calibration version refers to is not removed, and the version is named.
    auto k = dbtest::calibration("P-0290", 0.05);
    k.gaugeId = a;
    const auto kid = CalibrationRepository(c).insert(k);
    try {
        gauges.remove(a);
        ADD_FAILURE() << "a gauge in use was removed";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("calibration versions " + std::to_string(kid)),
                  std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(gauges.find(a));
    gauges.remove(b);
    EXPECT_FALSE(gauges.find(b));
    EXPECT_THROW(gauges.remove(b), InputError);
    EXPECT_EQ(gauges.forSpecimen("P-0290").size(), 1u);
}
