// Crash safety: SIGKILL in the middle of an import, two importing processes at once.
#include "TestDb.h"
#include "core/common/Error.h"
#include "db/Database.h"
#include "db/LabCsv.h"
#include "db/MaterialRepository.h"
#include "db/SpecimenRepository.h"

#include <chrono>
#include <csignal>
#include <gtest/gtest.h>
#include <random>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace flutter;
using namespace flutter::db;
using dbtest::TempFile;

namespace {
std::string bigRunsCsv(const std::string& series, int n) {
    std::string s = "series,specimen,series_kind,sequence,started_at,ended_at,status,velocity_m_s,"
                    "root_angle_deg,"
                    "output_unit,mean_bending,notes\n";
    for (int i = 0; i < n; ++i) {
        char t[32];
        std::snprintf(t, sizeof t, "2026-03-01T%02d:%02d:%02dZ", i / 3600 % 24, i / 60 % 60,
                      i % 60);
        s += series + ",P-0290,constant_velocity," + std::to_string(i) + "," + t + "," + t +
             ",complete," + std::to_string(5 + i % 30) + ",2,mV/V,0.5,\"run, " + std::to_string(i) +
             "\"\n";
    }
    return s;
}

void prepare(const std::string& path) {
    Database db(path);
    auto& c = db.connection();
    MaterialRepository(c).insert(laminate::MaterialLibrary::bundled().plies[0]);
    MaterialRepository(c).insert(laminate::MaterialLibrary::bundled().isotropic[0]);
    SpecimenRepository(c).insert(structure::bundledSpecimen("P-0290"));
}

std::int64_t runCount(const std::string& path) {
    Connection c(path);
    Statement st(c, "SELECT count(*) FROM runs");
    st.step();
    return st.getInt(0);
}

// In a forked child: open, import, exit 0 (or 3 on error). Never returns.
[[noreturn]] void childImport(const std::string& path, const std::string& csv) {
    int code = 0;
    try {
        Database db(path);
        importCsv(db.connection(), CsvEntity::Runs, csv);
    } catch (...) {
        code = 3;
    }
    ::_exit(code);
}
}  // namespace

TEST(Reliability, SigkillMidImportLeavesAllOrNothingAt20KillPoints) {
    TempFile f("kill");
    prepare(f.path);
    constexpr int kRuns = 400;
    const std::string csv = bigRunsCsv("big", kRuns);
    // How long a whole import takes here, to spread the kill points over it (not asserted).
    auto t0 = std::chrono::steady_clock::now();
    pid_t probe = ::fork();
    ASSERT_GE(probe, 0);
    if (probe == 0) {
        TempFile scratch("killprobe");
        ::_exit(0 * (prepare(scratch.path), 0) + [&] {
            Database db(scratch.path);
            importCsv(db.connection(), CsvEntity::Runs, csv);
            return 0;
        }());
    }
    int st = 0;
    ::waitpid(probe, &st, 0);
    const auto whole = std::chrono::duration_cast<std::chrono::microseconds>(
        std::chrono::steady_clock::now() - t0);
    ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0);

    // Kill points adapt around the moment the import commits (a kill that left nothing moves
    // the next one later, a kill that left everything moves it earlier), with random jitter,
    // so that both outcomes occur whatever the machine's load; the commit is where a
    // partial write would show.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> jitter(0.6, 1.4);
    double centre = 0.8 * static_cast<double>(whole.count());
    int none = 0, all = 0;
    for (int k = 0; k < 20; ++k) {
        const auto delay = std::chrono::microseconds(static_cast<long>(centre * jitter(rng)));
        pid_t pid = ::fork();
        ASSERT_GE(pid, 0);
        if (pid == 0) childImport(f.path, csv);
        std::this_thread::sleep_for(delay);
        ::kill(pid, SIGKILL);
        ::waitpid(pid, &st, 0);
        // The reopened file is sound and holds the whole import or none of it.
        const auto report = checkDatabase(f.path);
        EXPECT_EQ(report.integrity, "ok") << "kill point " << k;
        EXPECT_EQ(report.foreignKeyViolations, 0);
        const auto n = runCount(f.path);
        EXPECT_TRUE(n == 0 || n == kRuns) << "kill point " << k << ": " << n << " runs";
        if (n == kRuns) {
            ++all;
            Connection c(f.path);
            c.exec("DELETE FROM runs; DELETE FROM test_series");  // reset for the next kill point
            centre *= 0.75;
        } else {
            ++none;
            centre *= 1.3;
        }
    }
    // Both outcomes should occur over 20 random points spread over the import time.
    EXPECT_GT(none, 0);
    EXPECT_GT(all, 0);
}

