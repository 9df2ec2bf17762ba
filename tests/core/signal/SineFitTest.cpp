#include "core/signal/SineFit.h"
#include "SignalTestSupport.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/signal/Spectrum.h"

#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::signal;

// Noise-free record: the fit recovers every parameter to rounding, from a start 0.4 bin off.
TEST(SineFit, ExactRecordIsRecoveredExactly) {
    std::mt19937 rng(1);
    const double fs = 500, f = 7.31;
    std::vector<double> y = test::synthSine(2000, fs, f, {0.9, -2.0, 0.3, 0.05}, rng);
    SineFit s = fitSine(y, fs, f + 0.4 * fs / 2000);
    EXPECT_TRUE(s.status.converged) << s.status.reason;
    EXPECT_EQ(s.status.code, SolverReason::Converged) << s.status.reason;
    EXPECT_NEAR(s.frequencyHz, f, 1e-9);
    EXPECT_NEAR(s.amplitude, 0.9, 1e-9);
    EXPECT_NEAR(s.phaseRad, -2.0, 1e-8);
    EXPECT_NEAR(s.drift, 0.05, 1e-9);
    // C is the value of the trend at mid-record
    EXPECT_NEAR(s.offset, 0.3 + 0.05 * 0.5 * 1999 / fs, 1e-9);
    EXPECT_LT(s.residualRms, 1e-10);
}

// Monte-Carlo (seeded): the reported standard errors match the scatter of the estimates
// (ratio within 20% for 200 trials), and agree with the Cramer-Rao bounds for a sinusoid in
// white noise: sd(R) = sigma sqrt(2/N), sd(omega) = sigma sqrt(24) / (R N^{3/2} / fs) approx.
TEST(SineFit, StandardErrorsMatchScatterAndCramerRao) {
    std::mt19937 rng(42);
    const double fs = 200, f = 3.7, R = 1.0, sigma = 0.2;
    const std::size_t N = 800;
    const int trials = 200;
    double sf = 0, sf2 = 0, sa = 0, sa2 = 0, seF = 0, seA = 0;
    for (int k = 0; k < trials; ++k) {
        std::vector<double> y = test::synthSine(N, fs, f, {R, 0.7, 0.0, 0.0, sigma}, rng);
        SineFit s = fitSine(y, fs, findSpectralPeak(y, fs).frequencyHz);
        ASSERT_TRUE(s.status.converged);
        sf += s.frequencyHz, sf2 += s.frequencyHz * s.frequencyHz;
        sa += s.amplitude, sa2 += s.amplitude * s.amplitude;
        seF += s.frequencySE / trials, seA += s.amplitudeSE / trials;
    }
    const double sdF = std::sqrt(sf2 / trials - (sf / trials) * (sf / trials));
    const double sdA = std::sqrt(sa2 / trials - (sa / trials) * (sa / trials));
    EXPECT_NEAR(seF / sdF, 1.0, 0.2);
    EXPECT_NEAR(seA / sdA, 1.0, 0.2);
    EXPECT_NEAR(seA, sigma * std::sqrt(2.0 / N), 0.05 * sigma * std::sqrt(2.0 / N));
    const double crbOmega = sigma * std::sqrt(24.0) / (R * std::pow(double(N), 1.5) / fs);
    EXPECT_NEAR(seF, units::radPerSToHz(crbOmega), 0.1 * units::radPerSToHz(crbOmega));
}

TEST(SineFit, FixedFrequencyFitIsLinearAndPhaseWraps) {
    std::mt19937 rng(1);
    std::vector<double> y = test::synthSine(300, 100, 5, {2.0, 3.0}, rng);
    SineFit s = fitSineAtFrequency(y, 100, 5);
    EXPECT_NEAR(s.amplitude, 2.0, 1e-10);
    EXPECT_NEAR(s.phaseRad, wrapPhase(3.0), 1e-10);
    EXPECT_NEAR(wrapPhase(3 * units::kPi), units::kPi, 1e-12);
    EXPECT_NEAR(wrapPhase(-units::kPi), units::kPi, 1e-12);
    EXPECT_THROW(fitSine(y, 100, 60), InputError);
    EXPECT_THROW(fitSine({1, 2, 3}, 100, 5), InputError);
}

// A flat record has nothing to fit: the fit must say so rather than report a frequency as
// converged.
TEST(SineFit, FlatRecordIsNotReportedAsConverged) {
    std::vector<double> y(256, 1.5);
    SineFit s = fitSine(y, 100, 5);
    EXPECT_FALSE(s.status.converged && s.amplitude > 1e-9) << s.status.reason;
    EXPECT_NEAR(s.amplitude, 0.0, 1e-9);
    EXPECT_FALSE(s.status.converged);
    EXPECT_EQ(s.status.code, SolverReason::NoSolution) << s.status.reason;
}

// The codes of the other outcomes: a fit cut short by its iteration limit says so (its
// frequency is still moving at the first iteration, by much more than the tolerance), and the
// fixed-frequency fit is linear, converged by construction.
TEST(SineFit, StopsWithTheReasonCode) {
    std::mt19937 rng(3);
    const double fs = 500, f = 7.31;
    const std::vector<double> y = test::synthSine(2000, fs, f, {0.9, -2.0, 0.3, 0.05}, rng);
    SineFitOptions o;
    o.maxIterations = 1;
    const SineFit cut = fitSine(y, fs, f + 0.4 * fs / 2000, o);
    EXPECT_FALSE(cut.status.converged);
    EXPECT_EQ(cut.status.code, SolverReason::MaxIterations) << cut.status.reason;
    EXPECT_EQ(cut.status.iterations, 1);
    const SineFit full = fitSine(y, fs, f + 0.4 * fs / 2000);
    EXPECT_EQ(full.status.code, SolverReason::Converged) << full.status.reason;
    EXPECT_GT(full.status.iterations, 1);
    const SineFit fixed = fitSineAtFrequency(y, fs, f);
    EXPECT_TRUE(fixed.status.converged);
    EXPECT_EQ(fixed.status.code, SolverReason::Converged);
}
