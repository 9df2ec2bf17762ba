#include "Backends.h"
#include "Fixtures.h"
#include "TestDb.h"
#include "core/common/Error.h"
#include "db/AirfoilRepository.h"
#include "db/Database.h"
#include "db/MetadataRepository.h"
#include "db/PredictionCache.h"
#include "db/TimeHistoryRepository.h"
#include "flutterlab/Version.h"

#include <cmath>
#include <gtest/gtest.h>
#include <thread>

using namespace flutter;
using namespace flutter::db;
using dbtest::TempFile;

namespace {
class Repositories : public dbtest::BothBackends {};
INSTANTIATE_BOTH_BACKENDS(Repositories);
class Transactions : public dbtest::BothBackends {};
INSTANTIATE_BOTH_BACKENDS(Transactions);
}  // namespace

TEST_P(Repositories, MaterialsAndSpecimensRoundTripAsCoreTypes) {
    const dbtest::Target f{target("mat")};
    Database db(f.path);
    dbtest::fillBundled(db.connection());
    const auto& bundled = laminate::MaterialLibrary::bundled();
    auto lib = MaterialRepository(db.connection()).library();
    ASSERT_EQ(lib.plies.size(), bundled.plies.size());
    const auto& a = lib.plies[0];
    const auto& b = bundled.plies[0];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.E_L, b.E_L);
    EXPECT_EQ(a.nu_LT, b.nu_LT);
    EXPECT_EQ(a.plyThickness, b.plyThickness);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.source, b.source);
    EXPECT_EQ(lib.isotropic.at(0).G, bundled.isotropic.at(0).G);
    // Re-inserting a name is refused rather than silently replacing a material.
    EXPECT_THROW(MaterialRepository(db.connection()).insert(b), InputError);

    SpecimenRepository sr(db.connection());
    auto all = sr.all();
    ASSERT_EQ(all.size(), 10u);
    for (const auto& s : structure::bundledSpecimens()) {
        auto got = sr.find(s.code);
        ASSERT_TRUE(got) << s.code;
        EXPECT_EQ(got->layup, s.layup);
        EXPECT_EQ(got->kind, s.kind);
        EXPECT_EQ(got->freeLength, s.freeLength);
        EXPECT_EQ(got->fairing, s.fairing);
        EXPECT_EQ(got->fairingStart, s.fairingStart);
        EXPECT_EQ(got->thicknessRatio, s.thicknessRatio);
        EXPECT_EQ(got->notes, s.notes);
        EXPECT_FALSE(got->measuredMass);
    }
    structure::Specimen bad = structure::bundledSpecimen("P-0290");
    bad.code = "P-NEW";
    bad.plyMaterial = "unobtainium";
    EXPECT_THROW(sr.insert(bad), InputError);
}

TEST_P(Repositories, GaugesStaticTestsVibrationRoundTrip) {
    const dbtest::Target f{target("rec")};
    Database db(f.path);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    GaugeRepository(c).insert(dbtest::gauge("P-0290", "A1"));
    auto g = GaugeRepository(c).forSpecimen("P-0290");
    ASSERT_EQ(g.size(), 1u);
    EXPECT_EQ(g[0].location, dbtest::kNasty);
    EXPECT_EQ(g[0].bridge, lab::BridgeType::Half);
    EXPECT_EQ(g[0].gaugeFactor, 2.09);
    EXPECT_THROW(GaugeRepository(c).insert(dbtest::gauge("P-0290", "A1")),
                 InputError);  // duplicate serial
    EXPECT_THROW(GaugeRepository(c).insert(dbtest::gauge("X-0000", "A2")),
                 InputError);  // unknown specimen

    StaticTestRepository(c).insert(dbtest::staticTest("P-0290"));
    auto t = StaticTestRepository(c).forSpecimen("P-0290");
    ASSERT_EQ(t.size(), 1u);
    ASSERT_EQ(t[0].points.size(), 4u);
    EXPECT_EQ(t[0].points[2].weights, 0.1);
    EXPECT_FALSE(t[0].points[0].twist);
    EXPECT_FALSE(t[0].points[0].load);

    VibrationRepository(c).insert(dbtest::vibration("W-0290"));
    auto v = VibrationRepository(c).forSpecimen("W-0290");
    ASSERT_EQ(v.size(), 1u);
    ASSERT_EQ(v[0].modes.size(), 2u);
    EXPECT_EQ(v[0].modes[1].label, "1T");
    ASSERT_EQ(v[0].modes[1].nodeLine.size(), 3u);
    EXPECT_EQ(v[0].modes[1].nodeLine[2].chordwise, 0.03);
    EXPECT_EQ(v[0].modes[0].dampingRatio, 0.012);
}

