// Several stations editing one notebook (docs/database.md, "Several writers"), on either
// backend: an edit of a record another station changed meanwhile is refused naming who and
// when, never silently overwritten; a running run is recovered only when its owner has stopped
// beating; other stations' writes reach a view's poll, a heartbeat and one's own writes do not.
#include "Backends.h"
#include "Fixtures.h"
#include "TestDb.h"

#include "db/Acquisition.h"
#include "db/ExternalChanges.h"
#include "db/RowVersion.h"

#include <atomic>
#include <chrono>
#include <gtest/gtest.h>
#include <thread>

using namespace flutter;
using namespace flutter::db;

namespace {
class SeveralWriters : public dbtest::BothBackends {};
INSTANTIATE_BOTH_BACKENDS(SeveralWriters);

// A server delivers a notification a moment after the writer's commit: polls for up to
// `seconds` (a file's poll answers at once).
bool pollFor(ExternalChanges& changes, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    do {
        if (changes.poll()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    } while (std::chrono::steady_clock::now() < end);
    return false;
}
constexpr double kArrives = 5;

std::int64_t scalar(Connection& c, const char* sql) {
    Statement st(c, sql);
    st.step();
    return st.getInt(0);
}

// Two stations read one record (the same version); the first edit is stored, the second is
// refused with the first's author and time and writes nothing; reloaded, the second station's
// edit is stored. `text` is a text field of the record, `read` reloads it, `write` updates.
template <class T, class Read, class Write, class Text>
void secondEditIsRefused(Connection& ana, Connection& bo, const std::string& record, Read read,
                         Write write, Text text) {
    SCOPED_TRACE(record);
    T a = read(ana), b = read(bo);
    ASSERT_GE(a.rowVersion, 1);
    ASSERT_EQ(a.rowVersion, b.rowVersion);
    text(a) = "changed at the tunnel";
    const std::int64_t stored = write(ana, a);
    EXPECT_EQ(stored, a.rowVersion + 1);
    const auto stamp = [&](Connection& c) { return read(c).rowVersion; };
    EXPECT_EQ(stamp(bo), stored);  // the other station sees the new version on reloading

    text(b) = "changed in the office";
    try {
        write(bo, b);
        ADD_FAILURE() << "the second edit of version " << b.rowVersion << " was stored";
    } catch (const ConflictError& e) {
        EXPECT_EQ(e.stored().version, stored);
        EXPECT_EQ(e.stored().author, "ana@tunnel-pc");
        EXPECT_EQ(e.editedVersion(), b.rowVersion);
        const std::string w = e.what();
        EXPECT_NE(w.find(record), std::string::npos) << w;
        EXPECT_NE(w.find("ana@tunnel-pc"), std::string::npos) << w;
        EXPECT_NE(w.find(e.stored().writtenAt), std::string::npos) << w;
        EXPECT_FALSE(e.stored().writtenAt.empty());
        EXPECT_NE(w.find("nothing was saved"), std::string::npos) << w;
    }
    T now = read(bo);
    EXPECT_EQ(text(now), "changed at the tunnel");  // nothing of the refused edit
    EXPECT_EQ(now.rowVersion, stored);

    text(now) = "changed in the office";  // reloaded, the edit goes through
    EXPECT_EQ(write(bo, now), stored + 1);
    T seen = read(ana);
    EXPECT_EQ(text(seen), "changed in the office");
}
}  // namespace

TEST_P(SeveralWriters, AnEditOfARecordChangedMeanwhileIsRefusedWithWhoAndWhenForEveryKind) {
    const dbtest::Target f{target("writers")};
    Database tunnel(f.path), office(f.path);
    auto& ana = tunnel.connection();
    auto& bo = office.connection();
    ana.setAuthor("ana@tunnel-pc");
    bo.setAuthor("bo@office");
    dbtest::fillBundled(ana);
    const auto gaugeId = GaugeRepository(ana).insert(dbtest::gauge("W-0290", "G-7"));
    const auto testId = StaticTestRepository(ana).insert(dbtest::staticTest("W-0290"));
    const auto vibId = VibrationRepository(ana).insert(dbtest::vibration("W-0290"));
    const auto seriesId = SeriesRepository(ana).insert(dbtest::series("W-0290", "shared"));
    const auto runId = RunRepository(ana).insert(dbtest::run(seriesId, 1));
    const std::string ply = laminate::MaterialLibrary::bundled().plies[0].name;

    secondEditIsRefused<laminate::PlyMaterial>(
        ana, bo, "material " + ply,
        [&](Connection& c) { return *MaterialRepository(c).findPly(ply); },
        [](Connection& c, const laminate::PlyMaterial& m) {
            return MaterialRepository(c).update(m);
        },
        [](laminate::PlyMaterial& m) -> std::string& { return m.source; });
    secondEditIsRefused<structure::Specimen>(
        ana, bo, "specimen W-0290",
        [](Connection& c) { return *SpecimenRepository(c).find("W-0290"); },
        [](Connection& c, const structure::Specimen& s) { return SpecimenRepository(c).update(s); },
        [](structure::Specimen& s) -> std::string& { return s.notes; });
    secondEditIsRefused<lab::StrainGauge>(
        ana, bo, "strain gauge 'G-7' of specimen W-0290",
        [&](Connection& c) { return *GaugeRepository(c).find(gaugeId); },
        [](Connection& c, const lab::StrainGauge& g) { return GaugeRepository(c).update(g); },
        [](lab::StrainGauge& g) -> std::string& { return g.location; });
    secondEditIsRefused<lab::StaticTest>(
        ana, bo, "static test",
        [&](Connection& c) { return *StaticTestRepository(c).find(testId); },
        [](Connection& c, const lab::StaticTest& t) { return StaticTestRepository(c).update(t); },
        [](lab::StaticTest& t) -> std::string& { return t.notes; });
    secondEditIsRefused<lab::VibrationTest>(
        ana, bo, "vibration test " + std::to_string(vibId),
        [&](Connection& c) { return *VibrationRepository(c).find(vibId); },
        [](Connection& c, const lab::VibrationTest& t) { return VibrationRepository(c).update(t); },
        [](lab::VibrationTest& t) -> std::string& { return t.notes; });
    secondEditIsRefused<lab::TestSeries>(
        ana, bo, "series 'shared'",
        [&](Connection& c) { return *SeriesRepository(c).find(seriesId); },
        [](Connection& c, const lab::TestSeries& s) { return SeriesRepository(c).update(s); },
        [](lab::TestSeries& s) -> std::string& { return s.notes; });
    secondEditIsRefused<lab::WindTunnelRun>(
        ana, bo, "run 1 of series id " + std::to_string(seriesId),
        [&](Connection& c) { return *RunRepository(c).find(runId); },
        [](Connection& c, const lab::WindTunnelRun& r) { return RunRepository(c).update(r); },
        [](lab::WindTunnelRun& r) -> std::string& { return r.notes; });

    // The author of each record's last write is stored with it.
    const auto s = rowStamp(ana, "test_series", "id", seriesId);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->author, "bo@office");
    EXPECT_EQ(s->version, 3);
    // A record inserted is version 1 by its inserter.
    const auto r = rowStamp(bo, "runs", "id", RunRepository(bo).insert(dbtest::run(seriesId, 2)));
    ASSERT_TRUE(r);
    EXPECT_EQ(r->version, 1);
    EXPECT_EQ(r->author, "bo@office");
}

