#include "core/signal/ModalIdentification.h"
#include "ModalRecords.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace flutter;
using namespace flutter::signal;

namespace {

// The lab's bands for the two modes and the analysed band; 99% intervals (see below).
ModalIdentificationOptions wingOptions() {
    ModalIdentificationOptions o;
    o.minFrequencyHz = 5;
    o.maxFrequencyHz = 45;
    o.modes = {{"1B", 5, 15}, {"1T", 20, 40}};
    o.coverage = 0.99;
    return o;
}

// Seeded trials of one scenario: how often each mode's frequency lies within 0.5% of the truth
// and its damping ratio within the stated interval, and the RMS error over the RMS standard
// error (1 when the standard errors are right).
struct Tally {
    int trials = 0, found[2] = {0, 0}, frequencyOk[2] = {0, 0}, dampingOk[2] = {0, 0};
    double err2[2] = {0, 0}, se2[2] = {0, 0}, ferr2[2] = {0, 0}, fse2[2] = {0, 0};
};

Tally runTrials(const test::SyntheticRecord& rec, const ModalIdentificationOptions& o,
                bool freeDecay, int seeds, unsigned firstSeed) {
    Tally t;
    t.trials = seeds;
    for (int k = 0; k < seeds; ++k) {
        std::mt19937 rng(firstSeed + unsigned(k));
        const TimeHistory h =
            freeDecay ? test::freeDecayRecord(rec, rng) : test::stationaryRecord(rec, rng);
        const ModalIdentification r =
            freeDecay ? identifyFreeDecay(h, o) : identifyOutputOnly(h, o);
        for (int m = 0; m < 2; ++m) {
            const IdentifiedMode& md = r.modes[std::size_t(m)];
            const double f = rec.modes[std::size_t(m)].frequencyHz;
            const double z = rec.modes[std::size_t(m)].dampingRatio;
            if (!md.found || md.dof == 0) continue;
            ++t.found[m];
            if (std::fabs(md.frequencyHz - f) <= 0.005 * f) ++t.frequencyOk[m];
            if (std::fabs(md.dampingRatio - z) <= md.dampingHalfWidth) ++t.dampingOk[m];
            t.err2[m] += (md.dampingRatio - z) * (md.dampingRatio - z);
            t.se2[m] += md.dampingSE * md.dampingSE;
            t.ferr2[m] += (md.frequencyHz - f) * (md.frequencyHz - f);
            t.fse2[m] += md.frequencySE * md.frequencySE;
        }
    }
    return t;
}

// The targets: each mode identified with its uncertainty, frequency within 0.5% and damping
// within its 99% interval in ≥ 95% of the trials (≥ 38 of 40); the standard errors of f and ζ
// within a factor 1.6 of the RMS error (40 trials: the ratio itself scatters by ~11%). The 99%
// interval (not 95%) because "≥ 95% of 40" for a calibrated 95% interval fails one time in
// three by chance alone; the RMS ratio checks the standard errors themselves.
void expectTargets(const Tally& t, const std::string& what) {
    const int need = int(std::ceil(0.95 * t.trials));
    for (int m = 0; m < 2; ++m) {
        SCOPED_TRACE(what + (m == 0 ? ", 1B" : ", 1T"));
        EXPECT_GE(t.found[m], need);
        EXPECT_GE(t.frequencyOk[m], need);
        EXPECT_GE(t.dampingOk[m], need);
        const double ratio = std::sqrt(t.err2[m] / t.se2[m]);
        const double fratio = std::sqrt(t.ferr2[m] / t.fse2[m]);
        EXPECT_GT(ratio, 1 / 1.6);
        EXPECT_LT(ratio, 1.6);
        EXPECT_GT(fratio, 1 / 1.6);
        EXPECT_LT(fratio, 1.6);
    }
}

}  // namespace

// Turbulence-driven records (SSI-cov): a short record of lightly damped modes at 1 kHz, 10%
// noise. The frequency's scatter grows as √(ζ / (2π f T)): 45 s keeps 0.5% beyond 3 SD (in
// 200 seeded trials of this record 99% met each target; at 30 s, 97%).
TEST(ModalIdentification, OutputOnlyShortRecordLightDamping) {
    const auto rec = test::wingPair(0.005, 0.01, 45, 1000, 0.1);
    expectTargets(runTrials(rec, wingOptions(), false, 40, 100), "0.5%/1%, 45 s");
}

