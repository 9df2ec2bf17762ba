// Modal identification (docs/modal-identification.md): a 10 s, 2-channel, 2 kHz record of the
// lab's two modes (1st bending 9.3 Hz at 1%, 1st torsion 30.5 Hz at 2%, 10% noise; the
// synthetic record of tests/core/signal/ModalRecords.h), identified in the band 5–45 Hz with
// the default 8 jackknife segments. Target: ≤ 50 ms. Counters: the identified frequencies and
// damping ratios (to show the run identified what it should), and the decimated rate.
#include "core/signal/ModalIdentification.h"
#include "core/signal/ModalRecords.h"

#include <benchmark/benchmark.h>

#include <random>
#include <utility>

using namespace flutter;
using namespace flutter::signal;

namespace {
ModalIdentificationOptions benchOptions() {
    ModalIdentificationOptions o;
    o.minFrequencyHz = 5;
    o.maxFrequencyHz = 45;
    o.modes = {{"1B", 5, 15}, {"1T", 20, 40}};
    return o;
}

void report(benchmark::State& s, const ModalIdentification& r) {
    s.counters["f_1B_hz"] = r.modes[0].frequencyHz;
    s.counters["zeta_1B"] = r.modes[0].dampingRatio;
    s.counters["f_1T_hz"] = r.modes[1].frequencyHz;
    s.counters["zeta_1T"] = r.modes[1].dampingRatio;
    s.counters["analysis_rate_hz"] = r.analysisRateHz;
    s.counters["converged"] = r.status.code == SolverReason::Converged ? 1 : 0;
}
}  // namespace

// Output-only (SSI-cov, correlation-function refinement, jackknife): the target.
static void BM_ModalIdOutputOnly10s2kHz(benchmark::State& s) {
    std::mt19937 rng(1);
    const TimeHistory h = test::stationaryRecord(test::wingPair(0.01, 0.02, 10, 2000, 0.1), rng);
    const ModalIdentificationOptions o = benchOptions();
    ModalIdentification r;
    for (auto _ : s) {
        r = identifyOutputOnly(h, o);
        benchmark::DoNotOptimize(std::as_const(r.modes).data());  // see BenchMain.cpp
    }
    report(s, r);
}
BENCHMARK(BM_ModalIdOutputOnly10s2kHz)->Unit(benchmark::kMillisecond);

// Free decay (Hankel poles, least-squares fit of the decay) of the same length and rate.
static void BM_ModalIdFreeDecay10s2kHz(benchmark::State& s) {
    std::mt19937 rng(1);
    const TimeHistory h = test::freeDecayRecord(test::wingPair(0.01, 0.02, 10, 2000, 0.1), rng);
    const ModalIdentificationOptions o = benchOptions();
    ModalIdentification r;
    for (auto _ : s) {
        r = identifyFreeDecay(h, o);
        benchmark::DoNotOptimize(std::as_const(r.modes).data());
    }
    report(s, r);
}
BENCHMARK(BM_ModalIdFreeDecay10s2kHz)->Unit(benchmark::kMillisecond);

// The live view's cost per update: frames arrive one by one (decimated and summed as they
// come); the range is the block of frames pushed per iteration (0.1 s at 2 kHz).
static void BM_ModalIdLivePush200Frames(benchmark::State& s) {
    std::mt19937 rng(1);
    const TimeHistory h = test::stationaryRecord(test::wingPair(0.01, 0.02, 10, 2000, 0.1), rng);
    OutputOnlyIdentifier live(2000, {"bending", "torsion"}, benchOptions(), 1.25);
    std::size_t k = 0;
    for (auto _ : s) {
        for (int j = 0; j < 200; ++j, k = (k + 1) % h.frames()) {
            const double frame[2] = {h.channels[0].samples[k], h.channels[1].samples[k]};
            live.push(frame);
        }
    }
    benchmark::DoNotOptimize(live.receivedDurationS());
}
BENCHMARK(BM_ModalIdLivePush200Frames)->Unit(benchmark::kMicrosecond);
