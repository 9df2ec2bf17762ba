// Recording libsigrok's demo device (the real library and a real device of it; no hardware):
// the recorded signals against the demo driver's documented patterns (DemoDevice.h), the
// sample count against rate x duration, the channel mapping, cancellation and the errors.
#include "daq/SigrokSource.h"
#include "DemoDevice.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/signal/Reduction.h"
#include "core/signal/SineFit.h"
#include "daq/Recorder.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

using namespace flutter;
using namespace flutter::daq;
namespace demo = flutter::test::demo;

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

signal::RunReduction reduce(const signal::TimeHistory& h) {
    signal::ReductionOptions o;
    o.amplitudeThreshold = 0.01;  // [V]; the demo's sines are volts in amplitude
    return signal::reduceTimeHistory(h, o);
}

SigrokSourceOptions demoOptions(std::vector<ChannelMapping> map, double rate, double duration) {
    SigrokSourceOptions o;
    o.device = "demo";
    o.channels = std::move(map);
    o.sampleRateHz = rate;
    o.durationS = duration;
    return o;
}

}  // namespace

// A1's default pattern: 10 V sine, 20 samples per period, phase 0 at the first sample.
TEST(SigrokSource, DemoSineHasThePatternsFrequencyAmplitudeAndPhase) {
    const double rate = 4000;
    SigrokSource src(demoOptions({{"bending", "A1"}}, rate, 0.5));  // 2000 samples: 2 buffers
    EXPECT_TRUE(src.simulated());  // a pattern generator is never data
    EXPECT_EQ(src.sampleRateHz(), rate);
    const signal::TimeHistory h = signal::recordFromSource(src);
    ASSERT_EQ(h.frames(), 2000u);
    EXPECT_EQ(h.channels[0].unit, "V");
    const auto r = reduce(h);
    const double f = rate / demo::kSamplesPerPeriod;  // 200 Hz
    EXPECT_NEAR(r.frequencyHz, f, 1e-6 * f);
    const auto& c = r.channels[0];
    EXPECT_NEAR(c.amplitude, demo::kDefaultAmplitudeV, demo::kFloatResolutionV * 10);
    EXPECT_NEAR(c.mean, 0.0, demo::kFloatResolutionV);
    EXPECT_NEAR(signal::wrapPhase(c.phaseRad), 0.0, 1e-6);
    EXPECT_LT(c.residualRms, demo::kFloatResolutionV);
    EXPECT_EQ(src.droppedFrames(), 0u);
}

// A configured sine (pattern, amplitude, offset of the A1 channel group); one pattern buffer
// of samples (DemoDevice.h: the driver's in-place scaling spoils later buffers).
TEST(SigrokSource, ConfiguredDemoSineHasTheConfiguredAmplitudeAndOffset) {
    const double rate = 2000;
    SigrokSourceOptions o = demoOptions({{"bending", "A1"}}, rate, demo::kMaxPacketSamples / rate);
    o.channelSettings["A1"].settings = {
        {"pattern", "sine"}, {"amplitude", "2.5"}, {"offset", "0.3"}};
    SigrokSource src(o);
    const signal::TimeHistory h = signal::recordFromSource(src);
    ASSERT_EQ(h.frames(), demo::kMaxPacketSamples);
    const auto r = reduce(h);
    EXPECT_NEAR(r.frequencyHz, rate / demo::kSamplesPerPeriod, 1e-6 * rate);
    EXPECT_NEAR(r.channels[0].amplitude, 2.5, demo::kFloatResolutionV * 10);
    EXPECT_NEAR(r.channels[0].mean, 0.3, demo::kFloatResolutionV);
}

TEST(SigrokSource, SampleCountIsRateTimesDurationAndTheDeviceRunsAtThatRate) {
    const double rate = 10000, duration = 0.6;
    SigrokSource src(demoOptions({{"bending", "A1"}, {"torsion", "A2"}}, rate, duration));
    const auto t0 = Clock::now();
    signal::TimeHistory h = signal::recordFromSource(src, 0, 4096);
    const double elapsed = secondsSince(t0);
    const auto s = src.stats();
    EXPECT_LE(s.maxPacketFrames, demo::kMaxPacketSamples);
    EXPECT_NEAR(double(h.frames()), rate * duration, double(s.maxPacketFrames));
    EXPECT_EQ(s.droppedFrames, 0u);
    // The demo generates in real time: rate x duration frames take about `duration` of wall
    // time (its 100 ms timer early); at another rate they would come much earlier or later.
    EXPECT_GT(elapsed, duration - demo::kTimerPeriodS - 0.02) << elapsed;
    EXPECT_LT(elapsed, duration + 1.0) << elapsed;
}

