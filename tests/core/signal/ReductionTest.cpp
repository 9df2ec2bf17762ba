#include "core/signal/Reduction.h"
#include "SignalTestSupport.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::signal;

namespace {
TimeHistory twoChannels(double fs, std::size_t n, double f, const test::SineSpec& b,
                        const test::SineSpec& t, unsigned seed) {
    std::mt19937 rng(seed);
    TimeHistory h;
    h.sampleRateHz = fs;
    h.channels = {{"bending", "V", test::synthSine(n, fs, f, b, rng)},
                  {"torsion", "V", test::synthSine(n, fs, f, t, rng)}};
    return h;
}
}  // namespace

// The acceptance: synthetic flutter records with noise (SNR ~ 10-20 dB) and drift, over
// a sweep of frequencies, amplitudes and phases: amplitude within 1%, frequency within 0.1%,
// relative phase within 1 degree (seeded).
TEST(Reduction, SyntheticFlutterRecordsWithNoiseAndDrift) {
    const double fs = 500;
    const std::size_t n = 2500;  // 5 s
    unsigned seed = 100;
    for (double f : {2.37, 6.1, 11.83, 23.4})
        for (double lag : {-150.0, -35.0, 10.0, 95.0}) {
            const double ab = 0.8, at = 0.25;
            const test::SineSpec b{ab, 0.3, 0.12, 0.02, 0.08};
            const test::SineSpec t{at, 0.3 + units::degToRad(lag), -0.05, -0.01, 0.03};
            TimeHistory h = twoChannels(fs, n, f, b, t, ++seed);
            ReductionOptions o;
            o.amplitudeThreshold = 0.05;
            RunReduction r = reduceTimeHistory(h, o);
            EXPECT_TRUE(r.fitStatus.converged) << r.fitStatus.reason;
            EXPECT_EQ(r.fitStatus.code, SolverReason::Converged) << r.fitStatus.reason;
            EXPECT_NEAR(r.frequencyHz, f, 1e-3 * f) << f;
            EXPECT_NEAR(r.channels[0].amplitude, ab, 0.01 * ab) << f << " " << lag;
            EXPECT_NEAR(r.channels[1].amplitude, at, 0.01 * at) << f << " " << lag;
            EXPECT_NEAR(units::radToDeg(r.channels[1].relativePhaseRad), lag, 1.0)
                << f << " " << lag;
            EXPECT_NEAR(r.channels[0].relativePhaseRad, 0.0, 1e-15);
            EXPECT_NEAR(r.channels[1].amplitudeRatio, at / ab, 0.02 * at / ab);
            EXPECT_NEAR(r.channels[0].phaseRad, 0.3, units::degToRad(1));
            EXPECT_FALSE(r.steady);
            EXPECT_TRUE(r.channels[1].oscillating);
            // reported standard errors are consistent with the errors seen (within 5 sigma)
            EXPECT_LT(std::fabs(r.frequencyHz - f), 5 * r.frequencySE + 1e-12);
        }
}

// Means, zeros and the steady classification: a record below threshold is steady, and its
// zeroed mean is the static reading.
TEST(Reduction, SteadyRecordMeansLessWindOffZeros) {
    std::mt19937 rng(5);
    TimeHistory off =
        twoChannels(200, 1000, 5.0, {0.0, 0, 0.11, 0, 0.01}, {0.0, 0, -0.04, 0, 0.01}, 3);
    const auto zeros = windOffZeros(off);
    EXPECT_NEAR(zeros.at("bending"), 0.11, 3 * 0.01 / std::sqrt(1000.0));
    TimeHistory run =
        twoChannels(200, 1000, 5.0, {0.002, 0, 0.61, 0, 0.01}, {0.001, 0, 0.16, 0, 0.01}, 4);
    ReductionOptions o;
    o.amplitudeThreshold = 0.01;
    o.windOffZeros = zeros;
    RunReduction r = reduceTimeHistory(run, o);
    EXPECT_TRUE(r.steady);
    EXPECT_NEAR(r.channel("bending")->zeroedMean, 0.5, 0.003);
    EXPECT_NEAR(r.channel("torsion")->zeroedMean, 0.2, 0.003);
    EXPECT_EQ(r.channel("torsion")->zero, zeros.at("torsion"));
    // a per-channel threshold below the torsion oscillation turns the run unsteady
    o.channelThresholds["torsion"] = 1e-5;
    o.amplitudeThreshold = 0.1;
    RunReduction u = reduceTimeHistory(run, o);
    EXPECT_FALSE(u.steady);
    EXPECT_TRUE(u.channel("torsion")->oscillating);
    EXPECT_FALSE(u.channel("bending")->oscillating);
}

// The reference channel sets the frequency and the zero of phase.
TEST(Reduction, ReferenceChannelChoice) {
    TimeHistory h = twoChannels(400, 2000, 8.0, {0.5, 0.0, 0, 0, 0.01}, {1.0, 0.5, 0, 0, 0.01}, 9);
    ReductionOptions o;
    o.amplitudeThreshold = 0.05;
    o.referenceChannel = "torsion";
    RunReduction r = reduceTimeHistory(h, o);
    EXPECT_EQ(r.referenceChannel, 1);
    EXPECT_NEAR(r.channel("bending")->relativePhaseRad, -0.5, units::degToRad(1));
    EXPECT_NEAR(r.channel("bending")->peakFrequencyHz, 8.0, 0.05);
    EXPECT_NEAR(r.cycles, 8.0 * 5.0, 0.01);
}

TEST(Reduction, BadOptionsAreInputErrors) {
    TimeHistory h = twoChannels(100, 200, 8.0, {0.5}, {1.0}, 9);
    ReductionOptions o;
    EXPECT_THROW(reduceTimeHistory(h, o), InputError);  // threshold not stated
    o.amplitudeThreshold = 0.1;
    o.referenceChannel = "lift";
    EXPECT_THROW(reduceTimeHistory(h, o), InputError);
    o.referenceChannel = "";
    o.windOffZeros["drag"] = 0.0;
    EXPECT_THROW(reduceTimeHistory(h, o), InputError);
    o.windOffZeros.clear();
    h.channels[1].samples.pop_back();
    EXPECT_THROW(reduceTimeHistory(h, o), InputError);
}

// A dead (constant) reference channel: nothing to fit. The reduction must not crash, must
// call the run steady and must say, as a code, that the record has no oscillation to fit.
TEST(Reduction, DeadChannelIsSteadyAndSaysTheFitFailed) {
    TimeHistory h;
    h.sampleRateHz = 100;
    h.channels = {{"bending", "V", std::vector<double>(500, 0.25)},
                  {"torsion", "V", std::vector<double>(500, -0.1)}};
    ReductionOptions o;
    o.amplitudeThreshold = 1e-3;
    RunReduction r = reduceTimeHistory(h, o);
    EXPECT_TRUE(r.steady);
    EXPECT_FALSE(r.fitStatus.converged);
    EXPECT_EQ(r.fitStatus.code, SolverReason::NoSolution) << r.fitStatus.reason;
    EXPECT_NEAR(r.channels[0].mean, 0.25, 1e-15);
    EXPECT_NEAR(r.channels[1].amplitude, 0.0, 1e-12);
}
