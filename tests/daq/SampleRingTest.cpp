// The bounded buffer between the driver's callback and readChunk: values through wrap-around,
// dropping and counting on overflow (and showing the gap), blocking and waking.
#include "daq/SampleRing.h"

#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>

using namespace flutter;
using namespace flutter::daq;

namespace {
void pushRamp(SampleRing& r, double from, std::size_t n) {
    std::vector<double> a(n), b(n);
    for (std::size_t i = 0; i < n; ++i) {
        a[i] = from + double(i);
        b[i] = -(from + double(i));
    }
    r.push({a.data(), b.data()}, n);
}
}  // namespace

TEST(SampleRing, FramesComeOutInOrderAcrossTheWrap) {
    SampleRing r(2, 10);
    signal::SampleChunk c;
    double expect = 0;
    std::size_t frame = 0;
    for (int round = 0; round < 7; ++round) {  // 7 x 7 frames through a 10-frame ring
        pushRamp(r, expect, 7);
        std::size_t got = 0;
        while (got < 7) {
            ASSERT_TRUE(r.pop(4, c));
            EXPECT_EQ(c.firstFrame, frame + got);
            for (std::size_t i = 0; i < c.frames(); ++i) {
                EXPECT_EQ(c.channels[0][i], expect + double(got + i));
                EXPECT_EQ(c.channels[1][i], -(expect + double(got + i)));
            }
            got += c.frames();
        }
        expect += 7;
        frame += 7;
    }
    EXPECT_EQ(r.droppedFrames(), 0u);
    EXPECT_EQ(r.framesSeen(), 49u);
    EXPECT_EQ(r.maxFillFrames(), 7u);
}

TEST(SampleRing, OverflowDropsCountsAndShowsTheGap) {
    SampleRing r(2, 8);
    pushRamp(r, 0, 6);
    pushRamp(r, 6, 5);  // 2 kept (frames 6, 7), 3 dropped (8, 9, 10)
    EXPECT_EQ(r.droppedFrames(), 3u);
    signal::SampleChunk c;
    ASSERT_TRUE(r.pop(100, c));
    EXPECT_EQ(c.firstFrame, 0u);
    EXPECT_EQ(c.frames(), 8u);
    EXPECT_EQ(c.channels[0].back(), 7.0);
    pushRamp(r, 11, 4);  // frames 11..14 after the gap
    ASSERT_TRUE(r.pop(100, c));
    EXPECT_EQ(c.firstFrame, 11u);  // the jump from 8 to 11 is the 3 dropped frames
    EXPECT_EQ(c.frames(), 4u);
    EXPECT_EQ(c.channels[0][0], 11.0);
    EXPECT_EQ(r.framesSeen(), 15u);
}

TEST(SampleRing, ChunksNeverSpanAGap) {
    SampleRing r(2, 4);
    pushRamp(r, 0, 3);
    pushRamp(r, 3, 3);  // keeps 3, drops 4, 5
    signal::SampleChunk c;
    ASSERT_TRUE(r.pop(1, c));  // frame 0
    pushRamp(r, 6, 1);         // frame 6 after the gap; the ring holds 1, 2, 3 | 6
    ASSERT_TRUE(r.pop(10, c));
    EXPECT_EQ(c.firstFrame, 1u);
    EXPECT_EQ(c.frames(), 3u);
    ASSERT_TRUE(r.pop(10, c));
    EXPECT_EQ(c.firstFrame, 6u);
    EXPECT_EQ(c.frames(), 1u);
}

TEST(SampleRing, PopWaitsForThePushAndCancelWakesItAtOnce) {
    SampleRing r(2, 100);
    signal::SampleChunk c;
    std::thread producer([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        pushRamp(r, 5, 3);
    });
    ASSERT_TRUE(r.pop(10, c));
    EXPECT_EQ(c.frames(), 3u);
    EXPECT_EQ(c.channels[0][0], 5.0);
    producer.join();

    std::thread canceller([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        r.cancel();
    });
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_FALSE(r.pop(10, c));
    const double waited =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    canceller.join();
    EXPECT_TRUE(r.cancelled());
    EXPECT_LT(waited, 0.5);
    r.reset();
    EXPECT_FALSE(r.cancelled());
    EXPECT_EQ(r.framesSeen(), 0u);
}

TEST(SampleRing, EndAndFailureComeAfterTheBufferedFrames) {
    SampleRing r(2, 10);
    pushRamp(r, 0, 2);
    r.finish();
    signal::SampleChunk c;
    EXPECT_TRUE(r.pop(10, c));
    EXPECT_FALSE(r.pop(10, c));
    r.reset();
    pushRamp(r, 0, 2);
    r.fail(std::make_exception_ptr(std::runtime_error("device unplugged")));
    EXPECT_TRUE(r.pop(10, c));
    EXPECT_THROW(r.pop(10, c), std::runtime_error);
}
