// The decoding of SR_DF_ANALOG packets to doubles, against libsigrok's own sr_analog_to_float
// (a second implementation) where that one is right, and against values worked out by hand
// where it cannot go (doubles, 64-bit integers) or is wrong (scaled big-endian floats).
#include "daq/detail/AnalogDecode.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

using namespace flutter::daq::detail;

namespace {

struct Packet {
    sr_channel ch[2]{};
    sr_analog_encoding enc{};
    sr_analog_meaning meaning{};
    sr_analog_spec spec{};
    sr_datafeed_analog analog{};
    std::vector<unsigned char> bytes;

    Packet(int channels, unsigned unitsize, bool isFloat, bool isSigned, bool bigEndian) {
        enc.unitsize = unitsize;
        enc.is_float = isFloat;
        enc.is_signed = isSigned;
        enc.is_bigendian = bigEndian;
        enc.scale = {1, 1};
        enc.offset = {0, 1};
        meaning.unit = SR_UNIT_VOLT;
        for (int c = 0; c < channels; ++c)
            meaning.channels = g_slist_append(meaning.channels, &ch[c]);
        analog.encoding = &enc;
        analog.meaning = &meaning;
        analog.spec = &spec;
    }
    ~Packet() { g_slist_free(meaning.channels); }
    template <class T> void set(const std::vector<T>& values, bool swap, unsigned frames) {
        bytes.resize(values.size() * sizeof(T));
        for (std::size_t i = 0; i < values.size(); ++i) {
            unsigned char b[sizeof(T)];
            std::memcpy(b, &values[i], sizeof(T));
            for (std::size_t k = 0; k < sizeof(T); ++k)
                bytes[i * sizeof(T) + k] = swap ? b[sizeof(T) - 1 - k] : b[k];
        }
        analog.data = bytes.data();
        analog.num_samples = frames;
    }
    std::vector<float> libsigrok() const {
        std::vector<float> f(analog.num_samples * g_slist_length(meaning.channels));
        EXPECT_EQ(sr_analog_to_float(&analog, f.data()), SR_OK);
        return f;
    }
};

}  // namespace

TEST(AnalogDecode, ScaledSignedShortsMatchLibsigrok) {
    // A 16-bit ADC: volts = code * 10/32768 - 0.25 (scale and offset as rationals).
    for (bool be : {false, true}) {
        Packet p(1, 2, false, true, be);
        p.enc.scale = {10, 32768};
        p.enc.offset = {-1, 4};
        p.set<int16_t>({-32768, -1, 0, 1, 12345, 32767}, be, 6);
        std::vector<double> out;
        decodeAnalog(p.analog, out);
        const auto ref = p.libsigrok();
        ASSERT_EQ(out.size(), 6u);
        for (std::size_t i = 0; i < out.size(); ++i) EXPECT_NEAR(out[i], ref[i], 1e-6) << i;
        EXPECT_DOUBLE_EQ(out[0], -10.25);  // -32768 * 10 / 32768 - 1/4, exactly
        EXPECT_DOUBLE_EQ(out[4], 12345 * 10.0 / 32768 - 0.25);
    }
}

TEST(AnalogDecode, UnsignedBytesAndSignedWordsMatchLibsigrok) {
    Packet u8(1, 1, false, false, false);
    u8.enc.scale = {1, 50};
    u8.set<uint8_t>({0, 1, 128, 255}, false, 4);
    std::vector<double> out;
    decodeAnalog(u8.analog, out);
    auto ref = u8.libsigrok();
    for (std::size_t i = 0; i < out.size(); ++i) EXPECT_NEAR(out[i], ref[i], 1e-6) << i;
    EXPECT_DOUBLE_EQ(out[3], 255.0 / 50);

    Packet s32(1, 4, false, true, true);
    s32.set<int32_t>({-2000000000, 7, 2000000000}, true, 3);
    decodeAnalog(s32.analog, out);
    ref = s32.libsigrok();
    for (std::size_t i = 0; i < out.size(); ++i) EXPECT_NEAR(out[i], ref[i], 1e-6 * 2e9) << i;
    EXPECT_DOUBLE_EQ(out[0], -2e9);  // exact in double (float would round it)
}

TEST(AnalogDecode, NativeFloatsMatchLibsigrokAndDoublesKeepTheirDigits) {
    Packet f(1, 4, true, true, false);
    f.set<float>({0.1f, -2.5f, 9.5106f}, false, 3);
    std::vector<double> out;
    decodeAnalog(f.analog, out);
    const auto ref = f.libsigrok();
    for (std::size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i], double(ref[i])) << i;

    // 8-byte big-endian doubles with scale 1/1000 (mV to V): beyond sr_analog_to_float.
    Packet d(1, 8, true, true, true);
    d.enc.scale = {1, 1000};
    d.set<double>({1234.5678901234, -0.001}, true, 2);
    decodeAnalog(d.analog, out);
    EXPECT_DOUBLE_EQ(out[0], 1.2345678901234);
    EXPECT_DOUBLE_EQ(out[1], -1e-6);
}

TEST(AnalogDecode, MultiChannelPacketsAreInterleavedFrameByFrame) {
    Packet p(2, 2, false, true, false);
    p.set<int16_t>({1, -1, 2, -2, 3, -3}, false, 3);  // frames (1,-1), (2,-2), (3,-3)
    std::vector<double> out;
    decodeAnalog(p.analog, out);
    const auto ref = p.libsigrok();
    ASSERT_EQ(out.size(), 6u);
    for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(out[i], double(ref[i]));
    EXPECT_EQ(out[4], 3.0);
    EXPECT_EQ(out[5], -3.0);
}

TEST(AnalogDecode, UnreadableEncodingsAreRefused) {
    Packet p(1, 3, false, true, false);
    p.set<uint8_t>({1, 2, 3}, false, 1);
    std::vector<double> out;
    EXPECT_THROW(decodeAnalog(p.analog, out), std::exception);
    Packet h(1, 2, true, true, false);  // half floats
    h.set<uint16_t>({0}, false, 1);
    EXPECT_THROW(decodeAnalog(h.analog, out), std::exception);
}

TEST(AnalogDecode, UnitsAreWrittenAsFlutterLabWritesThem) {
    Packet p(1, 4, true, true, false);
    EXPECT_EQ(unitOf(p.analog), "V");
    p.meaning.unit = SR_UNIT_AMPERE;
    EXPECT_EQ(unitOf(p.analog), "A");
}
