// A recorded time history: its sampling arithmetic and its rules.
#include "core/signal/TimeHistory.h"

#include "core/common/Error.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::signal;

namespace {
TimeHistory twoChannels() {
    TimeHistory h;
    h.sampleRateHz = 400;
    h.startTimeS = 2.5;
    h.channels = {{"bending", "V", std::vector<double>(1000, 0.1)},
                  {"torsion", "V", std::vector<double>(1000, -0.2)}};
    return h;
}

template <class F>
void expectRefused(F f, const std::string& field, const std::string& value,
                   const std::string& rule) {
    try {
        f();
        ADD_FAILURE() << "accepted; expected " << field << " / " << rule;
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), field) << e.what();
        EXPECT_EQ(e.value(), value) << e.what();
        EXPECT_NE(e.rule().find(rule), std::string::npos) << e.what();
    }
}
}  // namespace

// Uniform sampling: N frames at fs last N/fs, sample i is at t0 + i/fs.
TEST(TimeHistory, FramesDurationAndSampleTimes) {
    const TimeHistory h = twoChannels();
    EXPECT_EQ(h.frames(), 1000u);
    EXPECT_DOUBLE_EQ(h.durationS(), 2.5);
    EXPECT_DOUBLE_EQ(h.timeOf(0), 2.5);
    EXPECT_DOUBLE_EQ(h.timeOf(399), 2.5 + 399.0 / 400.0);
    EXPECT_DOUBLE_EQ(h.timeOf(1000), h.startTimeS + h.durationS());  // one past the last
    EXPECT_EQ(h.channelIndex("torsion"), 1);
    EXPECT_EQ(h.channelIndex("lift"), -1);
    const TimeHistory empty;
    EXPECT_EQ(empty.frames(), 0u);
    EXPECT_EQ(empty.durationS(), 0.0);  // no rate: no duration rather than a division by zero
}

TEST(TimeHistory, RulesNameTheFieldTheValueAndTheRule) {
    EXPECT_NO_THROW(twoChannels().validate());
    TimeHistory h = twoChannels();
    h.sampleRateHz = 0;
    expectRefused([&] { h.validate(); }, "sample rate [Hz]", "0", "positive");
    h = twoChannels();
    h.startTimeS = INFINITY;
    expectRefused([&] { h.validate(); }, "start time [s]", "inf", "finite");
    h = twoChannels();
    h.channels.clear();
    expectRefused([&] { h.validate(); }, "time history channels", "none", "at least one");
    h = twoChannels();
    h.channels[1].name = "";
    expectRefused([&] { h.validate(); }, "channel name", "", "empty");
    h = twoChannels();
    h.channels[1].name = "bending";
    expectRefused([&] { h.validate(); }, "channel name", "bending", "unique");
    h = twoChannels();
    h.channels[1].samples.pop_back();
    expectRefused([&] { h.validate(); }, "channel torsion length", "999", "(1000)");
    h = twoChannels();
    h.channels[0].samples[17] = std::nan("");
    expectRefused([&] { h.validate(); }, "channel bending sample 17", "nan", "finite");
}