TEST_P(Repositories, CalibrationVersionsAreImmutableAndRunsReferToThem) {
    const dbtest::Target f{target("cal")};
    Database db(f.path);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    CalibrationRepository cr(c);
    const auto v1 = cr.insert(dbtest::calibration("P-0290", 0.01));
    const auto v2 = cr.supersede(v1, dbtest::calibration("P-0290", 0.011));
    EXPECT_EQ(cr.find(v1)->supersededBy, v2);
    EXPECT_EQ(cr.current("P-0290", lab::GaugeChannel::Bending)->id, v2);
    EXPECT_EQ(cr.find(v1)->points, dbtest::calibration("P-0290", 0.01).points);
    EXPECT_THROW(cr.supersede(v1, dbtest::calibration("P-0290", 0.012)),
                 InputError);  // already superseded
    // The database itself refuses edits, and deletes of versions in use, whoever tries: v2
    // supersedes v1 (a delete of v2 alone), and below a run uses v1.
    EXPECT_THROW(Statement(c, "UPDATE calibrations SET slope = 2 WHERE id = 2").run(), DbError);
    EXPECT_THROW(Statement(c, "DELETE FROM calibrations WHERE id = 2").run(), DbError);
    EXPECT_THROW(Statement(c, "UPDATE calibrations SET superseded_by = NULL WHERE id = 1").run(),
                 DbError);
    EXPECT_EQ(cr.find(v2)->slope, 0.011);

    const auto sid = SeriesRepository(c).insert(dbtest::series("P-0290", "alpha sweep"));
    auto r = dbtest::run(sid, 1);
    r.bendingCalibrationId = v1;
    const auto rid = RunRepository(c).insert(r);
    EXPECT_EQ(RunRepository(c).find(rid)->bendingCalibrationId, v1);
    EXPECT_THROW(Statement(c, "DELETE FROM calibrations").run(), DbError);
    EXPECT_EQ(cr.all().size(), 2u);
    r.sequence = 2;
    r.bendingCalibrationId = 999;  // no such version
    EXPECT_THROW(RunRepository(c).insert(r), InputError);
}

TEST_P(Repositories, RunsRoundTripEveryFieldAndInterruptedRunsAreAborted) {
    const dbtest::Target f{target("runs")};
    std::int64_t rid = 0;
    {
        Database db(f.path);
        auto& c = db.connection();
        dbtest::fillBundled(c);
        const auto sid = SeriesRepository(c).insert(dbtest::series("W-0290", "s1"));
        EXPECT_EQ(SeriesRepository(c).find("s1")->modelOptionsJson,
                  R"({"aero":"onera","modes":3})");
        RunRepository rr(c);
        const auto r1 = dbtest::run(sid, 1);
        rr.insert(r1);
        auto back = rr.forSeries(sid).at(0);
        EXPECT_EQ(back.startedAt, r1.startedAt);
        EXPECT_EQ(back.notes, dbtest::kNasty);
        EXPECT_EQ(back.velocity, r1.velocity);
        EXPECT_EQ(back.manometerReading, r1.manometerReading);
        EXPECT_EQ(back.zeroBendingAfter, r1.zeroBendingAfter);
        EXPECT_FALSE(back.zeroTorsionAfter);
        EXPECT_EQ(back.tipTwistAmplitude, r1.tipTwistAmplitude);
        EXPECT_TRUE(back.flutterObserved);
        EXPECT_EQ(back.frequency, 6.5);
        // A run still recording when the program dies.
        auto r2 = dbtest::run(sid, 2);
        r2.status = lab::RunStatus::Running;
        r2.endedAt.clear();
        rid = rr.insert(r2);
        // Finishing a run updates it in place; an end before the start is refused.
        r2.id = rid;
        r2.status = lab::RunStatus::Complete;
        r2.endedAt = "2026-03-01T09:00:00Z";
        EXPECT_THROW(rr.update(r2), InputError);
        EXPECT_EQ(rr.find(rid)->status, lab::RunStatus::Running);
        const auto running = r2;
        r2.endedAt = "2026-03-01T11:00:00Z";
        r2.frequency = 7.25;
        rr.update(r2);
        EXPECT_EQ(rr.find(rid)->frequency, 7.25);
        EXPECT_EQ(rr.find(rid)->status, lab::RunStatus::Complete);
        // ... and back to running, to leave one for the crash recovery below.
        auto again = running;
        again.endedAt.clear();
        again.status = lab::RunStatus::Running;
        rr.update(again);
        // Out-of-order start time is refused (monotone time stamps).
        auto r3 = dbtest::run(sid, 3);
        r3.startedAt = "2026-03-01T09:00:00Z";
        r3.endedAt = r3.startedAt;
        EXPECT_THROW(rr.insert(r3), InputError);
        // The running run is owned by this (live) process: recovery leaves it alone...
        EXPECT_EQ(rr.abortInterrupted(), 0);
        // ... until its owner is a process that has died (as after a crash).
        Statement own(c, "UPDATE runs SET owner = ? WHERE id = ?");
        const std::string self = processOwner();
        own.bindAll(self.substr(0, self.rfind(':') + 1) + std::to_string(dbtest::deadPid()), rid)
            .run();
    }
    Database db(f.path);
    EXPECT_EQ(db.interruptedRuns(), 1);
    auto r = RunRepository(db.connection()).find(rid);
    EXPECT_EQ(r->status, lab::RunStatus::Aborted);
    EXPECT_EQ(r->abortReason, "interrupted");
    Database again(f.path);
    EXPECT_EQ(again.interruptedRuns(), 0);
}

