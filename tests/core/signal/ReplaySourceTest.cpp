// Replay of recorded time histories as a SampleSource: sample counts, chunking and pacing.
#include "core/signal/ReplaySource.h"

#include "SignalTestSupport.h"
#include "core/common/Error.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <thread>

using namespace flutter;
using namespace flutter::signal;

namespace {

TimeHistory record(std::size_t n, double fs, bool simulated = false) {
    return test::twoChannelRecord(n, fs, simulated);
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

std::string writeCsv(const TimeHistory& h, const std::string& name) {
    const std::string path = ::testing::TempDir() + "/" + name;
    std::ofstream f(path);
    f << formatTimeHistoryCsv(h);
    return path;
}

}  // namespace

TEST(ReplaySource, MemoryReplayReproducesTheRecordInChunks) {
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

TEST(ReplaySource, FileReplayStreamsTheFileAndRestarts) {
    TimeHistory h = record(2000, 500.0);
    const std::string path = writeCsv(h, "flutterlab_replay.csv");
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
TEST(ReplaySource, RealTimePacingReleasesChunksAtTheirAcquisitionTime) {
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
TEST(ReplaySource, WallClockReplayAndCancelFromAnotherThread) {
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

// N frames read m at a time come as ⌈N/m⌉ chunks, all of m frames but the last (N mod m), each
// starting where the previous ended, with the record's samples in order; the same from a file.
TEST(ReplaySource, ChunkCountsAndSizesFollowTheFrameCount) {
    const std::size_t N = 1001, m = 64;
    const TimeHistory h = record(N, 250.0);
    const std::string path = writeCsv(h, "flutterlab_replay_chunks.csv");
    MemoryReplaySource memory(h);
    FileReplaySource file(path);
    for (ReplaySource* src :
         {static_cast<ReplaySource*>(&memory), static_cast<ReplaySource*>(&file)}) {
        src->start();
        SampleChunk c;
        std::size_t chunks = 0, frames = 0;
        while (src->readChunk(m, c)) {
            ++chunks;
            EXPECT_EQ(c.firstFrame, frames);
            ASSERT_EQ(c.channels.size(), 2u);
            EXPECT_EQ(c.channels[0].size(), c.channels[1].size());
            EXPECT_EQ(c.frames(), chunks < (N + m - 1) / m ? m : N % m) << chunks;
            for (std::size_t i = 0; i < c.frames(); ++i)
                EXPECT_EQ(c.channels[1][i], h.channels[1].samples[frames + i]);
            frames += c.frames();
        }
        EXPECT_EQ(chunks, (N + m - 1) / m) << src->description();
        EXPECT_EQ(frames, N);
        EXPECT_EQ(c.frames(), 0u);           // the end of the stream: an empty chunk
        EXPECT_FALSE(src->readChunk(m, c));  // and it stays at the end
    }
    std::remove(path.c_str());
}

// Each start() restarts the clock too: on a second pass the deadlines are measured from the
// second start, so a replay paced in real time always takes the record's duration N/fs.
TEST(ReplaySource, RestartMeasuresDeadlinesFromTheNewStart) {
    auto clock = std::make_shared<FakeClock>();
    const double fs = 50.0;
    MemoryReplaySource src(record(120, fs), ReplayPacing::RealTime, clock);
    recordFromSource(src, 0, 50);
    ASSERT_EQ(clock->waits.size(), 3u);  // 50, 100, 120 frames
    EXPECT_NEAR(clock->t, 100.0 + 120 / fs, 1e-12);
    clock->t += 7.25;  // an idle pause between the passes
    const double secondStart = clock->t;
    clock->waits.clear();
    recordFromSource(src, 0, 50);
    ASSERT_EQ(clock->waits.size(), 3u);
    EXPECT_NEAR(clock->waits[0], secondStart + 50 / fs, 1e-12);
    EXPECT_NEAR(clock->waits[2], secondStart + 120 / fs, 1e-12);
    EXPECT_NE(src.description().find("real time"), std::string::npos);
}

// A cancel before start() is cleared by it; a zero-frame read and an invalid record are
// refused with the field named.
TEST(ReplaySource, StartClearsAnEarlierCancelAndBadRequestsAreRefused) {
    MemoryReplaySource src(record(100, 200.0));
    src.cancel();
    EXPECT_TRUE(src.cancelled());
    src.start();
    EXPECT_FALSE(src.cancelled());
    SampleChunk c;
    EXPECT_TRUE(src.readChunk(10, c));
    try {
        src.readChunk(0, c);
        ADD_FAILURE() << "accepted a zero-frame read";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "chunk frames");
        EXPECT_EQ(e.value(), "0");
    }
    TimeHistory bad = record(100, 200.0);
    bad.channels[1].samples.resize(99);
    try {
        MemoryReplaySource refused(bad);
        ADD_FAILURE() << "accepted channels of unequal length";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "channel torsion length");
    }
    EXPECT_THROW(FileReplaySource(::testing::TempDir() + "/no such replay.csv"), InputError);
}
