// The simulated rig as a real-time source: the release schedule on virtual time (exact), the
// data equal to the rig's own record, and the wall-clock timing jitter measured (and stated:
// docs/acquisition.md has the 10 s figure; FLUTTERLAB_DAQ_JITTER_S sets this test's length).
#include "daq/RealTimeSource.h"
#include "core/calibration/SimulatedRig.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/signal/Reduction.h"
#include "daq/Recorder.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <thread>

using namespace flutter;
using namespace flutter::daq;

namespace {

// Virtual time: waitUntil jumps to the deadline (plus a set lateness) and logs it.
class FakeClock : public signal::ReplayClock {
public:
    double t = 50.0, lateness = 0;
    std::vector<double> waits;
    double now() override { return t; }
    bool waitUntil(double until, signal::CancelToken& token) override {
        waits.push_back(until);
        t = std::max(t, until + lateness);
        return !token.cancelled();
    }
};

signal::TimeHistory ramp(std::size_t n, double fs) {
    signal::TimeHistory h;
    h.sampleRateHz = fs;
    h.simulated = true;
    h.channels = {{"bending", "V", {}}, {"torsion", "V", {}}};
    for (std::size_t i = 0; i < n; ++i) {
        h.channels[0].samples.push_back(double(i));
        h.channels[1].samples.push_back(-double(i));
    }
    return h;
}

calibration::SimulatedInstrument instrument() {
    return calibration::defaultInstrument(0.3, 0.001);  // 300 mm free length, 1 mm laminate
}

calibration::ResponseModel lco() {  // a 4.5 Hz oscillation of known content
    return calibration::sinusoidalResponse(0.004, units::degToRad(1.0), 0.006, units::degToRad(2.0),
                                           4.5, units::degToRad(30.0));
}

}  // namespace

TEST(RealTimeSource, ReleasesWholeBlocksWhenTheClockReachesThem) {
    auto clock = std::make_shared<FakeClock>();
    RealTimeSource src(ramp(95, 1000.0), "ramp", {0.01, clock});  // 10-frame blocks
    EXPECT_EQ(src.blockFrames(), 10u);
    EXPECT_TRUE(src.simulated());
    src.start();
    signal::SampleChunk c;
    ASSERT_TRUE(src.readChunk(100, c));  // nothing released at start: waits for block 1
    EXPECT_EQ(clock->waits.back(), 50.0 + 10 / 1000.0);
    EXPECT_EQ(c.firstFrame, 0u);
    EXPECT_EQ(c.frames(), 10u);
    EXPECT_EQ(c.channels[1][9], -9.0);
    // A reader that falls 35 ms behind gets the three blocks released meanwhile, no more.
    clock->t = 50.0 + 0.045;
    const std::size_t waitsBefore = clock->waits.size();
    ASSERT_TRUE(src.readChunk(100, c));
    EXPECT_EQ(clock->waits.size(), waitsBefore);  // did not wait
    EXPECT_EQ(c.firstFrame, 10u);
    EXPECT_EQ(c.frames(), 30u);
    // maxFrames caps a chunk; the rest stays released.
    ASSERT_TRUE(src.readChunk(4, c));
    EXPECT_EQ(c.frames(), 4u);
    ASSERT_TRUE(src.readChunk(100, c));
    EXPECT_EQ(c.firstFrame, 44u);
    EXPECT_EQ(c.frames(), 6u);
    // The last, partial block (frames 90..94) is released when its last frame is due.
    std::size_t n = 50;
    while (src.readChunk(100, c)) n += c.frames();
    EXPECT_EQ(n, 95u);
    EXPECT_EQ(clock->waits.back(), 50.0 + 95 / 1000.0);
    EXPECT_EQ(src.pacing().minLatenessS, 0.0);
}

TEST(RealTimeSource, LatenessOfTheWaitsIsMeasured) {
    auto clock = std::make_shared<FakeClock>();
    clock->lateness = 0.002;  // every wake 2 ms late
    RealTimeSource src(ramp(100, 1000.0), "ramp", {0.01, clock});
    const auto h = signal::recordFromSource(src, 0, 1000);
    EXPECT_EQ(h.frames(), 100u);
    const PacingStats p = src.pacing();
    EXPECT_EQ(p.waits, 10u);
    EXPECT_NEAR(p.meanLatenessS, 0.002, 1e-12);
    EXPECT_NEAR(p.sdLatenessS, 0.0, 1e-9);
    EXPECT_NEAR(p.maxLatenessS, 0.002, 1e-12);
}

