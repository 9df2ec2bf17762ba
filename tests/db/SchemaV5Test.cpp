// Schema version 5: a channel's samples in chunks (time_history_chunks), written while the run
// records (RecordingWriter, TimeHistoryRepository::append), checked per chunk and in total; the
// migration 4 -> 5 of single-BLOB channels; recorded histories of completed runs immutable.
#include "Fixtures.h"
#include "TestDb.h"
#include "core/common/Error.h"
#include "db/Acquisition.h"
#include "db/Database.h"
#include "db/ExportFolder.h"
#include "db/Migrations.h"
#include "db/RecordCheck.h"
#include "db/RepoSupport.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/TimeHistoryRepository.h"

#include <algorithm>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <gtest/gtest.h>
#include <limits>
#include <sys/wait.h>
#include <unistd.h>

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

// Awkward float64 values: signed zero, subnormal, extremes, a NaN payload's neighbour (finite
// only: stored samples are finite), and ordinary ones. Their bytes must survive unchanged.
std::vector<double> awkwardSamples(std::size_t n) {
    std::vector<double> v = {-0.0,
                             std::numeric_limits<double>::denorm_min(),
                             std::numeric_limits<double>::max(),
                             -std::numeric_limits<double>::min(),
                             0.1,
                             1.0 / 3.0};
    for (std::size_t i = v.size(); i < n; ++i) v.push_back(std::sin(0.37 * double(i)) * 1e-3);
    return v;
}

std::int64_t addRun(Connection& c, int seq, lab::RunStatus status) {
    auto sid = SeriesRepository(c).all().empty()
                   ? SeriesRepository(c).insert(dbtest::series("W-0290", "chunks"))
                   : SeriesRepository(c).all().front().id;
    auto r = dbtest::run(sid, seq);
    r.status = status;
    if (status == lab::RunStatus::Running) r.endedAt.clear();
    return RunRepository(c).insert(r);
}

// A version-4 file: the bundled materials and specimens, one run with a bending channel of
// awkward samples, an empty torsion channel, written as version 4 wrote them (one BLOB each).
// The records are written by today's repositories into `latest` (a latest-schema file, kept by
// the caller) and copied into the version-4 file column by column.
void buildVersion4(const std::string& path, const std::vector<double>& samples,
                   const std::string& latest) {
    std::int64_t rid = 0;
    {
        Database src(latest);
        dbtest::fillBundled(src.connection());
        rid = addRun(src.connection(), 1, lab::RunStatus::Complete);
    }
    Connection c(path);
    migrateTo(c, 4);
    ASSERT_EQ(c.userVersion(), 4);
    {
        Connection src(latest);
        dbtest::copyRowsIntoOlderSchema(src, c, {"materials", "specimens", "test_series", "runs"});
    }
    Statement th(c, "INSERT INTO time_histories(run_id, channel, unit, sample_rate_hz,"
                    " sample_count, samples, sw_version, written_at) VALUES (?,?,?,?,?,?,?,?)");
    th.bindAll(rid, std::string("bending"), std::string("mV/V"), 1000.0,
               static_cast<std::int64_t>(samples.size()));
    th.bindBlob(6, samples.data(), samples.size() * 8);
    th.bind(7, "0.4.0").bind(8, "2026-01-01T00:00:00Z").run();
    th.bindAll(rid, std::string("torsion"), std::string("mV/V"), 1000.0, std::int64_t(0));
    th.bindBlob(6, "", 0);
    th.bind(7, "0.4.0").bind(8, "2026-01-01T00:00:00Z").run();
}

struct Folder {
    std::string path;
    explicit Folder(const std::string& tag) : path(dbtest::tempPath(tag)) {
        std::filesystem::remove_all(path);
    }
    ~Folder() { std::filesystem::remove_all(path); }
};

std::map<std::string, std::string> folderFiles(const std::string& dir) {
    std::map<std::string, std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        out[e.path().filename().string()] = dbtest::slurp(e.path().string());
    return out;
}

signal::SampleChunk chunkOf(std::size_t first, std::size_t n) {
    signal::SampleChunk k;
    k.firstFrame = first;
    k.channels.resize(2);
    for (std::size_t i = first; i < first + n; ++i) {
        k.channels[0].push_back(0.5 + 1e-3 * double(i));
        k.channels[1].push_back(-0.25 * double(i % 7));
    }
    return k;
}

const std::vector<signal::ChannelInfo> kBridges = {{"bending", "V"}, {"torsion", "V"}};

}  // namespace