TEST(SigrokSource, ChannelsFollowTheMapNotTheDeviceOrder) {
    const double rate = 1000;
    SigrokSourceOptions o = demoOptions({{"bending", "A2"}, {"torsion", "A0"}}, rate, 0.2);
    o.channelSettings["A2"].settings = {{"pattern", "sine"}};  // A0 stays the square wave
    SigrokSource src(o);
    EXPECT_NE(src.description().find("(Demo device) bending=A2, torsion=A0 at 1 kHz"),
              std::string::npos)
        << src.description();
    for (const auto& c : src.device().channels)  // exactly the mapped ones are enabled
        EXPECT_EQ(c.enabled, c.name == "A2" || c.name == "A0") << c.name;
    const auto ch = src.channels();
    ASSERT_EQ(ch.size(), 2u);
    EXPECT_EQ(ch[0].name, "bending");
    EXPECT_EQ(ch[1].name, "torsion");
    const signal::TimeHistory h = signal::recordFromSource(src);
    ASSERT_EQ(h.frames(), 200u);
    // bending = A2: the sine.
    const auto fit = signal::fitSine(h.channels[0].samples, rate, rate / 20);
    EXPECT_NEAR(fit.amplitude, demo::kDefaultAmplitudeV, 1e-5);
    EXPECT_NEAR(fit.frequencyHz, rate / demo::kSamplesPerPeriod, 1e-6 * rate);
    // torsion = A0: the square wave, -10 V for 5 samples then +10 V for 5 (protocol.c).
    const auto& sq = h.channels[1].samples;
    for (std::size_t i = 0; i < sq.size(); ++i)
        ASSERT_EQ(sq[i], (i / 5) % 2 == 0 ? -demo::kDefaultAmplitudeV : demo::kDefaultAmplitudeV)
            << i;
}

TEST(SigrokSource, ChannelThatDoesNotExistIsRefusedWithTheDevicesChannels) {
    try {
        SigrokSource src(demoOptions({{"bending", "A9"}}, 1000, 0.1));
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "channel");
        EXPECT_EQ(e.value(), "A9");
        EXPECT_NE(e.rule().find("A0, A1, A2, A3, A4"), std::string::npos) << e.what();
    }
    try {
        SigrokSource src(demoOptions({{"bending", "D3"}}, 1000, 0.1));
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(e.rule().find("logic channel"), std::string::npos) << e.what();
    }
    EXPECT_THROW(SigrokSource(demoOptions({{"bending", "A0"}, {"torsion", "A0"}}, 1000, 0.1)),
                 InputError);
    EXPECT_THROW(SigrokSource(demoOptions({}, 1000, 0.1)), InputError);
}

TEST(SigrokSource, RateTheDriverRefusesCarriesItsRange) {
    try {
        SigrokSource src(demoOptions({{"bending", "A0"}}, 2e9, 0.1));
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "sample rate [Hz]");
        EXPECT_EQ(e.value(), "2000000000");
        EXPECT_NE(e.rule().find("1 Hz to 1 GHz"), std::string::npos) << e.what();
    }
    EXPECT_THROW(SigrokSource(demoOptions({{"bending", "A0"}}, 1000.5, 0.1)), InputError);
    EXPECT_THROW(SigrokSource(demoOptions({{"bending", "A0"}}, -10, 0.1)), InputError);
}

TEST(SigrokSource, SettingsTheDriverLacksOrRefusesAreInputErrors) {
    SigrokSourceOptions o = demoOptions({{"bending", "A1"}}, 1000, 0.1);
    o.channelSettings["A1"].voltsPerDiv = 0.5;  // the demo device has no vertical range
    try {
        SigrokSource src(o);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(e.field().find("vertical range"), std::string::npos) << e.what();
        EXPECT_NE(e.rule().find("no such setting"), std::string::npos) << e.what();
    }
    o.channelSettings["A1"] = {};
    o.channelSettings["A1"].coupling = "AC";
    EXPECT_THROW(SigrokSource{o}, InputError);
    o.channelSettings["A1"] = {};
    o.channelSettings["A1"].settings = {{"pattern", "zigzag"}};
    try {
        SigrokSource src(o);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(e.rule().find("square, sine, triangle, sawtooth"), std::string::npos) << e.what();
    }
    o.channelSettings.clear();
    o.deviceSettings = {{"samplerate", "1000"}};
    EXPECT_THROW(SigrokSource{o}, InputError);  // through sampleRateHz only
}