TEST_P(Repositories, TimeHistoryIsLittleEndianFloat64Blob) {
    const dbtest::Target f{target("th")};
    Database db(f.path);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    const auto sid = SeriesRepository(c).insert(dbtest::series("P-0290", "s"));
    const auto rid = RunRepository(c).insert(dbtest::run(sid, 0));
    lab::TimeHistory h;
    h.runId = rid;
    h.channel = "bending";
    h.unit = "mV/V";
    h.sampleRate = 1000;
    for (int i = 0; i < 10000; ++i) h.samples.push_back(std::sin(0.01 * i) + 1e-300 * i);
    TimeHistoryRepository tr(c);
    tr.store(h);
    auto back = tr.load(rid, "bending");
    ASSERT_TRUE(back);
    EXPECT_EQ(back->samples, h.samples);  // bit-exact
    EXPECT_EQ(back->sampleRate, 1000);
    EXPECT_EQ(tr.channels(rid), std::vector<std::string>{"bending"});
    // The stored bytes are IEEE-754 little endian: 1.0 = 00 00 00 00 00 00 F0 3F.
    const std::string one = TimeHistoryRepository::encode({1.0});
    EXPECT_EQ(one, std::string("\0\0\0\0\0\0\xF0\x3F", 8));
    EXPECT_THROW(TimeHistoryRepository::decode(one.data(), 7), DbError);
    h.samples[5] = NAN;
    h.channel = "torsion";
    EXPECT_THROW(tr.store(h), InputError);
    EXPECT_FALSE(tr.load(rid, "torsion"));
}