// Heavily damped modes need a long record for 0.5% in frequency: 3% bending and 5% torsion
// over 400 s, recorded at 100 Hz (no decimation: fs < 4 × 45 Hz; the band reaches 0.45 fs).
TEST(ModalIdentification, OutputOnlyLongRecordHeavyDamping) {
    const auto rec = test::wingPair(0.03, 0.05, 400, 100, 0.1);
    expectTargets(runTrials(rec, wingOptions(), false, 40, 200), "3%/5%, 400 s");
}

// Measurement noise as large as the response (100% of each channel's RMS), 2%/2%, 120 s.
TEST(ModalIdentification, OutputOnlyNoisyRecord) {
    const auto rec = test::wingPair(0.02, 0.02, 120, 500, 1.0);
    expectTargets(runTrials(rec, wingOptions(), false, 40, 300), "2%/2%, noise 100%");
}

// Free decays (Hankel poles refined by the least-squares fit of the decay): light damping with
// noise half the first second's response, mixed damping, and a short, heavily damped decay.
// (The noise is relative to the first second of the decay, which the 0.5% bending mode
// dominates.) 100 trials each: the 99% intervals covered 98.5–99% of 1400 trials of these
// records, and 40 trials would leave ≥ 38 to chance in one case in twenty.
TEST(ModalIdentification, FreeDecayTrials) {
    expectTargets(
        runTrials(test::wingPair(0.01, 0.02, 6, 2000, 0.5), wingOptions(), true, 100, 400),
        "decay 1%/2%, noise 50%");
    expectTargets(
        runTrials(test::wingPair(0.005, 0.03, 10, 2000, 0.3), wingOptions(), true, 100, 500),
        "decay 0.5%/3%, noise 30%");
    expectTargets(
        runTrials(test::wingPair(0.05, 0.05, 3, 1000, 0.3), wingOptions(), true, 100, 600),
        "decay 5%/5%, 3 s");
}

// A decay with noise at 1e-6 of the response (enough for the model orders beyond the two modes
// to exist) gives the generating poles to 1e-5, whatever the rate.
TEST(ModalIdentification, NearlyNoiseFreeDecayIsExact) {
    for (double rate : {400.0, 2000.0}) {
        auto rec = test::wingPair(0.012, 0.031, 4, rate, 1e-6);
        std::mt19937 rng(1);
        const ModalIdentification r =
            identifyFreeDecay(test::freeDecayRecord(rec, rng), wingOptions());
        ASSERT_EQ(r.status.code, SolverReason::Converged) << r.status.reason;
        for (int m = 0; m < 2; ++m) {
            EXPECT_NEAR(r.modes[std::size_t(m)].frequencyHz, rec.modes[std::size_t(m)].frequencyHz,
                        1e-5 * rec.modes[std::size_t(m)].frequencyHz);
            EXPECT_NEAR(r.modes[std::size_t(m)].dampingRatio,
                        rec.modes[std::size_t(m)].dampingRatio, 1e-5);
        }
    }
}

// Exact output correlations of two modes (the closed form of ModalRecords.h) in the block
// Toeplitz matrix: the realisation of order 4 has exactly the generating poles.
TEST(ModalIdentification, ExactCorrelationsGiveExactPoles) {
    const auto rec = test::wingPair(0.02, 0.04, 1, 200, 0.0);
    const double dt = 1.0 / rec.sampleRateHz;
    std::vector<Eigen::MatrixXd> r(40, Eigen::MatrixXd::Zero(2, 2));
    for (std::size_t i = 0; i < r.size(); ++i)
        for (const auto& m : rec.modes) {
            const std::complex<double> mu = std::exp(test::continuousPole(m) * dt);
            for (int a = 0; a < 2; ++a)
                for (int b = 0; b < 2; ++b)
                    r[i](a, b) +=
                        0.5 * m.amplitude * m.amplitude *
                        std::real(m.shape[std::size_t(a)] * std::conj(m.shape[std::size_t(b)]) *
                                  std::pow(mu, double(i)));
        }
    const auto poles = realisationPoles(blockToeplitz(r, 1, 10), 2, {4}, rec.sampleRateHz);
    ASSERT_EQ(poles.size(), 1u);
    for (const auto& m : rec.modes) {
        const std::complex<double> truth = test::continuousPole(m);
        double best = 1e9;
        for (auto lam : poles[0].lambda) best = std::min(best, std::abs(lam - truth));
        EXPECT_LT(best, 1e-8 * std::abs(truth)) << m.frequencyHz;
    }
}