// Both stations press Save at the same moment on the same version: exactly one edit is stored,
// the other is refused (the writers take turns; the second finds the version moved on).
TEST_P(SeveralWriters, TwoSimultaneousEditsOfOneVersionStoreExactlyOne) {
    const dbtest::Target f{target("writers_race")};
    std::int64_t seriesId = 0;
    {
        Database db(f.path);
        dbtest::fillBundled(db.connection());
        seriesId = SeriesRepository(db.connection()).insert(dbtest::series("W-0290", "race"));
    }
    for (int round = 0; round < 5; ++round) {
        std::atomic<int> ready{0}, stored{0}, refused{0}, other{0};
        auto station = [&](const std::string& who) {
            try {
                Database db(f.path);
                db.connection().setAuthor(who);
                SeriesRepository repo(db.connection());
                auto s = *repo.find(seriesId);
                s.notes = "saved by " + who;
                ++ready;
                while (ready.load() < 2) std::this_thread::yield();
                repo.update(s);
                ++stored;
            } catch (const ConflictError&) {
                ++refused;
            } catch (...) {
                ++other;
            }
        };
        std::thread a(station, "ana@tunnel-pc"), b(station, "bo@office");
        a.join();
        b.join();
        EXPECT_EQ(stored.load(), 1) << "round " << round;
        EXPECT_EQ(refused.load(), 1) << "round " << round;
        EXPECT_EQ(other.load(), 0) << "round " << round;
        Database db(f.path);
        const auto s = *SeriesRepository(db.connection()).find(seriesId);
        const auto stamp = rowStamp(db.connection(), "test_series", "id", seriesId);
        EXPECT_EQ(s.rowVersion, round + 2);
        EXPECT_EQ(s.notes, "saved by " + stamp->author);  // the stored edit is its author's
    }
}

