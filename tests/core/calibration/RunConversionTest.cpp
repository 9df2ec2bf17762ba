// A reduced wind-tunnel run through a calibration into the run's fields, against the lines of
// the calibration inverted by hand.
#include "core/calibration/RunConversion.h"

#include "core/calibration/StaticCalibration.h"
#include "core/common/Error.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::calibration;

namespace {
// Exact lines: bending output = 0.3 + 40 w [V, m], torsion output = 0.1 − 2.5 θ [V, rad] (a
// torsion bridge wired so that nose-up reads negative).
constexpr double kAb = 0.3, kBb = 40, kAt = 0.1, kBt = -2.5;
CalibrationFit exactFit() {
    StaticReadings t;
    t.specimenCode = "X";
    for (int k = -3; k <= 5; ++k) {
        const double w = 0.002 * k, th = 0.01 * (k * k - 4);
        t.points.push_back({0, 0, w, th, kAb + kBb * w, kAt + kBt * th});
    }
    return fitStaticCalibration(t);
}
signal::ChannelReduction channel(const std::string& name, double mean, double zero, double amp,
                                 double phase) {
    signal::ChannelReduction c;
    c.name = name;
    c.mean = mean;
    c.zero = zero;
    c.zeroedMean = mean - zero;
    c.amplitude = amp;
    c.phaseRad = phase;
    return c;
}
signal::RunReduction reduction(bool steady, double zeroB, double zeroT) {
    signal::RunReduction r;
    r.steady = steady;
    r.frequencyHz = 23.7;
    r.channels = {channel("bending", 0.52, zeroB, 0.16, 0.4),
                  channel("torsion", 0.06, zeroT, 0.05, -1.1)};
    return r;
}
}  // namespace

// With wind-off zeros the means are changes from the no-load output: w = ΔB/b, θ = ΔT/b.
// Amplitudes are |output amplitude| / |slope|; an oscillating run is a flutter point with
// its frequency.
TEST(RunConversion, ZeroedMeansAndAmplitudesInvertTheCalibrationLines) {
    lab::WindTunnelRun run;
    applyReduction(run, reduction(false, 0.31, 0.12), exactFit());
    EXPECT_EQ(*run.meanBending, 0.52);  // the raw outputs are kept as they were reduced
    EXPECT_EQ(*run.oscTorsion, 0.05);
    EXPECT_NEAR(*run.tipDeflectionMean, (0.52 - 0.31) / kBb, 1e-14);
    EXPECT_NEAR(*run.tipTwistMean, (0.06 - 0.12) / kBt, 1e-14);
    EXPECT_NEAR(*run.tipDeflectionAmplitude, 0.16 / kBb, 1e-14);
    EXPECT_NEAR(*run.tipTwistAmplitude, 0.05 / std::abs(kBt), 1e-14);
    EXPECT_GT(*run.tipTwistAmplitude, 0.0);  // an amplitude, whatever the slope's sign
    EXPECT_TRUE(run.flutterObserved);
    ASSERT_TRUE(run.frequency);
    EXPECT_EQ(*run.frequency, 23.7);
}

// Without zeros (both exactly 0) the means are readings, converted through the whole line:
// w = (B − a)/b. A steady run has no frequency, even if the record held one before.
TEST(RunConversion, UnzeroedMeansUseTheInterceptAndSteadyRunsHaveNoFrequency) {
    lab::WindTunnelRun run;
    run.frequency = 11.0;
    run.flutterObserved = true;
    applyReduction(run, reduction(true, 0.0, 0.0), exactFit());
    EXPECT_NEAR(*run.tipDeflectionMean, (0.52 - kAb) / kBb, 1e-14);
    EXPECT_NEAR(*run.tipTwistMean, (0.06 - kAt) / kBt, 1e-14);
    EXPECT_FALSE(run.flutterObserved);
    EXPECT_FALSE(run.frequency.has_value());
}

// The wind-off zero of a channel is the mean of the readings before and after the run, or the
// one taken; a run without zero readings has none.
TEST(RunConversion, WindOffZerosAverageTheReadingsTaken) {
    lab::WindTunnelRun run;
    EXPECT_TRUE(runWindOffZeros(run).empty());
    run.zeroBendingBefore = 0.30;
    run.zeroBendingAfter = 0.34;
    run.zeroTorsionAfter = -0.02;
    const auto z = runWindOffZeros(run);
    ASSERT_EQ(z.size(), 2u);
    EXPECT_NEAR(z.at("bending"), 0.32, 1e-15);
    EXPECT_EQ(z.at("torsion"), -0.02);
    const auto named = runWindOffZeros(run, "sg1", "sg2");
    EXPECT_NEAR(named.at("sg1"), 0.32, 1e-15);
    EXPECT_EQ(named.count("bending"), 0u);
}

TEST(RunConversion, ChannelsAreFoundByNameOrRefused) {
    signal::RunReduction r = reduction(false, 0.31, 0.12);
    r.channels[0].name = "sg1";
    lab::WindTunnelRun run;
    try {
        applyReduction(run, r, exactFit());
        ADD_FAILURE() << "converted without a bending channel";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "reduction channel");
        EXPECT_EQ(e.value(), "bending");
        EXPECT_NE(e.rule().find("bending"), std::string::npos);
    }
    EXPECT_FALSE(run.meanBending.has_value());  // nothing written before the refusal
    RunConversionOptions o;
    o.bendingChannel = "sg1";
    applyReduction(run, r, exactFit(), o);
    EXPECT_NEAR(*run.tipDeflectionMean, (0.52 - 0.31) / kBb, 1e-14);
}