// The one-pass sums against the definition: R_i = Σ (y_{k+i} − m)(y_k − m)ᵀ / n_i over the
// pairs whose earlier sample lies outside the left-out segment, m those segments' mean.
TEST(ModalIdentification, CorrelationSumsMatchTheDefinition) {
    std::mt19937 rng(5);
    std::normal_distribution<double> g(3.0, 1.0);
    const std::size_t n = 53, l = 3, seg = 7;
    const int maxLag = 5;
    std::vector<std::vector<double>> y(n, std::vector<double>(l));
    CorrelationSums sums(l, maxLag, seg);
    for (auto& f : y) {
        for (double& v : f) v = g(rng);
        sums.push(f.data());
    }
    EXPECT_EQ(sums.segmentCount(), (n + seg - 1) / seg);
    for (int leave : {-1, 0, 3, 7}) {
        auto in = [&](std::size_t k) { return leave < 0 || k / seg != std::size_t(leave); };
        std::vector<double> mean(l, 0.0);
        double count = 0;
        for (std::size_t k = 0; k < n; ++k)
            if (in(k)) {
                for (std::size_t c = 0; c < l; ++c) mean[c] += y[k][c];
                ++count;
            }
        for (double& v : mean) v /= count;
        const auto r = sums.correlations(leave);
        for (int i = 0; i <= maxLag; ++i)
            for (std::size_t a = 0; a < l; ++a)
                for (std::size_t b = 0; b < l; ++b) {
                    double s = 0, pairs = 0;
                    for (std::size_t k = 0; k + std::size_t(i) < n; ++k)
                        if (in(k)) s += (y[k + i][a] - mean[a]) * (y[k][b] - mean[b]), ++pairs;
                    EXPECT_NEAR(r[std::size_t(i)](Eigen::Index(a), Eigen::Index(b)), s / pairs,
                                1e-12);
                }
    }
}

// Fed in chunks of any size, the live identifier gives what the whole record gives.
TEST(ModalIdentification, StreamingEqualsTheWholeRecord) {
    std::mt19937 rng(9);
    const TimeHistory h = test::stationaryRecord(test::wingPair(0.01, 0.02, 30, 1000, 0.1), rng);
    const ModalIdentificationOptions o = wingOptions();
    const ModalIdentification whole = identifyOutputOnly(h, o);
    ASSERT_EQ(whole.status.code, SolverReason::Converged) << whole.status.reason;
    const std::size_t perSegment =
        (Decimator::outputCount(h.frames(), whole.decimation) + std::size_t(o.segments) - 1) /
        std::size_t(o.segments);
    OutputOnlyIdentifier live(h.sampleRateHz, {"bending", "torsion"}, o,
                              double(perSegment) / whole.analysisRateHz);
    std::uniform_int_distribution<std::size_t> chunk(1, 3000);
    for (std::size_t k = 0; k < h.frames();) {
        TimeHistory c = h;
        const std::size_t n = std::min(chunk(rng), h.frames() - k);
        for (auto& ch : c.channels)
            ch.samples =
                std::vector<double>(ch.samples.begin() + long(k), ch.samples.begin() + long(k + n));
        live.append(c);
        k += n;
    }
    EXPECT_NEAR(live.receivedDurationS(), h.durationS(), 1e-12);
    const ModalIdentification r = live.identify();
    ASSERT_EQ(r.status.code, SolverReason::Converged);
    for (std::size_t m = 0; m < 2; ++m) {
        EXPECT_NEAR(r.modes[m].frequencyHz, whole.modes[m].frequencyHz, 1e-9);
        EXPECT_NEAR(r.modes[m].dampingRatio, whole.modes[m].dampingRatio, 1e-9);
        EXPECT_NEAR(r.modes[m].dampingSE, whole.modes[m].dampingSE, 1e-9);
    }
    // Before enough data have arrived: a code, not an exception.
    OutputOnlyIdentifier early(h.sampleRateHz, {"bending", "torsion"}, o, 1.0);
    const double frame[2] = {0.1, 0.2};
    for (int k = 0; k < 500; ++k) early.push(frame);
    EXPECT_EQ(early.identify().status.code, SolverReason::NoSolution);
}