TEST(SchemaV5, Version4HistoriesBecomeOneChunkEachByteForByte) {
    TempFile f("v4hist"), latest("v4hist_src");
    const auto samples = awkwardSamples(1000);
    buildVersion4(f.path, samples, latest.path);
    Database db(f.path);
    EXPECT_EQ(db.migratedFrom(), 4);
    EXPECT_EQ(db.schemaVersion(), kLatestSchemaVersion);  // 4 -> 5 -> 6
    auto& c = db.connection();
    EXPECT_EQ(scalar(c, "SELECT count(*) FROM time_histories"), 2);
    // The non-empty channel is one chunk holding version 4's BLOB exactly; the empty one none.
    EXPECT_EQ(scalar(c, "SELECT count(*) FROM time_history_chunks"), 1);
    Statement blob(c, "SELECT k.seq, k.first_sample, k.sample_count, k.samples, k.sw_version,"
                      " k.written_at FROM time_history_chunks k JOIN time_histories h"
                      " ON h.id = k.time_history_id WHERE h.channel = 'bending'");
    ASSERT_TRUE(blob.step());
    EXPECT_EQ(blob.getInt(0), 0);
    EXPECT_EQ(blob.getInt(1), 0);
    EXPECT_EQ(blob.getInt(2), 1000);
    ASSERT_EQ(blob.blobSize(3), samples.size() * 8);
    EXPECT_EQ(std::memcmp(blob.blobData(3), samples.data(), samples.size() * 8), 0);
    EXPECT_EQ(blob.getText(4), "0.4.0");  // the stamp of the write that stored the samples
    EXPECT_EQ(blob.getText(5), "2026-01-01T00:00:00Z");
    TimeHistoryRepository repo(c);
    const auto run = RunRepository(c).forSeries(SeriesRepository(c).all().front().id).front();
    const auto h = repo.load(run.id, "bending");
    ASSERT_TRUE(h);
    ASSERT_EQ(h->samples.size(), samples.size());
    EXPECT_EQ(std::memcmp(h->samples.data(), samples.data(), samples.size() * 8), 0);
    EXPECT_TRUE(std::signbit(h->samples[0]));  // -0.0 stayed negative zero
    const auto info = repo.info(run.id, "bending");
    EXPECT_EQ(info->origin, HistoryOrigin::Imported);
    EXPECT_EQ(info->samples, 1000);
    EXPECT_EQ(info->chunks, 1);
    EXPECT_TRUE(repo.load(run.id, "torsion")->samples.empty());
    const auto check = checkDatabase(f.path);
    EXPECT_TRUE(check.ok) << (check.invalidRecords.empty() ? check.integrity
                                                           : check.invalidRecords[0].second);
}

// `db export` writes the same files from the same data before and after the migration.
TEST(SchemaV5, ExportOfTheSameDataIsUnchangedByTheMigration) {
    // "Before": the records as the latest-schema file they were copied from holds them (today's
    // export cannot read a version-4 file).
    TempFile f("v4exp"), latest("v4exp_src");
    buildVersion4(f.path, awkwardSamples(64), latest.path);
    Folder before("exp-v4"), after("exp-v5");
    {
        Connection c(latest.path);
        exportFolder(c, before.path);
    }
    {
        Database db(f.path);
        ASSERT_EQ(db.migratedFrom(), 4);
        exportFolder(db.connection(), after.path);
    }
    const auto a = folderFiles(before.path), b = folderFiles(after.path);
    EXPECT_GT(a.size(), 3u);
    EXPECT_EQ(a, b);
}