// The heartbeat (schema 7): a run another station has running is recovered only once that
// station has stopped beating for longer than the timeout, on whichever host it runs.
TEST_P(SeveralWriters, ARunningRunIsRecoveredOnlyWhenItsOwnerHasStoppedBeating) {
    const dbtest::Target f{target("heartbeat")};
    std::int64_t fresh = 0, stale = 0, seriesId = 0;
    const double now = lab::isoTimeToSeconds(lab::nowIso(), "now");
    {
        Database db(f.path);
        auto& c = db.connection();
        dbtest::fillBundled(c);
        seriesId = SeriesRepository(c).insert(dbtest::series("W-0290", "beats"));
        for (int seq : {1, 2}) {
            auto r = dbtest::run(seriesId, seq);
            r.status = lab::RunStatus::Running;
            r.endedAt.clear();
            (seq == 1 ? fresh : stale) = RunRepository(c).insert(r);
        }
        // Both owned by a station on another host; one beat 30 s ago, the other 2 min ago.
        Statement st(c, "UPDATE runs SET owner = ?, heartbeat_at = ? WHERE id = ?");
        st.bindAll(std::string("tunnel-pc:4242"),
                   lab::isoPlusSeconds("1970-01-01T00:00:00Z", now - kHeartbeatTimeoutSeconds / 2),
                   fresh)
            .run();
        st.bindAll(std::string("tunnel-pc:4243"),
                   lab::isoPlusSeconds("1970-01-01T00:00:00Z", now - 2 * kHeartbeatTimeoutSeconds),
                   stale)
            .run();
    }
    Database office(f.path);  // opening recovers what has stopped
    office.connection().setAuthor("bo@office");
    EXPECT_EQ(office.interruptedRuns(), 1);
    RunRepository runs(office.connection());
    EXPECT_EQ(runs.find(fresh)->status, lab::RunStatus::Running);
    const auto recovered = *runs.find(stale);
    EXPECT_EQ(recovered.status, lab::RunStatus::Aborted);
    EXPECT_EQ(recovered.abortReason, "interrupted");
    EXPECT_EQ(recovered.rowVersion, 2);  // an editor of the running version is refused

    // The owner that still beats keeps its run: a beat moves its heartbeat and nothing else.
    const auto before = *runs.find(fresh);
    const auto stampBefore = rowStamp(office.connection(), "runs", "id", fresh);
    EXPECT_EQ(runs.beat("tunnel-pc:4242"), 1);
    EXPECT_EQ(runs.beat("nobody:1"), 0);
    const auto stampAfter = rowStamp(office.connection(), "runs", "id", fresh);
    EXPECT_EQ(stampAfter->version, stampBefore->version);
    EXPECT_EQ(stampAfter->writtenAt, stampBefore->writtenAt);
    EXPECT_EQ(runs.find(fresh)->notes, before.notes);
    EXPECT_EQ(runs.abortInterrupted(), 0);
}

