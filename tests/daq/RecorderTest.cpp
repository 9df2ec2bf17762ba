// record() and LiveRecorder: what the CLI and the Live panel do with a source.
#include "daq/Recorder.h"
#include "core/common/Error.h"
#include "core/signal/Reduction.h"
#include "daq/RealTimeSource.h"
#include "daq/SigrokSource.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

using namespace flutter;
using namespace flutter::daq;

namespace {

signal::TimeHistory ramp(std::size_t n, double fs) {
    signal::TimeHistory h;
    h.sampleRateHz = fs;
    h.channels = {{"bending", "V", {}}, {"torsion", "V", {}}};
    for (std::size_t i = 0; i < n; ++i) {
        h.channels[0].samples.push_back(double(i));
        h.channels[1].samples.push_back(0.5 * double(i));
    }
    return h;
}

// A source that skips frames 100..149 (as after a full ring buffer).
class GappySource : public signal::SampleSource {
public:
    std::string description() const override { return "gappy"; }
    std::vector<signal::ChannelInfo> channels() const override { return {{"bending", "V"}}; }
    double sampleRateHz() const override { return 100; }
    void start() override { next_ = 0; }
    bool readChunk(std::size_t maxFrames, signal::SampleChunk& out) override {
        if (next_ == 100) next_ = 150;
        if (next_ >= 300) return false;
        const std::size_t stop = next_ < 100 ? 100 : 300;
        const std::size_t end = std::min(next_ + maxFrames, stop);
        out.firstFrame = next_;
        out.channels.assign(1, {});
        for (; next_ < end; ++next_) out.channels[0].push_back(double(next_));
        return true;
    }
    void cancel() override {}
    bool cancelled() const override { return false; }

private:
    std::size_t next_ = 0;
};

}  // namespace

TEST(Recorder, SinkSeesEveryChunkAndTheHistoryHoldsThem) {
    RealTimeSource src(ramp(500, 10000.0), "ramp");
    std::size_t sunk = 0;
    double last = -1;
    bool ordered = true;
    const Recording r = record(src, {0, 64, [&](const signal::SampleChunk& c) {
                                         sunk += c.frames();
                                         ordered = ordered && c.channels[0].front() == last + 1;
                                         last = c.channels[0].back();
                                     }});
    EXPECT_EQ(sunk, 500u);
    EXPECT_TRUE(ordered);
    EXPECT_EQ(r.frames, 500u);
    EXPECT_EQ(r.history.channels[1].samples[499], 249.5);
    EXPECT_FALSE(r.interrupted);
    const Recording capped = record(src, {123, 50, nullptr});
    EXPECT_EQ(capped.frames, 123u);
}

TEST(Recorder, GapsAreCountedAndNoted) {
    GappySource src;
    const Recording r = record(src, {0, 40, nullptr});
    EXPECT_EQ(r.frames, 250u);
    EXPECT_EQ(r.gaps, 1u);
    EXPECT_EQ(r.missingFrames, 50u);
    bool noted = false;
    for (const auto& n : r.history.notes)
        noted = noted || n == "gap: 50 frames missing after recorded frame 100";
    EXPECT_TRUE(noted);
}

TEST(Recorder, SinkErrorsStopTheRecording) {
    RealTimeSource src(ramp(500, 10000.0), "ramp");
    int calls = 0;
    EXPECT_THROW(record(src, {0, 100,
                              [&](const signal::SampleChunk&) {
                                  if (++calls == 2) throw std::runtime_error("disk full");
                              }}),
                 std::runtime_error);
    EXPECT_EQ(calls, 2);
}

// The Live panel's loop on the demo device: the scope window fills while the acquisition runs
// on its own thread; Stop keeps the data, marked interrupted.
TEST(LiveRecorder, ScopeWindowWhileRecordingTheDemoThenStop) {
    SigrokSourceOptions o;
    o.channels = {{"bending", "A1"}, {"torsion", "A2"}};
    o.sampleRateHz = 5000;
    LiveRecorder live(std::make_unique<SigrokSource>(o), {}, 0.1);  // a 0.1 s scope
    live.start();
    EXPECT_TRUE(live.running());
    ScopeWindow w;
    for (int i = 0; i < 100 && w.frames < 1000; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(30));  // a 30 Hz repaint
        w = live.window();
    }
    ASSERT_GE(w.frames, 1000u);
    // The live readout: the newest 0.08 s reduce to A1's sine, 5 kHz / 20 = 250 Hz, 10 V.
    signal::ReductionOptions ro;
    ro.amplitudeThreshold = 0.01;
    const signal::TimeHistory recent = live.recent(0.08);
    EXPECT_EQ(recent.frames(), 400u);
    EXPECT_TRUE(recent.simulated);
    const auto red = signal::reduceTimeHistory(recent, ro);
    EXPECT_NEAR(red.frequencyHz, 250.0, 1e-6 * 250);
    EXPECT_NEAR(red.channels[0].amplitude, 10.0, 1e-5);
    EXPECT_EQ(w.samples.size(), 2u);
    EXPECT_EQ(w.samples[0].size(), 500u);  // 0.1 s at 5 kHz: the newest 500 frames
    EXPECT_EQ(w.firstFrame, w.frames - 500);
    EXPECT_EQ(w.missingFrames, 0u);
    live.stop();
    const Recording r = live.result();
    EXPECT_TRUE(r.interrupted);
    EXPECT_GE(r.frames, w.frames);
    EXPECT_TRUE(r.history.simulated);  // the demo device
    EXPECT_FALSE(live.running());
    // The window's newest samples are the recording's samples at those frames.
    for (std::size_t i = 0; i < 500; ++i)
        ASSERT_EQ(w.samples[1][i], r.history.channels[1].samples[w.firstFrame + i]) << i;
}

// Stop right after start: the stop must not be lost to the source's start() (which clears an
// earlier cancel), or the recording would run to its end (here 5 s; without a duration, for
// ever).
TEST(LiveRecorder, StopImmediatelyAfterStartEndsTheRecording) {
    for (int i = 0; i < 10; ++i) {
        auto src = std::make_unique<RealTimeSource>(ramp(500, 100.0), "ramp");  // 5 s
        LiveRecorder live(std::move(src), {}, 1.0);
        live.start();
        live.stop();
        const Recording r = live.result();
        ASSERT_TRUE(r.interrupted) << i;
        EXPECT_LT(r.wallSeconds, 1.0);
    }
}
