// Parsing the bundled reference CSVs (a baseline for the I/O benchmarks).
#include "core/io/BundledResources.h"
#include "core/io/Csv.h"

#include <benchmark/benchmark.h>

static void BM_ParseSpecimensCsv(benchmark::State& state) {
    const std::string& text = flutter::bundled::specimensCsv();
    for (auto _ : state) benchmark::DoNotOptimize(flutter::csv::parse(text));
}
BENCHMARK(BM_ParseSpecimensCsv);