TEST(Heartbeat, WhoHasStoppedFollowsTheOwnerAndItsLastBeat) {
    const double now = lab::isoTimeToSeconds("2026-12-18T12:00:00Z", "now");
    const std::string recent = "2026-12-18T11:59:30Z", old = "2026-12-18T11:58:00Z";
    // No owner recorded (version <= 2): stopped, whatever the beat.
    EXPECT_TRUE(ownerStopped("", recent, now));
    // This process: never stopped, however old its last beat.
    EXPECT_FALSE(ownerStopped(processOwner(), old, now));
    // A process of this host that has ended: stopped although it beat recently.
    const std::string self = processOwner();
    const std::string thisHost = self.substr(0, self.rfind(':'));
    EXPECT_TRUE(ownerStopped(thisHost + ":" + std::to_string(dbtest::deadPid()), recent, now));
    // Another host: its last beat decides (timeout kHeartbeatTimeoutSeconds = 60 s).
    EXPECT_FALSE(ownerStopped("tunnel-pc:4242", recent, now));
    EXPECT_TRUE(ownerStopped("tunnel-pc:4242", old, now));
    EXPECT_FALSE(ownerStopped("tunnel-pc:4242", "2026-12-18T11:59:00.5Z", now));  // 59.5 s
    // No beat recorded: a program before schema 7 stored it, and does not beat; as then, a
    // process of another host keeps its run.
    EXPECT_FALSE(ownerStopped("tunnel-pc:4242", "", now));
}

// A station correcting a run another station is recording does not take the run over (its
// owner and heartbeat stay); the recorder's finish keeps that correction, and a run recovered
// as interrupted elsewhere is neither recorded into nor finished again.
TEST_P(SeveralWriters, ACorrectionOfALiveRunKeepsItsOwnerAndTheFinishKeepsTheCorrection) {
    const dbtest::Target f{target("live_fix")};
    {
        Database db(f.path);
        dbtest::fillBundled(db.connection());
    }
    Database tunnel(f.path), office(f.path);
    office.connection().setAuthor("bo@office");
    RecordedRunSpec spec;
    spec.specimen = "W-0290";
    spec.series = "live";
    spec.velocity = 12;
    auto live = beginRecordedRun(tunnel.connection(), spec);
    const auto ownerOf = [&](Connection& c) {
        Statement st(c, "SELECT owner || '|' || heartbeat_at FROM runs WHERE id = ?");
        st.bind(1, live.id);
        st.step();
        return st.getText(0);
    };
    const std::string owned = ownerOf(tunnel.connection());
    ASSERT_EQ(owned.substr(0, owned.find('|')), processOwner());
    auto fix = *RunRepository(office.connection()).find(live.id);
    fix.notes = "tunnel fan at 40 %";
    RunRepository(office.connection()).update(fix);
    EXPECT_EQ(ownerOf(office.connection()), owned);  // neither owner nor heartbeat moved

    live.zeroBendingBefore = 0.125;
    live.notes = "recorded by the test";
    signal::TimeHistory h;
    const auto done = finishRecordedRun(tunnel.connection(), live, h, 0.01, "stopped by the test");
    EXPECT_EQ(done.reduced.run.status, lab::RunStatus::Aborted);
    EXPECT_EQ(done.reduced.run.notes, "tunnel fan at 40 % | recorded by the test");
    EXPECT_EQ(done.reduced.run.zeroBendingBefore, 0.125);

    // Recovered elsewhere: the recorder's next chunk and its finish are refused.
    auto second = beginRecordedRun(tunnel.connection(), spec);
    RecordingWriter w(tunnel.connection(), second.id, {{"bending", "mV/V"}}, 1000.0, 10);
    {
        Statement st(office.connection(), "UPDATE runs SET status = 'aborted', abort_reason = "
                                          "'interrupted', owner = '' WHERE id = ?");
        st.bind(1, second.id).run();
    }
    signal::SampleChunk k;
    k.channels = {std::vector<double>(10, 0.5)};
    EXPECT_NE(dbtest::errorOf([&] { w.append(k); }).find("must be running"), std::string::npos);
    EXPECT_NE(dbtest::errorOf([&] {
                  finishRecordedRun(tunnel.connection(), second, h, 0.01, "");
              }).find("must still be running"),
              std::string::npos);
    EXPECT_EQ(RunRepository(office.connection()).find(second.id)->status, lab::RunStatus::Aborted);
}