TEST(Reliability, TwoProcessesImportingAtOnceBothSucceed) {
    TempFile f("conc");
    prepare(f.path);
    const std::string a = bigRunsCsv("series A", 800), b = bigRunsCsv("series B", 800);
    pid_t pa = ::fork();
    ASSERT_GE(pa, 0);
    if (pa == 0) childImport(f.path, a);
    pid_t pb = ::fork();
    ASSERT_GE(pb, 0);
    if (pb == 0) childImport(f.path, b);
    int sa = 0, sb = 0;
    ::waitpid(pa, &sa, 0);
    ::waitpid(pb, &sb, 0);
    EXPECT_TRUE(WIFEXITED(sa) && WEXITSTATUS(sa) == 0);
    EXPECT_TRUE(WIFEXITED(sb) && WEXITSTATUS(sb) == 0);
    EXPECT_EQ(runCount(f.path), 1600);
    EXPECT_EQ(checkDatabase(f.path).integrity, "ok");
}

namespace {
std::uint32_t bigEndian32(const std::string& b, std::size_t at) {
    auto u = [&](std::size_t i) { return std::uint32_t(static_cast<unsigned char>(b[at + i])); };
    return (u(0) << 24) | (u(1) << 16) | (u(2) << 8) | u(3);
}
}  // namespace

// The state a SIGKILL inside a checkpoint leaves (CI met it once in the kill test above): page 1
// of the file already carries the new page count, the file is not yet extended, and the WAL
// beside it still holds every committed page. That is not corruption: the file opens, and the
// committed import is all there. Built here byte for byte from a WAL, so the case is
// deterministic.
TEST(Reliability, CheckpointCutAfterItsFirstPageOpensFromTheWal) {
    TempFile f("cutckpt"), copy("cutckpt_copy");
    prepare(f.path);
    Connection writer(f.path);
    writer.exec("PRAGMA wal_autocheckpoint=0");
    importCsv(writer, CsvEntity::Runs, bigRunsCsv("big", 400));
    // The writer stays open, so the WAL is not checkpointed: copy the file and its WAL.
    std::string file = dbtest::slurp(f.path);
    const std::string wal = dbtest::slurp(f.path + "-wal");
    dbtest::spit(copy.path + "-wal", wal);

    // Page 1 as the WAL's last frame of it has it, written over the file's (WAL format: 32-byte
    // header, then frames of a 24-byte header and one page).
    const std::uint32_t pageSize = bigEndian32(wal, 8);
    ASSERT_EQ(pageSize, file.size() % pageSize == 0 ? pageSize : 0u);
    std::size_t lastPage1 = 0;
    for (std::size_t at = 32; at + 24 + pageSize <= wal.size(); at += 24 + pageSize)
        if (bigEndian32(wal, at) == 1) lastPage1 = at + 24;
    ASSERT_GT(lastPage1, 0u) << "the import did not change page 1";
    file.replace(0, pageSize, wal.substr(lastPage1, pageSize));
    dbtest::spit(copy.path, file);
    const std::uint32_t statedPages = bigEndian32(file, 28);
    ASSERT_GT(std::uint64_t(statedPages) * pageSize, file.size())
        << "the case needs a header stating more pages than the file holds";

    {
        Database opened(copy.path);  // the refusal checks of every open, the header's among them
        Statement st(opened.connection(), "SELECT count(*) FROM runs");
        ASSERT_TRUE(st.step());
        EXPECT_EQ(st.getInt(0), 400);
    }
    EXPECT_EQ(checkDatabase(copy.path).integrity, "ok");
    // (Opening checkpointed the WAL into the copy, which is now whole.) Without its WAL the
    // same cut file is refused as truncated, naming the sizes.
    TempFile alone("cutckpt_alone");
    dbtest::spit(alone.path, file);
    try {
        Database d(alone.path);
        ADD_FAILURE() << "a truncated file without its WAL was opened";
    } catch (const DbError& e) {
        EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
    }
}