TEST(RealTimeSource, CancelEndsAWaitingRead) {
    RealTimeSource src(ramp(10000, 100.0), "ramp");  // 100 s of data on the wall clock
    std::thread stopper([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        src.cancel();
    });
    const Recording r = record(src);
    stopper.join();
    EXPECT_TRUE(r.interrupted);
    EXPECT_LE(r.frames, 20u);  // ~0.1 s at 100 Hz
    EXPECT_LT(r.wallSeconds, 1.0);
}

TEST(SimulatedRigSource, DeliversTheRigsRecordSampleForSample) {
    calibration::RunRigOptions run;
    run.velocity = 20;
    run.durationS = 0.5;
    run.sampleRateHz = 2000;
    auto clock = std::make_shared<FakeClock>();
    SimulatedRigSource src(lco(), instrument(), run, {0.01, clock});
    EXPECT_TRUE(src.simulated());
    EXPECT_NE(src.description().find("SIMULATED"), std::string::npos);
    const signal::TimeHistory got = signal::recordFromSource(src, 0, 333);
    // The rig's own record, made directly: the pacing changes nothing in the data.
    const calibration::SimulatedRun direct = calibration::simulateRun(lco(), instrument(), run);
    ASSERT_EQ(got.channels.size(), 2u);
    EXPECT_EQ(got.channels[0].name, "bending");
    EXPECT_EQ(got.channels[0].samples, direct.history.channels[0].samples);
    EXPECT_EQ(got.channels[1].samples, direct.history.channels[1].samples);
    EXPECT_TRUE(got.simulated);
    EXPECT_EQ(src.simulatedRun().run.simulated, true);
}

// The wall clock: 2 s (or FLUTTERLAB_DAQ_JITTER_S) of the rig at 2 kHz in 10 ms blocks.
TEST(SimulatedRigSource, RealTimeJitterOnTheWallClock) {
    const char* env = std::getenv("FLUTTERLAB_DAQ_JITTER_S");
    const double seconds = env ? std::atof(env) : 2.0;
    calibration::RunRigOptions run;
    run.velocity = 20;
    run.durationS = seconds;
    run.sampleRateHz = 2000;
    SimulatedRigSource src(lco(), instrument(), run);
    const Recording r = record(src, {0, 8192, nullptr, true});
    const PacingStats p = src.pacing();
    std::cout << "[ jitter   ] " << seconds << " s at 2 kHz, " << src.blockFrames()
              << "-frame blocks: " << p.waits << " waits, lateness mean " << p.meanLatenessS * 1e3
              << " ms, sd " << p.sdLatenessS * 1e3 << " ms, max " << p.maxLatenessS * 1e3
              << " ms; wall " << r.wallSeconds << " s\n";
    EXPECT_EQ(r.frames, static_cast<std::uint64_t>(std::llround(seconds * 2000)));
    EXPECT_FALSE(r.interrupted);
    // Never early: no block is handed out before its last frame is due (the steady clock
    // is monotonic; lateness >= 0 to its resolution).
    EXPECT_GE(p.minLatenessS, -1e-6);
    // Real time: the record takes its own duration (the last block waits for its time).
    EXPECT_GT(r.wallSeconds, seconds - 1e-3);
    EXPECT_LT(r.wallSeconds, seconds + 0.5);  // generous: a loaded 2-core machine
    // The reader is quicker than the releases, so it mostly waits (a wake more than a block
    // late picks up two blocks at once and skips a wait).
    EXPECT_GE(double(p.waits), 0.5 * seconds / 0.01);
    EXPECT_LT(p.meanLatenessS, 0.05);
    // And the recording reduces to the rig's 4.5 Hz oscillation.
    signal::ReductionOptions o;
    o.amplitudeThreshold = 1e-3;
    const auto red = signal::reduceTimeHistory(r.history, o);
    EXPECT_NEAR(red.frequencyHz, 4.5, 4 * red.frequencySE + 1e-9);
}