TEST(SigrokSource, CancelFromAnotherThreadIsPromptAndKeepsTheData) {
    SigrokSource src(demoOptions({{"bending", "A1"}}, 2000, 0));  // until stopped
    std::thread stopper([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(350));
        src.cancel();
    });
    const Recording r = record(src);
    stopper.join();
    EXPECT_TRUE(r.interrupted);
    EXPECT_TRUE(src.cancelled());
    // At 2 kHz, ~0.35 s of data (the demo's 100 ms timer: 0.2 to 0.4 s of it).
    EXPECT_GT(r.frames, 300u);
    EXPECT_EQ(r.history.frames(), r.frames);
    // Prompt: recording ended well within one timer period of the cancel.
    EXPECT_LT(r.wallSeconds, 0.35 + 0.25) << r.wallSeconds;
    EXPECT_EQ(r.gaps, 0u);
    // recordFromSource's contract: a cancelled stream throws Cancelled.
    std::thread again([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(150));
        src.cancel();
    });
    EXPECT_THROW(signal::recordFromSource(src), Cancelled);
    again.join();
}

TEST(SigrokSource, RestartsForASecondRecording) {
    SigrokSource src(demoOptions({{"bending", "A1"}}, 5000, 0.2));
    const auto a = signal::recordFromSource(src);
    const auto b = signal::recordFromSource(src);
    ASSERT_EQ(a.frames(), 1000u);
    EXPECT_EQ(b.frames(), 1000u);
    EXPECT_EQ(src.droppedFrames(), 0u);
}

// The acquisition target of the lab: two bridges at 20 kHz each, no sample lost (the 60 s
// figure is the benchmark's, docs/acquisition.md).
TEST(SigrokSource, TwoChannelsAt20kHzLoseNoSample) {
    SigrokSource src(demoOptions({{"bending", "A1"}, {"torsion", "A2"}}, 20000, 1.0));
    const Recording r = record(src);
    EXPECT_EQ(r.frames, 20000u);
    EXPECT_EQ(r.gaps, 0u);
    EXPECT_EQ(src.stats().droppedFrames, 0u);
    // A1 and A2 are sampled together: the sine and the triangle (DemoDevice.h) cross zero
    // rising at the same samples, every 20.
    const auto& s = r.history.channels[0].samples;
    const auto& t = r.history.channels[1].samples;
    for (std::size_t i = 0; i < s.size(); i += demo::kSamplesPerPeriod) {
        ASSERT_NEAR(s[i], 0.0, demo::kFloatResolutionV) << i;
        ASSERT_NEAR(t[i], 0.0, demo::kFloatResolutionV) << i;
    }
}

// A scope records one acquisition (a frame) at a time; the demo driver makes frames of 1000
// samples when asked (protocol.c, SAMPLES_PER_FRAME).
TEST(SigrokSource, DeviceFrameLimitEndsTheStreamAfterOneFrame) {
    SigrokSourceOptions o = demoOptions({{"bending", "A1"}}, 5000, 0);
    o.deviceSettings = {{"limit_frames", "1"}};
    SigrokSource src(o);
    const signal::TimeHistory h = signal::recordFromSource(src);
    EXPECT_EQ(h.frames(), 1000u);
    EXPECT_EQ(src.stats().deviceFrames, 1u);
}

// A device that stops before the duration is a failure (with the frames it did deliver).
TEST(SigrokSource, StreamEndingShortOfTheDurationIsAnError) {
    SigrokSourceOptions o = demoOptions({{"bending", "A1"}}, 5000, 0.5);  // 2500 frames
    o.deviceSettings = {{"limit_frames", "1"}};                           // ends at 1000
    SigrokSource src(o);
    src.start();
    signal::SampleChunk c;
    std::size_t n = 0;
    try {
        while (src.readChunk(4096, c)) n += c.frames();
        FAIL() << "no error after " << n << " frames";
    } catch (const SigrokError& e) {
        EXPECT_NE(e.driverWords().find("after 1000 of 2500 frames"), std::string::npos) << e.what();
    }
    EXPECT_EQ(n, 1000u);
}