// The recorder beats with every chunk it writes.
TEST_P(SeveralWriters, TheRecorderBeatsWithEachChunk) {
    const dbtest::Target f{target("recorder_beats")};
    Database db(f.path);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    const auto sid = SeriesRepository(c).insert(dbtest::series("W-0290", "recorded"));
    auto r = dbtest::run(sid, 1);
    r.status = lab::RunStatus::Running;
    r.endedAt.clear();
    const auto rid = RunRepository(c).insert(r);
    {
        Statement old(c, "UPDATE runs SET heartbeat_at = '2026-01-01T00:00:00Z' WHERE id = ?");
        old.bind(1, rid).run();
    }
    RecordingWriter w(c, rid, {{"bending", "mV/V"}}, 1000.0, 10);
    signal::SampleChunk k;
    k.channels = {std::vector<double>(10, 0.5)};
    const double before = lab::isoTimeToSeconds(lab::nowIso(), "now");
    w.append(k);  // 10 frames: one chunk flushed
    Statement st(c, "SELECT heartbeat_at FROM runs WHERE id = ?");
    st.bind(1, rid);
    ASSERT_TRUE(st.step());
    EXPECT_GE(lab::isoTimeToSeconds(st.getText(0), "heartbeat"), before - 0.001);
}

// What a view polls (db/ExternalChanges.h): another station's write, yes; one's own write, a
// heartbeat and a recording's chunks, no. On a server by LISTEN/NOTIFY.
TEST_P(SeveralWriters, AViewHearsOtherStationsWritesButNotItsOwnNorHeartbeats) {
    const dbtest::Target f{target("notify")};
    Database gui(f.path), tunnel(f.path);
    dbtest::fillBundled(tunnel.connection());
    const auto sid = SeriesRepository(tunnel.connection()).insert(dbtest::series("W-0290", "s"));
    auto r = dbtest::run(sid, 1);
    r.status = lab::RunStatus::Running;
    r.endedAt.clear();
    const auto rid = RunRepository(tunnel.connection()).insert(r);

    ExternalChanges changes(gui.connection());
    const double quiet = postgres() ? 0.5 : 0;  // how long a notification would take to arrive
    EXPECT_EQ(changes.listening(), postgres());
    EXPECT_FALSE(pollFor(changes, quiet));
    auto s = *SeriesRepository(tunnel.connection()).find(sid);
    s.notes = "written at the tunnel";
    SeriesRepository(tunnel.connection()).update(s);
    EXPECT_TRUE(pollFor(changes, kArrives));
    EXPECT_FALSE(pollFor(changes, quiet));  // reported once

    auto mine = *SeriesRepository(gui.connection()).find(sid);
    mine.notes = "written by this view's own station";
    SeriesRepository(gui.connection()).update(mine);
    changes.acknowledgeOwnWrites();
    EXPECT_FALSE(pollFor(changes, quiet));

    // The tunnel's recorder: heartbeats and chunks change no record a view shows.
    RunRepository(tunnel.connection()).beatRun(rid);
    {
        RecordingWriter w(tunnel.connection(), rid, {{"bending", "mV/V"}}, 1000.0, 10);
        signal::SampleChunk k;
        k.channels = {std::vector<double>(10, 0.25)};
        w.append(k);
    }
    EXPECT_FALSE(pollFor(changes, quiet));
    // Ending the run is a change.
    auto done = *RunRepository(tunnel.connection()).find(rid);
    done.status = lab::RunStatus::Complete;
    done.endedAt = lab::nowIso();
    RunRepository(tunnel.connection()).update(done);
    EXPECT_TRUE(pollFor(changes, kArrives));
    EXPECT_EQ(scalar(gui.connection(), "SELECT count(*) FROM runs WHERE status = 'complete'"), 1);
}
