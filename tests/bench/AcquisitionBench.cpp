// Live acquisition (daq/, built only with libsigrok): sustained recording from libsigrok's
// demo device (into memory, and into the database chunk by chunk as `flutterlab acquire`
// writes it), the simulated rig's real-time pacing, the ring buffer's cost per frame, the
// database time of a long recording, and the Live panel's scope repaint per frame.
// The two real-time cases run for FLUTTERLAB_BENCH_DAQ_S seconds of wall time each (default
// 2; docs/acquisition.md has the 60 s and 10 s runs).
#ifdef FLUTTERLAB_BENCH_DAQ
#include "core/common/Units.h"
#include "core/laminate/Material.h"
#include "core/structure/Specimen.h"
#include "daq/RealTimeSource.h"
#include "daq/Recorder.h"
#include "daq/SampleRing.h"
#include "daq/SigrokSource.h"
#include "db/Acquisition.h"
#include "db/Database.h"
#include "db/MaterialRepository.h"
#include "db/SpecimenRepository.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <unistd.h>

#ifdef FLUTTERLAB_BENCH_UI
#include "ui/data/DatabaseSession.h"
#include "ui/live/LivePanel.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#endif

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

// A fresh database with the bundled specimens and a running run of W-0290 to record into.
struct BenchDb {
    std::string path = "/tmp/flutterlab_bench_acq_" + std::to_string(::getpid()) + ".flab";
    std::unique_ptr<db::Database> db;
    lab::WindTunnelRun run;
    BenchDb() {
        clean();
        db = std::make_unique<db::Database>(path);
        auto& c = db->connection();
        db::MaterialRepository mr(c);
        for (const auto& m : laminate::MaterialLibrary::bundled().plies) mr.insert(m);
        for (const auto& m : laminate::MaterialLibrary::bundled().isotropic) mr.insert(m);
        db::SpecimenRepository sr(c);
        for (const auto& sp : structure::bundledSpecimens()) sr.insert(sp);
        db::RecordedRunSpec spec;
        spec.specimen = "W-0290";
        run = db::beginRecordedRun(c, spec);
    }
    ~BenchDb() {
        db.reset();
        clean();
    }
    void clean() const {
        for (const char* e : {"", "-wal", "-shm"}) std::remove((path + e).c_str());
    }
};

const std::vector<signal::ChannelInfo> kBridges = {{"bending", "V"}, {"torsion", "V"}};

// The same 2 x 20 kHz from the demo device written into the database as it arrives (a chunk per
// channel every 0.5 s of data, one transaction each, as `flutterlab acquire` does); counters:
// frames stored, dropped (must be 0), the database time and its share of the wall time.
void BM_DemoIntoDatabase2x20kHz(benchmark::State& state) {
    const double seconds = benchSeconds();
    for (auto _ : state) {
        BenchDb b;
        daq::SigrokSourceOptions o;
        o.channels = {{"bending", "A1"}, {"torsion", "A2"}};
        o.sampleRateHz = 20000;
        o.durationS = seconds;
        daq::SigrokSource src(o);
        db::RecordingWriter w(b.db->connection(), b.run.id, kBridges, 20000, 10000);
        double dbSeconds = 0;
        daq::RecordOptions ro;
        ro.keepHistory = false;
        ro.onChunk = [&](const signal::SampleChunk& k) {
            const auto t0 = std::chrono::steady_clock::now();
            w.append(k);
            dbSeconds +=
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        };
        const daq::Recording r = daq::record(src, ro);
        w.flush();
        const auto st = src.stats();
        state.counters["frames_stored"] = double(w.frames());
        state.counters["dropped"] = double(st.droppedFrames + r.missingFrames);
        state.counters["ring_peak_fill"] = double(st.maxRingFillFrames) / st.ringCapacityFrames;
        state.counters["db_seconds"] = dbSeconds;
        state.counters["db_share"] = dbSeconds / r.wallSeconds;
        state.counters["seconds"] = r.wallSeconds;
    }
}
BENCHMARK(BM_DemoIntoDatabase2x20kHz)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

// 10 min at 2 kHz x 2 (1.2 M frames) written as a recording writes it, a chunk per channel every
// 0.5 s of data: the database time of the whole run (target <= 1 s). Samples synthesised in
// memory (the source's pace does not matter here). FLUTTERLAB_BENCH_DAQ_MIN sets the minutes.
void BM_Stored10MinAt2kHzx2(benchmark::State& state) {
    const char* v = std::getenv("FLUTTERLAB_BENCH_DAQ_MIN");
    const double minutes = v ? std::atof(v) : 10.0;
    const double rate = 2000;
    const auto total = static_cast<std::size_t>(minutes * 60 * rate);
    signal::SampleChunk k;
    k.channels.assign(2, std::vector<double>(1000));
    for (auto _ : state) {
        state.PauseTiming();
        BenchDb b;
        state.ResumeTiming();
        db::RecordingWriter w(b.db->connection(), b.run.id, kBridges, rate, 1000);
        double dbSeconds = 0, dbCpu = 0;
        for (std::size_t f = 0; f < total; f += 1000) {
            for (std::size_t i = 0; i < 1000; ++i) {
                const double t = double(f + i) / rate;
                k.channels[0][i] = 0.01 * std::sin(2 * units::kPi * 4.5 * t);
                k.channels[1][i] = 0.02 * std::cos(2 * units::kPi * 4.5 * t);
            }
            k.firstFrame = f;
            const auto t0 = std::chrono::steady_clock::now();
            const std::clock_t c0 = std::clock();
            w.append(k);
            dbSeconds +=
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            dbCpu += double(std::clock() - c0) / CLOCKS_PER_SEC;
        }
        w.flush();
        state.counters["db_seconds"] = dbSeconds;  // wall time inside the writer
        state.counters["db_cpu_seconds"] = dbCpu;
        state.counters["frames"] = double(w.frames());
        state.counters["chunks"] = double(w.chunks());
    }
}
BENCHMARK(BM_Stored10MinAt2kHzx2)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);

#ifdef FLUTTERLAB_BENCH_UI
// The Live panel's scope while it acquires 2 x 20 kHz from the demo device: the GUI thread's
// cost of one repaint (copy of the 5 s window, decimation to 2000 points a curve, both plots
// replotted) [ms per frame] at its 30 Hz; dropped must stay 0.
void BM_LiveScopeRepaint(benchmark::State& state) {
    const double seconds = benchSeconds();
    for (auto _ : state) {
        ui::LivePanel panel(nullptr);
        panel.resize(1280, 800);
        panel.show();
        panel.setSource("demo", "bending=A1,torsion=A2", 20000);
        panel.start();
        QElapsedTimer t;
        t.start();
        while (t.elapsed() < seconds * 1000)
            QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        state.counters["repaints"] = panel.repaints();
        state.counters["ms_per_repaint"] = panel.meanRepaintMs();
        state.counters["repaint_hz"] = panel.repaints() / (t.elapsed() / 1000.0);
        state.counters["dropped"] = double(panel.droppedFrames());
        panel.stop();
    }
}
BENCHMARK(BM_LiveScopeRepaint)->Iterations(1)->UseRealTime()->Unit(benchmark::kSecond);
#endif

}  // namespace
#endif