TEST_P(Repositories, FramesCoefficientsPredictionsMetadata) {
    const dbtest::Target f{target("aero")};
    Database db(f.path);
    auto& c = db.connection();
    aero::AirfoilFrame fr;
    fr.name = "8019";
    fr.description = dbtest::kNasty;
    fr.chord = 0.61, fr.mach = 0.3, fr.reducedFrequency = 0.1, fr.alphaMeanDeg = 10,
    fr.alphaAmplitudeDeg = 10;
    fr.cl = {{0, 0.1}, {5, 0.6}};
    fr.cd = {{1, 0.01}};
    AirfoilRepository ar(c);
    ar.insertFrame(fr);
    auto back = ar.frame("8019");
    ASSERT_TRUE(back);
    EXPECT_EQ(back->description, dbtest::kNasty);
    ASSERT_EQ(back->cl.size(), 2u);
    EXPECT_EQ(back->cl[1].value, 0.6);
    EXPECT_TRUE(back->cm.empty());
    fr.name = "bad";
    fr.mach = 1.2;
    EXPECT_THROW(ar.insertFrame(fr), InputError);

    CoefficientSet cs;
    cs.name = "onera-8019";
    cs.model = "ONERA";
    cs.coefficients = Json::parse(R"({"a0":0.3,"r":[0.1,0.2]})");
    ar.insertCoefficients(cs);
    EXPECT_EQ(ar.coefficients("onera-8019")->coefficients, cs.coefficients);

    PredictionCache pc(c);
    Json in = Json::parse(R"({"specimen":"W-0290","velocity":[10,20]})");
    EXPECT_FALSE(pc.get("flutter", in));
    pc.put("flutter", in, Json::parse(R"({"vf":23.5})"));
    EXPECT_EQ(pc.get("flutter", in)->at("vf").asNumber(), 23.5);
    EXPECT_FALSE(pc.get("flutter", Json::parse(R"({"specimen":"W-0290","velocity":[10,21]})")));
    EXPECT_NE(PredictionCache::keyOf("flutter", in), PredictionCache::keyOf("divergence", in));

    MetadataRepository md(c);
    md.set("specimens", 1, "humidity", Json(0.45));
    md.set("specimens", 1, "remark", Json(dbtest::kNasty));
    EXPECT_EQ(md.get("specimens", 1, "remark")->asString(), dbtest::kNasty);
    EXPECT_EQ(md.all("specimens", 1).size(), 2u);
    EXPECT_FALSE(md.get("specimens", 2, "humidity"));
}

TEST_P(Repositories, EveryRowCarriesSoftwareVersionAndTime) {
    const dbtest::Target f{target("stamp")};
    Database db(f.path);
    dbtest::fillBundled(db.connection());
    Statement st(db.connection(), "SELECT sw_version, written_at FROM specimens");
    int n = 0;
    while (st.step()) {
        EXPECT_EQ(st.getText(0).rfind(kVersion, 0), 0u);
        EXPECT_NO_THROW(lab::isoTimeToSeconds(st.getText(1), "written_at"));
        ++n;
    }
    EXPECT_EQ(n, 10);
}

TEST_P(Repositories, ARemovalOthersDependOnNamesThemQuotedAlike) {
    const dbtest::Target f{target("deps")};
    Database db(f.path);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    GaugeRepository(c).insert(dbtest::gauge("W-0290", "it's G1"));
    SeriesRepository(c).insert(dbtest::series("W-0290", "O'Neill sweep"));
    const std::string e = dbtest::errorOf([&] { SpecimenRepository(c).remove("W-0290"); });
    // SQLite's quote(): single quotes, a quote inside doubled; the same words on a server.
    EXPECT_NE(e.find("strain gauges 'it''s G1'"), std::string::npos) << e;
    EXPECT_NE(e.find("series 'O''Neill sweep'"), std::string::npos) << e;
    EXPECT_EQ(SpecimenRepository(c).all().size(), 10u);
}

TEST_P(Transactions, TransactionRollsBackOnExceptionAndNests) {
    const dbtest::Target f{target("tx")};
    Database db(f.path);
    auto& c = db.connection();
    auto count = [&] {
        Statement st(c, "SELECT count(*) FROM materials");
        st.step();
        return st.getInt(0);
    };
    try {
        Transaction t(c);
        MaterialRepository(c).insert(laminate::MaterialLibrary::bundled().plies[0]);
        {
            Transaction inner(c);  // a savepoint
            MaterialRepository(c).insert(laminate::MaterialLibrary::bundled().isotropic[0]);
            inner.commit();
        }
        EXPECT_EQ(count(), 2);
        throw std::runtime_error("boom");
    } catch (const std::runtime_error&) {
    }
    EXPECT_EQ(count(), 0);
    {
        Transaction t(c);
        MaterialRepository(c).insert(laminate::MaterialLibrary::bundled().plies[0]);
        try {
            Transaction inner(c);
            MaterialRepository(c).insert(
                laminate::MaterialLibrary::bundled().plies[0]);  // duplicate
            inner.commit();
        } catch (const InputError&) {
        }
        t.commit();
    }
    EXPECT_EQ(count(), 1);
}

TEST_P(Transactions, RefusesUseFromAnotherThread) {
    const dbtest::Target f{target("thr")};
    Database db(f.path);
    bool refused = false;
    std::thread t([&] {
        try {
            Statement st(db.connection(), "SELECT 1");
        } catch (const DbError&) {
            refused = true;
        }
    });
    t.join();
    EXPECT_TRUE(refused);
}
