#pragma once
// What libsigrok's demo driver is documented to produce (libsigrok 0.5.2,
// src/hardware/demo/protocol.c and api.c), stated here once so that the tests compare the
// recordings against the driver's definition, never against what FlutterLab printed:
// - 8 logic channels D0-D7 and 5 analog channels A0-A4 by default (analog_channels=N at
//   scan time changes the count); each analog channel is its own channel group;
// - default patterns by channel: A0 square, A1 sine, A2 triangle, A3 sawtooth, A4 random;
// - every periodic pattern has ANALOG_SAMPLES_PER_PERIOD = 20 samples per period, so its
//   frequency is samplerate / 20, and starts at phase 0 on the first sample
//   (sine: amplitude * sin(2 pi n / 20) + offset);
// - default amplitude 10 (V), offset 0; values are float32; unit: volts (measured quantity
//   voltage, DC);
// - samples are generated in real time (g_get_monotonic_time) on a 100 ms timer; one packet
//   holds at most 1020 samples of one channel (the pattern buffer: 4096 bytes of float
//   rounded down to whole square-wave periods).
// - a defect of 0.5.2 (still in upstream's protocol.c): with an amplitude or offset other than
//   the defaults the driver scales its shared pattern buffer in place, so only the first
//   1020 samples of such a channel are right (later passes compound the scaling). Tests of a
//   configured amplitude therefore record exactly one pattern buffer.
#include <cstddef>

namespace flutter::test::demo {
inline constexpr int kSamplesPerPeriod = 20;
inline constexpr double kDefaultAmplitudeV = 10.0;
inline constexpr std::size_t kMaxPacketSamples = 1020;
inline constexpr double kTimerPeriodS = 0.1;
// float32 samples of values up to ~10 V: half an ulp is 2^-24 * 16 V ~ 1e-6 V at most.
inline constexpr double kFloatResolutionV = 1e-6;
}  // namespace flutter::test::demo
