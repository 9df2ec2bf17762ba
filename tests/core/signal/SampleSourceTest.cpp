#include "SignalTestSupport.h"
#include "core/common/Error.h"
#include "core/signal/Reduction.h"
#include "core/signal/ReplaySource.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <thread>

using namespace flutter;
using namespace flutter::signal;

namespace {

TimeHistory record(std::size_t n, double fs, bool simulated = false) {
    std::mt19937 rng(11);
    TimeHistory h;
    h.sampleRateHz = fs;
    h.simulated = simulated;
    h.channels = {{"bending", "V", test::synthSine(n, fs, 3.0, {1.0, 0.2, 0, 0, 0.01}, rng)},
                  {"torsion", "V", test::synthSine(n, fs, 3.0, {0.5, 1.2, 0, 0, 0.01}, rng)}};
    return h;
}

// Virtual time: waitUntil jumps to the deadline and logs it.
class FakeClock : public ReplayClock {
public:
    double t = 100.0;
    std::vector<double> waits;
    double now() override { return t; }
    bool waitUntil(double until, CancelToken& token) override {
        waits.push_back(until);
        t = std::max(t, until);
        return !token.cancelled();
    }
};

// A stand-in for a hardware driver: implements only the interface (here a generator).
class GeneratorSource : public SampleSource {
public:
    std::string description() const override { return "test generator"; }
    std::vector<ChannelInfo> channels() const override { return {{"bending", "V"}}; }
    double sampleRateHz() const override { return 250.0; }
    void start() override { n_ = 0; }
    bool readChunk(std::size_t maxFrames, SampleChunk& out) override {
        out.firstFrame = n_;
        out.channels.assign(1, {});
        for (std::size_t i = 0; i < maxFrames && n_ < 1000; ++i, ++n_)
            out.channels[0].push_back(0.3 + 0.7 * std::sin(2 * M_PI * 4.0 * n_ / 250.0));
        return out.frames() > 0;
    }
    void cancel() override { c_ = true; }
    bool cancelled() const override { return c_; }

private:
    std::size_t n_ = 0;
    bool c_ = false;
};

}  // namespace

TEST(SampleSource, MemoryReplayReproducesTheRecordInChunks) {
    TimeHistory h = record(1000, 200.0, true);
    MemoryReplaySource src(h);
    EXPECT_TRUE(src.simulated());
    src.start();
    SampleChunk c;
    std::size_t expectFirst = 0;
    while (src.readChunk(300, c)) {
        EXPECT_EQ(c.firstFrame, expectFirst);
        expectFirst += c.frames();
    }
    EXPECT_EQ(expectFirst, 1000u);
    TimeHistory g = recordFromSource(src, 0, 128);
    EXPECT_TRUE(g.simulated);
    EXPECT_EQ(g.sampleRateHz, 200.0);
    ASSERT_EQ(g.channels.size(), 2u);
    EXPECT_EQ(g.channels[1].samples, h.channels[1].samples);
    EXPECT_EQ(recordFromSource(src, 250).frames(), 250u);  // restart + frame limit
}

TEST(SampleSource, FileReplayStreamsTheFileAndRestarts) {
    TimeHistory h = record(2000, 500.0);
    const std::string path = ::testing::TempDir() + "/flutterlab_replay.csv";
    {
        std::ofstream f(path);
        f << formatTimeHistoryCsv(h);
    }
    FileReplaySource src(path);
    EXPECT_EQ(src.sampleRateHz(), 500.0);
    ASSERT_EQ(src.channels().size(), 2u);
    EXPECT_EQ(src.channels()[0].name, "bending");
    for (int pass = 0; pass < 2; ++pass) {
        TimeHistory g = recordFromSource(src, 0, 333);
        EXPECT_EQ(g.channels[0].samples, h.channels[0].samples) << pass;
        EXPECT_FALSE(g.simulated);
    }
    std::remove(path.c_str());
}

// Real-time pacing on a virtual clock: the chunk ending at frame k is released at
// start + k / fs, so the whole record takes its own duration.
TEST(SampleSource, RealTimePacingReleasesChunksAtTheirAcquisitionTime) {
    auto clock = std::make_shared<FakeClock>();
    MemoryReplaySource src(record(1000, 200.0), ReplayPacing::RealTime, clock);
    TimeHistory g = recordFromSource(src, 0, 300);
    EXPECT_EQ(g.frames(), 1000u);
    ASSERT_EQ(clock->waits.size(), 4u);
    const double ends[] = {300, 600, 900, 1000};
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(clock->waits[i], 100.0 + ends[i] / 200.0, 1e-12);
    EXPECT_NEAR(clock->t - 100.0, 5.0, 1e-12);
    // as fast as possible never waits
    auto fast = std::make_shared<FakeClock>();
    MemoryReplaySource quick(record(1000, 200.0), ReplayPacing::AsFastAsPossible, fast);
    recordFromSource(quick);
    EXPECT_TRUE(fast->waits.empty());
}

// On the wall clock: a short real-time replay delivers the data; a cancel from another thread
// ends a read that would otherwise block for a minute (the assertion is on the result, not on
// the time taken).
TEST(SampleSource, WallClockReplayAndCancelFromAnotherThread) {
    MemoryReplaySource shortRun(record(40, 2000.0), ReplayPacing::RealTime);
    EXPECT_EQ(recordFromSource(shortRun, 0, 16).frames(), 40u);

    MemoryReplaySource slow(record(200, 1.0), ReplayPacing::RealTime);  // 60 frames = 60 s
    slow.start();
    std::thread canceller([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        slow.cancel();
    });
    SampleChunk c;
    const bool got = slow.readChunk(60, c);
    canceller.join();
    EXPECT_FALSE(got);
    EXPECT_EQ(c.frames(), 0u);
    EXPECT_TRUE(slow.cancelled());
    EXPECT_FALSE(slow.readChunk(1, c));
    // the acquisition loop turns a cancel during a blocked read into Cancelled
    // (cancelled repeatedly: start() clears a cancel that came before it)
    std::atomic<bool> done{false};
    std::thread again([&] {
        while (!done) {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            slow.cancel();
        }
    });
    EXPECT_THROW(recordFromSource(slow, 0, 60), Cancelled);
    done = true;
    again.join();
}

TEST(SampleSource, ProgressCallbackCancelsTheAcquisition) {
    MemoryReplaySource src(record(1000, 200.0));
    int calls = 0;
    EXPECT_THROW(recordFromSource(src, 1000, 100,
                                  [&](double f, const std::string&) {
                                      EXPECT_NEAR(f, 0.1 * (calls + 1), 1e-12);
                                      return ++calls < 3;
                                  }),
                 Cancelled);
    EXPECT_EQ(calls, 3);
    EXPECT_TRUE(src.cancelled());
    SampleChunk c;
    MemoryReplaySource unstarted(record(10, 200.0));
    EXPECT_THROW(unstarted.readChunk(5, c), InputError);
}

// Any implementation of the interface plugs into acquisition and reduction unchanged.
TEST(SampleSource, AnotherImplementationPlugsIn) {
    GeneratorSource gen;
    TimeHistory h = recordFromSource(gen, 0, 64);
    EXPECT_EQ(h.frames(), 1000u);
    ReductionOptions o;
    o.amplitudeThreshold = 0.1;
    RunReduction r = reduceTimeHistory(h, o);
    EXPECT_NEAR(r.frequencyHz, 4.0, 4e-6);
    EXPECT_NEAR(r.channels[0].amplitude, 0.7, 1e-9);
    EXPECT_NEAR(r.channels[0].mean, 0.3, 1e-3);  // the record holds 16 whole cycles
}