// The stabilisation evidence: each mode's stable orders (at least minStableOrders), the order
// of its estimate among them, and its poles in the diagram.
TEST(ModalIdentification, StabilisationEvidenceIsReported) {
    std::mt19937 rng(21);
    const TimeHistory h = test::stationaryRecord(test::wingPair(0.01, 0.02, 60, 500, 0.1), rng);
    const ModalIdentification r = identifyOutputOnly(h, wingOptions());
    ASSERT_EQ(r.status.code, SolverReason::Converged) << r.status.reason;
    EXPECT_EQ(r.method, IdentificationMethod::CovarianceSsi);
    EXPECT_EQ(r.decimation, 2);
    EXPECT_EQ(r.segments, 8);
    for (const IdentifiedMode& m : r.modes) {
        EXPECT_GE(int(m.stableOrders.size()), wingOptions().minStableOrders) << m.label;
        EXPECT_NE(std::find(m.stableOrders.begin(), m.stableOrders.end(), m.modelOrder),
                  m.stableOrders.end());
        EXPECT_LE(m.minFrequencyHz, m.maxFrequencyHz);
        EXPECT_EQ(m.replicates, 8);
        EXPECT_EQ(m.dof, 7);
        int inDiagram = 0;
        for (const DiagramPole& p : r.diagram)
            if (p.stable && std::fabs(p.frequencyHz - m.frequencyHz) < 0.02 * m.frequencyHz)
                ++inDiagram;
        EXPECT_GE(inDiagram, int(m.stableOrders.size())) << m.label;
        EXPECT_NEAR(std::abs(m.shape[m.label == "1B" ? 0 : 1]), 1.0, 1e-12);  // its own bridge
    }
    EXPECT_TRUE(r.covariance.allFinite());
    EXPECT_NEAR(std::sqrt(r.covariance(1, 1)), r.modes[0].dampingSE, 1e-15);
    EXPECT_NEAR(r.modes[1].decayRate(),
                -r.modes[1].dampingRatio * units::hzToRadPerS(r.modes[1].frequencyHz), 1e-12);
}

// Without bands the two best-supported modes are named 1B (lower) and 1T (higher).
TEST(ModalIdentification, DefaultLabelsByFrequency) {
    std::mt19937 rng(31);
    const TimeHistory h = test::stationaryRecord(test::wingPair(0.01, 0.02, 60, 500, 0.1), rng);
    ModalIdentificationOptions o;
    o.maxFrequencyHz = 45;
    const ModalIdentification r = identifyOutputOnly(h, o);
    ASSERT_EQ(r.modes.size(), 2u);
    ASSERT_NE(r.mode("1B"), nullptr);
    ASSERT_NE(r.mode("1T"), nullptr);
    EXPECT_NEAR(r.mode("1B")->frequencyHz, 9.3, 0.1);
    EXPECT_NEAR(r.mode("1T")->frequencyHz, 30.5, 0.3);
}

// A free decay after a quiet lead-in (the tap comes 1 s into the record), on an offset: the
// start is found at the largest excursion.
TEST(ModalIdentification, FreeDecayFindsTheTap) {
    auto rec = test::wingPair(0.01, 0.02, 6, 1000, 0.05);
    std::mt19937 rng(41);
    TimeHistory decay = test::freeDecayRecord(rec, rng, 0.3);
    std::normal_distribution<double> g(0, 0.01);
    for (auto& c : decay.channels) {
        std::vector<double> lead(1000);
        for (double& v : lead) v = 0.3 + g(rng);
        c.samples.insert(c.samples.begin(), lead.begin(), lead.end());
    }
    const ModalIdentification r = identifyFreeDecay(decay, wingOptions());
    ASSERT_EQ(r.status.code, SolverReason::Converged) << r.status.reason;
    EXPECT_GE(r.analysedStartS, 1.0);
    EXPECT_LT(r.analysedStartS, 1.2);
    for (std::size_t m = 0; m < 2; ++m) {
        EXPECT_NEAR(r.modes[m].frequencyHz, rec.modes[m].frequencyHz,
                    0.005 * rec.modes[m].frequencyHz);
        EXPECT_NEAR(r.modes[m].dampingRatio, rec.modes[m].dampingRatio,
                    r.modes[m].dampingHalfWidth);
    }
}

