// Database speed targets: storing a 1 000 000-sample time history (one float64 BLOB, one
// transaction) and loading a series of 200 runs with the calibrations they refer to. Files on
// tmpfs (/dev/shm) when there is one (tests/db/TestDb.h), so the figures are the program's,
// not the shared disk's fsync; BENCHMARKS.md says so.
#include "db/Database.h"
#include "db/Fixtures.h"
#include "db/TestDb.h"
#include "db/TimeHistoryRepository.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

using namespace flutter;
using namespace flutter::db;

namespace {
const char* kCode = "P-0290";

std::int64_t seedSeries(Connection& c, const std::string& name, int runs) {
    CalibrationRepository cr(c);
    const auto b = cr.insert(dbtest::calibration(kCode, 0.01));
    auto tk = dbtest::calibration(kCode, 0.02);
    tk.channel = lab::GaugeChannel::Torsion;
    const auto t = cr.insert(tk);
    const auto sid = SeriesRepository(c).insert(dbtest::series(kCode, name));
    RunRepository rr(c);
    Transaction tx(c);
    for (int i = 0; i < runs; ++i) {
        auto r = dbtest::run(sid, i);
        r.bendingCalibrationId = b, r.torsionCalibrationId = t;
        rr.insert(r, false);
    }
    tx.commit();
    return sid;
}
}  // namespace

static void BM_DbStoreTimeHistory1e6(benchmark::State& s) {
    dbtest::TempFile f("bench_th");
    Database db(f.path);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    const auto sid = seedSeries(c, "th", 1);
    const auto rid = RunRepository(c).forSeries(sid).front().id;
    lab::TimeHistory h;
    h.runId = rid;
    h.unit = "mV/V";
    h.sampleRate = 10000;
    h.samples.resize(1000000);
    for (std::size_t i = 0; i < h.samples.size(); ++i) h.samples[i] = std::sin(0.01 * double(i));
    int n = 0;
    for (auto _ : s) {
        h.channel = "bending" + std::to_string(n++);  // unique per (run, channel)
        benchmark::DoNotOptimize(TimeHistoryRepository(c).store(h));
    }
    s.SetBytesProcessed(std::int64_t(s.iterations()) * std::int64_t(h.samples.size() * 8));
}
BENCHMARK(BM_DbStoreTimeHistory1e6)->Unit(benchmark::kMillisecond);

// Load the series by name, its runs, and every calibration version the runs refer to, on an
// open connection (as in the application; the cost of opening the file is the next benchmark).
static void BM_DbLoadSeries200RunsWithCalibrations(benchmark::State& s) {
    dbtest::TempFile f("bench_series");
    Database db(f.path);
    auto& c = db.connection();
    dbtest::fillBundled(c);
    seedSeries(c, "speed sweep", 200);
    std::size_t runs = 0, cals = 0;
    for (auto _ : s) {
        const auto series = SeriesRepository(c).find("speed sweep");
        const auto rs = RunRepository(c).forSeries(series->id);
        std::map<std::int64_t, lab::Calibration> used;
        CalibrationRepository cr(c);
        for (const auto& r : rs)
            for (auto id : {r.bendingCalibrationId, r.torsionCalibrationId})
                if (id && !used.count(id)) used.emplace(id, *cr.find(id));
        runs = rs.size(), cals = used.size();
        benchmark::DoNotOptimize(used.size());
    }
    s.counters["runs"] = double(runs);
    s.counters["calibrations"] = double(cals);
}
BENCHMARK(BM_DbLoadSeries200RunsWithCalibrations)->Unit(benchmark::kMillisecond);

// Opening the database file (migrations check, quick_check of the small file) plus the load.
static void BM_DbOpenAndLoadSeries200Runs(benchmark::State& s) {
    dbtest::TempFile f("bench_open");
    {
        Database db(f.path);
        dbtest::fillBundled(db.connection());
        seedSeries(db.connection(), "speed sweep", 200);
    }
    for (auto _ : s) {
        Database db(f.path);
        auto& c = db.connection();
        const auto rs = RunRepository(c).forSeries(SeriesRepository(c).find("speed sweep")->id);
        benchmark::DoNotOptimize(CalibrationRepository(c).forSpecimen(kCode).size() + rs.size());
    }
}
BENCHMARK(BM_DbOpenAndLoadSeries200Runs)->Unit(benchmark::kMillisecond);
