// The database speed targets side by side on both backends (docs/database.md, "PostgreSQL"):
// an SQLite file on tmpfs and a PostgreSQL server over its Unix socket (the throw-away cluster
// of tests/db/PgCluster.h, fsync off like tmpfs): loading a 200-run series with its
// calibrations, storing a 10^6-sample time history, logging one run.
#include "db/Acquisition.h"
#include "db/Database.h"
#include "db/Fixtures.h"
#include "db/PgCluster.h"
#include "db/TestDb.h"
#include "db/TimeHistoryRepository.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>

using namespace flutter;
using namespace flutter::db;

namespace {
enum class Kind { Sqlite, Postgres };

// A new database of the backend with the bundled records; nullptr (and the benchmark skipped)
// when no server can be started.
std::unique_ptr<Database> open(Kind k, const std::string& tag, benchmark::State& s,
                               std::unique_ptr<dbtest::TempFile>& file) {
    std::string target;
    if (k == Kind::Sqlite) {
        file = std::make_unique<dbtest::TempFile>(tag);
        target = file->path;
    } else {
        std::string why;
        if (!dbtest::PgCluster::available(&why)) {
            s.SkipWithError(("PostgreSQL server could not be started: " + why).c_str());
            return nullptr;
        }
        target = dbtest::PgCluster::newDatabase(tag);
    }
    OpenOptions o;
    o.initServer = true;
    auto db = std::make_unique<Database>(target, o);
    dbtest::fillBundled(db->connection());
    return db;
}

std::int64_t seedSeries(Connection& c, const std::string& name, int runs) {
    CalibrationRepository cr(c);
    const auto b = cr.insert(dbtest::calibration("P-0290", 0.01));
    auto tk = dbtest::calibration("P-0290", 0.02);
    tk.channel = lab::GaugeChannel::Torsion;
    const auto t = cr.insert(tk);
    const auto sid = SeriesRepository(c).insert(dbtest::series("P-0290", name));
    Transaction tx(c);
    for (int i = 0; i < runs; ++i) {
        auto r = dbtest::run(sid, i);
        r.bendingCalibrationId = b, r.torsionCalibrationId = t;
        RunRepository(c).insert(r, false);
    }
    tx.commit();
    return sid;
}

void loadSeries200(benchmark::State& s, Kind k) {
    std::unique_ptr<dbtest::TempFile> f;
    auto db = open(k, "bench_pg_series", s, f);
    if (!db) return;
    auto& c = db->connection();
    seedSeries(c, "speed sweep", 200);
    for (auto _ : s) {
        const auto series = SeriesRepository(c).find("speed sweep");
        const auto rs = RunRepository(c).forSeries(series->id);
        std::map<std::int64_t, lab::Calibration> used;
        CalibrationRepository cr(c);
        for (const auto& r : rs)
            for (auto id : {r.bendingCalibrationId, r.torsionCalibrationId})
                if (id && !used.count(id)) used.emplace(id, *cr.find(id));
        benchmark::DoNotOptimize(used.size() + rs.size());
    }
}

void storeHistory1e6(benchmark::State& s, Kind k) {
    std::unique_ptr<dbtest::TempFile> f;
    auto db = open(k, "bench_pg_th", s, f);
    if (!db) return;
    auto& c = db->connection();
    const auto sid = seedSeries(c, "th", 1);
    lab::TimeHistory h;
    h.runId = RunRepository(c).forSeries(sid).front().id;
    h.unit = "mV/V";
    h.sampleRate = 10000;
    h.samples.resize(1000000);
    for (std::size_t i = 0; i < h.samples.size(); ++i) h.samples[i] = std::sin(0.01 * double(i));
    int n = 0;
    for (auto _ : s) {
        h.channel = "bending" + std::to_string(n++);
        benchmark::DoNotOptimize(TimeHistoryRepository(c).store(h));
    }
    s.SetBytesProcessed(std::int64_t(s.iterations()) * std::int64_t(h.samples.size() * 8));
}

// A new run of a series, numbered and stored `running` in one transaction (as a station
// starting a run does).
void logOneRun(benchmark::State& s, Kind k) {
    std::unique_ptr<dbtest::TempFile> f;
    auto db = open(k, "bench_pg_log", s, f);
    if (!db) return;
    RecordedRunSpec spec;
    spec.specimen = "P-0290";
    spec.series = "logged";
    spec.velocity = 12;
    for (auto _ : s) benchmark::DoNotOptimize(beginRecordedRun(db->connection(), spec).id);
}
}  // namespace

BENCHMARK_CAPTURE(loadSeries200, sqlite, Kind::Sqlite)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(loadSeries200, postgres, Kind::Postgres)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(storeHistory1e6, sqlite, Kind::Sqlite)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(storeHistory1e6, postgres, Kind::Postgres)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(logOneRun, sqlite, Kind::Sqlite)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(logOneRun, postgres, Kind::Postgres)->Unit(benchmark::kMillisecond);
