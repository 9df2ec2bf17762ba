#include "core/io/TimeHistoryCsv.h"
#include "core/common/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

using namespace flutter;
using namespace flutter::signal;

namespace {
std::string expectInputError(const std::string& text, const TimeHistoryCsvOptions& o = {}) {
    try {
        parseTimeHistoryCsv(text, o);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no InputError for:\n" << text;
    return "";
}
}  // namespace

TEST(TimeHistoryCsv, HeadedFileWithSettings) {
    const std::string text = "# Run 12, W-0290, alpha_R = 5 deg\n"
                             "# sample_rate_hz: 1000\n"
                             "# units: time=ms, bending=V, torsion=mV/V\n"
                             "time,bending,torsion\r\n"
                             "10.0,0.5,-1\n"
                             "11.0,0.25,-2\n"
                             "\n"
                             "12.0,0.125,-3\n";
    TimeHistory h = parseTimeHistoryCsv(text);
    EXPECT_EQ(h.sampleRateHz, 1000.0);
    EXPECT_NEAR(h.startTimeS, 0.010, 1e-15);
    ASSERT_EQ(h.channels.size(), 2u);
    EXPECT_EQ(h.channels[0].name, "bending");
    EXPECT_EQ(h.channels[0].unit, "V");
    EXPECT_EQ(h.channels[1].unit, "mV/V");
    EXPECT_EQ(h.channels[1].samples, (std::vector<double>{-1, -2, -3}));
    ASSERT_EQ(h.notes.size(), 1u);
    EXPECT_EQ(h.notes[0], "Run 12, W-0290, alpha_R = 5 deg");
    EXPECT_FALSE(h.simulated);
}

// Bare two-column oscilloscope dump: no header row, rate from the time column (least squares
// over all rows, which beats the first step's rounding).
TEST(TimeHistoryCsv, BareTwoColumnFileInfersTheRate) {
    std::ostringstream os;
    for (int i = 0; i < 300; ++i)
        os << (0.5 + i / 3.0e3) << "," << i * 0.01 << "\n";  // 6 significant digits
    TimeHistory h = parseTimeHistoryCsv(os.str());
    ASSERT_EQ(h.channels.size(), 1u);
    EXPECT_EQ(h.channels[0].name, "signal");
    EXPECT_EQ(h.frames(), 300u);
    EXPECT_NEAR(h.sampleRateHz, 3000.0, 3000.0 * 1e-6);
    EXPECT_NEAR(h.startTimeS, 0.5, 1e-12);
    TimeHistoryCsvOptions o;
    o.bareChannelNames = {"torsion"};
    EXPECT_EQ(parseTimeHistoryCsv(os.str(), o).channels[0].name, "torsion");
}

TEST(TimeHistoryCsv, NoTimeColumnNeedsTheRate) {
    EXPECT_NE(expectInputError("bending,torsion\n1,2\n3,4\n").find("sample_rate_hz"),
              std::string::npos);
    TimeHistory h = parseTimeHistoryCsv("# sample_rate: 250\nbending,torsion\n1,2\n3,4\n");
    EXPECT_EQ(h.sampleRateHz, 250.0);
    EXPECT_EQ(h.frames(), 2u);
}

TEST(TimeHistoryCsv, ErrorsNameTheLine) {
    const std::string head = "# sample_rate_hz: 100\ntime,bending,torsion\n0,1,2\n0.01,1,2\n";
    std::string m = expectInputError(head + "0.02,1,x\n");
    EXPECT_NE(m.find("line 5 column torsion"), std::string::npos) << m;
    m = expectInputError(head + "0.02,1\n");
    EXPECT_NE(m.find("line 5"), std::string::npos) << m;
    EXPECT_NE(m.find("expected 3"), std::string::npos) << m;
    m = expectInputError(head + "0.04,1,2\n");  // a missing sample
    EXPECT_NE(m.find("line 5 time"), std::string::npos) << m;
    m = expectInputError("# units: time=min\ntime,b\n0,1\n1,2\n");
    EXPECT_NE(m.find("time unit"), std::string::npos) << m;
    m = expectInputError("# sample_rate_hz: -3\ntime,b\n0,1\n");
    EXPECT_NE(m.find("line 1"), std::string::npos) << m;
    expectInputError("time,b,b\n0,1,2\n1,2,3\n");
    expectInputError("# a comment only\n");
    expectInputError("time,b\n");
    expectInputError("0.0\n0.1\n");
}

TEST(TimeHistoryCsv, WriterRoundTripsAndKeepsTheSimulatedFlag) {
    TimeHistory h;
    h.sampleRateHz = 512;
    h.startTimeS = 1.25;
    h.simulated = true;
    h.notes = {"simulated rig, W-0290"};
    h.channels = {{"bending", "V", {}}, {"torsion", "strain", {}}};
    for (int i = 0; i < 1000; ++i) {
        h.channels[0].samples.push_back(std::sin(0.1 * i) / 3);
        h.channels[1].samples.push_back(1e-6 * i);
    }
    const std::string text = formatTimeHistoryCsv(h);
    TimeHistory g = parseTimeHistoryCsv(text);
    EXPECT_EQ(g.sampleRateHz, h.sampleRateHz);
    EXPECT_EQ(g.startTimeS, h.startTimeS);
    EXPECT_TRUE(g.simulated);
    EXPECT_EQ(g.notes, h.notes);
    ASSERT_EQ(g.channels.size(), 2u);
    for (int c = 0; c < 2; ++c) {
        EXPECT_EQ(g.channels[c].name, h.channels[c].name);
        EXPECT_EQ(g.channels[c].unit, h.channels[c].unit);
        EXPECT_EQ(g.channels[c].samples, h.channels[c].samples);
    }
    h.channels[0].name = "time";
    EXPECT_THROW(formatTimeHistoryCsv(h), InputError);
}

// Streaming: chunks of the requested size, progress rising to 1, cancellation honoured.
TEST(TimeHistoryCsv, StreamsInChunksWithProgressAndCancel) {
    TimeHistory h;
    h.sampleRateHz = 1000;
    h.channels = {{"bending", "V", std::vector<double>(5000, 0.5)}};
    const std::string path = ::testing::TempDir() + "/flutterlab_th_stream.csv";
    {
        std::ofstream f(path);
        f << formatTimeHistoryCsv(h);
    }
    TimeHistoryCsvOptions o;
    o.chunkFrames = 1000;
    std::vector<double> fractions;
    TimeHistory g = readTimeHistoryCsv(path, o, [&](double f, const std::string&) {
        fractions.push_back(f);
        return true;
    });
    EXPECT_EQ(g.frames(), 5000u);
    ASSERT_GE(fractions.size(), 5u);
    for (size_t i = 1; i < fractions.size(); ++i) EXPECT_GE(fractions[i], fractions[i - 1]);
    EXPECT_EQ(fractions.back(), 1.0);
    EXPECT_GT(fractions.front(), 0.0);
    EXPECT_LT(fractions.front(), 0.5);
    int calls = 0;
    EXPECT_THROW(
        readTimeHistoryCsv(path, o, [&](double, const std::string&) { return ++calls < 2; }),
        Cancelled);
    EXPECT_EQ(calls, 2);

    TimeHistoryCsvReader r(path, o);
    std::vector<std::vector<double>> out;
    EXPECT_EQ(r.readChunk(1234, out), 1234u);
    EXPECT_EQ(r.readChunk(10000, out), 5000u - 1234u);
    EXPECT_EQ(r.readChunk(10, out), 0u);
    EXPECT_EQ(out[0].size(), 5000u);
    std::remove(path.c_str());
    EXPECT_THROW(TimeHistoryCsvReader("/nonexistent/x.csv"), InputError);
}

namespace {
const char* const kHeaded = "# sample_rate_hz: 100\n"
                            "# units: time=s, bending=V, torsion=V\n"
                            "time,bending,torsion\n"
                            "0.00,0.5,-1\n"
                            "0.01,0.25,-2\n"
                            "0.02,0.125,-3\n";
std::string crlfWithBom(const std::string& lf) {
    std::string out = "\xEF\xBB\xBF";
    for (char ch : lf) {
        if (ch == '\n') out += '\r';
        out += ch;
    }
    return out;
}
}  // namespace

// A file saved on Windows (byte-order mark, CRLF) reads as the LF file: its settings line
// (the first, behind the mark) is still a setting, and every sample is the same.
TEST(TimeHistoryCsv, ByteOrderMarkAndCrlfReadAsTheLfFile) {
    const TimeHistory lf = parseTimeHistoryCsv(kHeaded);
    const TimeHistory win = parseTimeHistoryCsv(crlfWithBom(kHeaded));
    EXPECT_EQ(win.sampleRateHz, 100.0);
    ASSERT_EQ(win.channels.size(), 2u);
    EXPECT_EQ(win.channels[1].unit, "V");
    for (size_t c = 0; c < 2; ++c) EXPECT_EQ(win.channels[c].samples, lf.channels[c].samples);
    EXPECT_TRUE(win.notes.empty());
}

// Channel names given for a bare file (--channels) must not contradict a header row; the same
// names are accepted. A rate given in the options must be positive (0 = the file's own).
TEST(TimeHistoryCsv, OptionsThatContradictTheFileAreRefused) {
    TimeHistoryCsvOptions o;
    o.bareChannelNames = {"torsion", "bending"};
    EXPECT_EQ(expectInputError(kHeaded, o),
              "channel names = torsion,bending: contradict the header row of time history CSV "
              "line 3 (bending,torsion); channel names are for a bare file (no header row)");
    o.bareChannelNames = {"bending"};
    EXPECT_EQ(expectInputError(kHeaded, o),
              "channel names = bending: contradict the header row of time history CSV line 3 "
              "(bending,torsion); channel names are for a bare file (no header row)");
    o.bareChannelNames = {"bending", "torsion"};
    EXPECT_EQ(parseTimeHistoryCsv(kHeaded, o).channels.at(1).name, "torsion");
    for (double rate : {-5.0, -0.0 - 1e-300, std::nan("")}) {
        TimeHistoryCsvOptions r;
        r.sampleRateHz = rate;
        EXPECT_NE(expectInputError(kHeaded, r).find("sample rate [Hz] = "), std::string::npos);
    }
    TimeHistoryCsvOptions r;
    r.sampleRateHz = -5;
    EXPECT_EQ(expectInputError(kHeaded, r),
              "sample rate [Hz] = -5: must be positive (0: the file's)");
}

// The answer of every importer to a file with no data row (docs/database.md, "CSV files").
TEST(TimeHistoryCsv, EmptyAndHeaderOnlyFilesGetTheImportersOneAnswer) {
    const std::string rule = "holds no data rows: a file needs its header row and at least one "
                             "data row (nothing was imported)";
    for (const char* empty : {"", "\n\n", "# sample_rate_hz: 100\n", "\xEF\xBB\xBF"})
        EXPECT_EQ(expectInputError(empty), "time history CSV = empty file: " + rule);
    for (const char* headerOnly :
         {"# sample_rate_hz: 100\ntime,bending\n", "\xEF\xBB\xBFtime,bending\r\n\r\n"})
        EXPECT_EQ(expectInputError(headerOnly), "time history CSV = header only: " + rule);
}
