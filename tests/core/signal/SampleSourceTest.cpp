#include "SignalTestSupport.h"
#include "core/common/Error.h"
#include "core/signal/Reduction.h"
#include "core/signal/ReplaySource.h"

#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::signal;

namespace {

TimeHistory record(std::size_t n, double fs) { return test::twoChannelRecord(n, fs); }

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
            out.channels[0].push_back(0.3 + 0.7 * std::sin(2 * units::kPi * 4.0 * n_ / 250.0));
        return out.frames() > 0;
    }
    void cancel() override { c_ = true; }
    bool cancelled() const override { return c_; }

private:
    std::size_t n_ = 0;
    bool c_ = false;
};

}  // namespace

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