// A recording written chunk by chunk while the run is running: every committed chunk is in
// the file for any other reader at once, and the whole record loads back sample for sample.
TEST(SchemaV5, RecordingWriterCommitsEachChunkWhileTheRunIsRunning) {
    TempFile f("chunks");
    Database db(f.path);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    const auto rid = addRun(c, 1, lab::RunStatus::Running);
    const std::int64_t sync = scalar(c, "PRAGMA synchronous");
    {  // while a writer lives its connection commits without fsync; restored after
        RecordingWriter other(c, addRun(c, 2, lab::RunStatus::Running), kBridges, 2000);
        EXPECT_EQ(scalar(c, "PRAGMA synchronous"), std::min<std::int64_t>(sync, 1));
    }
    EXPECT_EQ(scalar(c, "PRAGMA synchronous"), sync);
    RecordingWriter w(c, rid, kBridges, 2000);
    Connection reader(f.path);  // another connection: sees committed data only
    const std::size_t sizes[] = {4096, 4096, 1020};
    std::size_t first = 0;
    for (std::size_t n : sizes) {
        w.append(chunkOf(first, n));
        first += n;
        EXPECT_EQ(scalar(reader, "SELECT sum(sample_count) FROM time_history_chunks"),
                  2 * std::int64_t(first));
        const std::string total =
            "SELECT min(sample_count) FROM time_histories WHERE run_id = " + std::to_string(rid);
        EXPECT_EQ(scalar(reader, total.c_str()), std::int64_t(first));
    }
    EXPECT_EQ(w.frames(), 9212);
    EXPECT_EQ(w.chunks(), 3);
    EXPECT_EQ(RunRepository(c).find(rid)->status, lab::RunStatus::Running);
    const auto whole = chunkOf(0, 9212);
    const auto h = loadRunHistory(c, rid);
    ASSERT_EQ(h.channels.size(), 2u);
    EXPECT_EQ(h.channels[0].name, "bending");
    EXPECT_EQ(h.channels[0].unit, "V");
    EXPECT_EQ(h.sampleRateHz, 2000);
    EXPECT_EQ(h.channels[0].samples, whole.channels[0]);
    EXPECT_EQ(h.channels[1].samples, whole.channels[1]);
    const auto info = TimeHistoryRepository(c).info(rid, "torsion");
    EXPECT_EQ(info->origin, HistoryOrigin::Recorded);
    EXPECT_EQ(info->chunks, 3);
}

TEST(SchemaV5, RecordingWriterRefusesARunNotRunningAndChannelsAlreadyStored) {
    TempFile f("chunks-refuse");
    Database db(f.path);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    const auto done = addRun(c, 1, lab::RunStatus::Complete);
    EXPECT_EQ(errorOf([&] { RecordingWriter(c, done, kBridges, 100); }),
              "run id " + std::to_string(done) +
                  " status = complete: must be running to record into it");
    EXPECT_EQ(errorOf([&] { RecordingWriter(c, 999, kBridges, 100); }),
              "run id = 999: run 999 does not exist in this database");
    const auto rid = addRun(c, 2, lab::RunStatus::Running);
    RecordingWriter w(c, rid, kBridges, 100);
    EXPECT_EQ(errorOf([&] { RecordingWriter(c, rid, kBridges, 100); }),
              "run id " + std::to_string(rid) +
                  " time history 'bending' = stored: must not be stored before recording it");
    auto bad = chunkOf(0, 10);
    bad.channels[1][3] = std::nan("");
    EXPECT_NE(errorOf([&] { w.append(bad); }).find("must be finite"), std::string::npos);
    // Nothing written partially: the bending half of the refused chunk is not stored either.
    EXPECT_EQ(scalar(c, "SELECT count(*) FROM time_history_chunks"), 0);
    EXPECT_EQ(scalar(c, "SELECT max(sample_count) FROM time_histories"), 0);
}

// The database keeps a channel's chunks contiguous, and load() and `db check` find a header
// whose total disagrees with its chunks or a chunk shorter than its count.
TEST(SchemaV5, ChunksAreContiguousAndCheckedPerChunkAndInTotal) {
    TempFile f("chunks-check");
    {
        Database db(f.path);
        auto& c = db.connection();
        dbtest::fillBundled(c);
        const auto rid = addRun(c, 1, lab::RunStatus::Running);
        TimeHistoryRepository repo(c);
        const auto id = repo.beginRecorded(rid, "bending", "V", 100);
        const double s[3] = {1, 2, 3};
        EXPECT_EQ(repo.append(id, s, 3), 3);
        EXPECT_EQ(repo.append(id, s, 2), 5);
        // A chunk that does not start where the stored samples end, or repeats a number.
        const std::string blob = TimeHistoryRepository::encode(s, 1);
        auto insert = [&](int seq, int first) {
            Statement st(c, "INSERT INTO time_history_chunks(time_history_id, seq, first_sample,"
                            " sample_count, samples, sw_version, written_at)"
                            " VALUES (?, ?, ?, 1, ?, 'v', 'w')");
            st.bindAll(id, seq, first);
            st.bindBlob(4, blob.data(), blob.size());
            st.run();
        };
        EXPECT_NE(errorOf([&] { insert(2, 4); }).find("must start where the stored samples end"),
                  std::string::npos);
        EXPECT_NE(errorOf([&] { insert(1, 5); }).find("must start where the stored samples end"),
                  std::string::npos);
        // A chunk whose BLOB is not its count's length is refused by its CHECK.
        Statement wrong(c, "INSERT INTO time_history_chunks(time_history_id, seq, first_sample,"
                           " sample_count, samples, sw_version, written_at)"
                           " VALUES (?, 2, 5, 2, ?, 'v', 'w')");
        wrong.bind(1, id).bindBlob(2, blob.data(), blob.size());
        EXPECT_THROW(wrong.run(), DbError);
        EXPECT_THROW(c.exec("UPDATE time_history_chunks SET sample_count = 9"), DbError);
        EXPECT_EQ(repo.load(rid, "bending")->samples, (std::vector<double>{1, 2, 3, 1, 2}));
        // A header that disagrees with its chunks (as a damaged or hand-edited file might).
        c.exec("UPDATE time_histories SET sample_count = 7");
        EXPECT_EQ(errorOf([&] { repo.load(rid, "bending"); }),
                  "time history 'bending' of run id " + std::to_string(rid) +
                      ": its chunks hold 5 samples, its header says 7");
    }
    const auto r = checkDatabase(f.path);
    EXPECT_FALSE(r.ok);
    ASSERT_EQ(r.invalidRecords.size(), 1u);
    EXPECT_NE(r.invalidRecords[0].second.find("its chunks hold 5 samples, its header says 7"),
              std::string::npos)
        << r.invalidRecords[0].second;
    bool listed = false;
    for (const auto& [table, n] : r.rowCounts)
        if (table == "time_history_chunks") listed = n == 2;
    EXPECT_TRUE(listed);
}