// Degenerate records give a code and the reason, never an exception.
TEST(ModalIdentification, DegenerateRecordsAreReportedWithACode) {
    const ModalIdentificationOptions o = wingOptions();
    TimeHistory constant;
    constant.sampleRateHz = 1000;
    constant.channels = {{"bending", "V", std::vector<double>(20000, 0.012)},
                         {"torsion", "V", std::vector<double>(20000, -0.007)}};
    for (bool decay : {false, true}) {
        const ModalIdentification r =
            decay ? identifyFreeDecay(constant, o) : identifyOutputOnly(constant, o);
        EXPECT_EQ(r.status.code, SolverReason::NoSolution);
        EXPECT_NE(r.status.reason.find("constant"), std::string::npos) << r.status.reason;
        ASSERT_EQ(r.modes.size(), 2u);
        EXPECT_FALSE(r.modes[0].found);
        EXPECT_EQ(r.mode("1B"), nullptr);
    }
    // Too short for the block rows.
    std::mt19937 rng(51);
    auto shortRec = test::wingPair(0.01, 0.02, 0.5, 1000, 0.1);
    const ModalIdentification s = identifyOutputOnly(test::stationaryRecord(shortRec, rng), o);
    EXPECT_EQ(s.status.code, SolverReason::NoSolution);
    EXPECT_NE(s.status.reason.find("too short"), std::string::npos) << s.status.reason;
    const ModalIdentification sd = identifyFreeDecay(test::freeDecayRecord(shortRec, rng), o);
    EXPECT_EQ(sd.status.code, SolverReason::NoSolution);
    EXPECT_NE(sd.status.reason.find("too short"), std::string::npos) << sd.status.reason;
    // One mode only: the other is missing, with its band in the reason.
    auto one = test::wingPair(0.01, 0.02, 60, 500, 0.1);
    one.modes.pop_back();
    const ModalIdentification r1 = identifyOutputOnly(test::stationaryRecord(one, rng), o);
    EXPECT_EQ(r1.status.code, SolverReason::Partial);
    ASSERT_NE(r1.mode("1B"), nullptr);
    EXPECT_EQ(r1.mode("1T"), nullptr);
    EXPECT_NE(r1.modes[1].reason.find("between 20 and 40 Hz"), std::string::npos);
    // ... and without bands it cannot be named.
    ModalIdentificationOptions unnamed;
    unnamed.maxFrequencyHz = 45;
    const ModalIdentification r2 = identifyOutputOnly(test::stationaryRecord(one, rng), unnamed);
    EXPECT_EQ(r2.status.code, SolverReason::NoSolution);
    ASSERT_EQ(r2.otherModes.size(), 1u);
    EXPECT_NEAR(r2.otherModes[0].frequencyHz, 9.3, 0.1);
}

// White noise alone (no mode in the record): a mode is reported in at most 2 of 40 records
// (the stabilisation over ≥ 6 orders and the resolution check keep numerical poles out; about
// 1% of such records still show one).
TEST(ModalIdentification, WhiteNoiseRarelyShowsAMode) {
    std::normal_distribution<double> g(0, 1);
    int withMode = 0;
    for (unsigned seed = 0; seed < 40; ++seed) {
        std::mt19937 rng(700 + seed);
        TimeHistory white;
        white.sampleRateHz = 500;
        for (const char* name : {"bending", "torsion"}) {
            std::vector<double> v(15000);
            for (double& x : v) x = g(rng);
            white.channels.push_back({name, "V", v});
        }
        const ModalIdentification r = identifyOutputOnly(white, wingOptions());
        if (r.status.code != SolverReason::NoSolution) ++withMode;
    }
    EXPECT_LE(withMode, 2);
}

// Malformed input names the field.
TEST(ModalIdentification, BadInputNamesTheField) {
    std::mt19937 rng(61);
    const TimeHistory h = test::stationaryRecord(test::wingPair(0.01, 0.02, 5, 500, 0.1), rng);
    ModalIdentificationOptions o = wingOptions();
    o.channels = {"bending", "lift"};
    try {
        identifyOutputOnly(h, o);
        FAIL() << "unknown channel accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.field(), "identification channel");
        EXPECT_EQ(e.value(), "lift");
    }
    o = wingOptions();
    o.modes = {{"1B", 15, 5}};
    EXPECT_THROW(identifyOutputOnly(h, o), InputError);
    o = wingOptions();
    o.coverage = 1.5;
    EXPECT_THROW(identifyFreeDecay(h, o), InputError);
    o = wingOptions();
    o.decayStartS = 99;
    EXPECT_THROW(identifyFreeDecay(h, o), InputError);
    TimeHistory bad = h;
    bad.channels[1].samples[7] = std::nan("");
    EXPECT_THROW(identifyOutputOnly(bad, wingOptions()), InputError);
}
