// Live acquisition (daq/, built only with libsigrok): sustained recording from libsigrok's
// demo device, the simulated rig's real-time pacing, and the ring buffer's cost per frame.
// The two real-time cases run for FLUTTERLAB_BENCH_DAQ_S seconds of wall time each (default
// 2; docs/acquisition.md has the 60 s and 10 s runs).
#ifdef FLUTTERLAB_BENCH_DAQ
#include "core/common/Units.h"
#include "daq/RealTimeSource.h"
#include "daq/Recorder.h"
#include "daq/SampleRing.h"
#include "daq/SigrokSource.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <ctime>

using namespace flutter;

namespace {

double benchSeconds() {
    const char* v = std::getenv("FLUTTERLAB_BENCH_DAQ_S");
    return v ? std::atof(v) : 2.0;
}

// Two bridge channels at 20 kHz each from the demo device, recorded in memory; counters: the
// frames recorded, dropped (must be 0), the ring's peak fill and the CPU share of the recorder.
void BM_DemoSustained2x20kHz(benchmark::State& state) {
    const double seconds = benchSeconds();
    for (auto _ : state) {
        daq::SigrokSourceOptions o;
        o.channels = {{"bending", "A1"}, {"torsion", "A2"}};
        o.sampleRateHz = 20000;
        o.durationS = seconds;
        daq::SigrokSource src(o);
        const std::clock_t c0 = std::clock();
        const daq::Recording r = daq::record(src);
        const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
        const auto s = src.stats();
        state.counters["frames"] = double(r.frames);
        state.counters["dropped"] = double(s.droppedFrames + r.missingFrames);
        state.counters["ring_peak_fill"] = double(s.maxRingFillFrames) / s.ringCapacityFrames;
        state.counters["cpu_share"] = cpu / r.wallSeconds;
        state.counters["seconds"] = r.wallSeconds;
        benchmark::DoNotOptimize(r.history.channels.data());
    }
}
BENCHMARK(BM_DemoSustained2x20kHz)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

// The simulated rig at 2 kHz x 2 released in 10 ms blocks on the wall clock: the lateness of
// the releases (mean, standard deviation = jitter, max) [ms].
void BM_SimulatedRigRealTimeJitter(benchmark::State& state) {
    const double seconds = benchSeconds();
    for (auto _ : state) {
        calibration::RunRigOptions run;
        run.velocity = 20;
        run.durationS = seconds;
        run.sampleRateHz = 2000;
        daq::SimulatedRigSource src(calibration::sinusoidalResponse(0.004, units::degToRad(1.0),
                                                                    0.006, units::degToRad(2.0),
                                                                    4.5, units::degToRad(30.0)),
                                    calibration::defaultInstrument(0.3, 0.001), run);
        const daq::Recording r = daq::record(src);
        const daq::PacingStats p = src.pacing();
        state.counters["late_mean_ms"] = p.meanLatenessS * 1e3;
        state.counters["jitter_sd_ms"] = p.sdLatenessS * 1e3;
        state.counters["late_max_ms"] = p.maxLatenessS * 1e3;
        state.counters["waits"] = double(p.waits);
        state.counters["frames"] = double(r.frames);
    }
}
BENCHMARK(BM_SimulatedRigRealTimeJitter)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

// Push and pop of 1024-frame chunks of two channels through the ring (no waiting): the cost
// per frame that the driver's callback and the reader pay.
void BM_SampleRingTwoChannels(benchmark::State& state) {
    daq::SampleRing ring(2, 65536);
    std::vector<double> a(1024, 1.0), b(1024, -1.0);
    signal::SampleChunk c;
    for (auto _ : state) {
        ring.push({a.data(), b.data()}, 1024);
        ring.pop(1024, c);
        benchmark::DoNotOptimize(c.channels.data());
    }
    state.SetItemsProcessed(state.iterations() * 1024);
}
BENCHMARK(BM_SampleRingTwoChannels);

}  // namespace
#endif