// import signal replaces imported channels but never a recorded one of a completed run.
TEST(SchemaV5, RecordedHistoryOfACompletedRunIsImmutable) {
    TempFile f("immutable");
    Database db(f.path);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    const auto rid = addRun(c, 1, lab::RunStatus::Running);
    RecordingWriter(c, rid, kBridges, 100).append(chunkOf(0, 50));
    signal::TimeHistory csv;
    csv.sampleRateHz = 100;
    csv.channels = {{"bending", "V", std::vector<double>(20, 0.1)}};
    auto run = *RunRepository(c).find(rid);
    run.status = lab::RunStatus::Complete;
    run.endedAt = run.startedAt;
    RunRepository(c).update(run);
    EXPECT_EQ(errorOf([&] { storeRunHistory(c, rid, csv, true); }),
              "run id " + std::to_string(rid) +
                  " time history 'bending' = recorded: was recorded with the run, which is "
                  "complete: a recorded time history is immutable (imported ones can be "
                  "replaced)");
    EXPECT_EQ(loadRunHistory(c, rid).channels[0].samples, chunkOf(0, 50).channels[0]);
    // An imported channel of the same run (another name) is stored and replaced as before.
    csv.channels[0].name = "velocity";
    storeRunHistory(c, rid, csv, true);
    csv.channels[0].samples.assign(30, 0.2);
    storeRunHistory(c, rid, csv, true);
    EXPECT_EQ(TimeHistoryRepository(c).load(rid, "velocity")->samples.size(), 30u);
}

// A process killed while recording: the next opening marks its run interrupted and the run
// holds every chunk committed before the kill; the file checks clean.
TEST(SchemaV5, SigkillWhileRecordingKeepsTheCommittedChunks) {
    TempFile f("sigkill");
    std::int64_t rid = 0;
    {
        Database db(f.path);
        dbtest::fillBundled(db.connection());
        SeriesRepository(db.connection()).insert(dbtest::series("W-0290", "chunks"));
    }
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {  // the recording process: 5 chunks, then it waits to be killed
        ::close(fds[0]);
        Database db(f.path);
        const auto id = addRun(db.connection(), 1, lab::RunStatus::Running);
        RecordingWriter w(db.connection(), id, kBridges, 1000);
        for (int i = 0; i < 5; ++i) w.append(chunkOf(std::size_t(i) * 100, 100));
        const std::int64_t msg = id;
        if (::write(fds[1], &msg, sizeof msg) != sizeof msg) ::_exit(2);
        for (;;) ::pause();
    }
    ::close(fds[1]);
    ASSERT_EQ(::read(fds[0], &rid, sizeof rid), ssize_t(sizeof rid));
    ::close(fds[0]);
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    Database db(f.path);
    ASSERT_EQ(db.interruptedRunIds(), std::vector<std::int64_t>{rid});
    const auto run = RunRepository(db.connection()).find(rid);
    EXPECT_EQ(run->status, lab::RunStatus::Aborted);
    EXPECT_EQ(run->abortReason, "interrupted");
    const auto h = loadRunHistory(db.connection(), rid);
    EXPECT_EQ(h.channels[0].samples, chunkOf(0, 500).channels[0]);
    EXPECT_EQ(h.channels[1].samples, chunkOf(0, 500).channels[1]);
    const auto check = checkDatabase(f.path);
    EXPECT_TRUE(check.ok) << check.integrity;
}
