// The closed loop on the simulated rig (docs/calibration.md §9, "Closed loop"): the demo
// campaign's K22^C fitted to its static tests recovers the rig's, the rig's records are settled,
// and the predictions with the fitted K22^C (the series' model options) meet the rig's runs.
// The rig's figures are recomputed here from the stored bridge records by a fit of this file's
// own (mean crossings for the frequency, linear least squares for the amplitude), not by the
// reduction under test.
#include "TestDb.h"
#include "core/common/Units.h"
#include "core/io/Json.h"
#include "db/Acquisition.h"
#include "db/Database.h"
#include "db/DemoDatabase.h"
#include "db/MaterialRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"

#include <Eigen/Dense>
#include <cmath>
#include <gtest/gtest.h>
#include <memory>

using namespace flutter;
using namespace flutter::db;
using units::degToRad;
using units::radToDeg;

namespace {

// One demo database for the whole file (built in about 2 s).
class ClosedLoop : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        file_ = std::make_unique<dbtest::TempFile>("closed-loop");
        buildDemoDatabase(file_->path, "", nullptr);
    }
    static void TearDownTestSuite() { file_.reset(); }
    static std::unique_ptr<dbtest::TempFile> file_;
    Database db_{file_->path};
    Connection& c_ = db_.connection();

    lab::TestSeries series() {
        for (const auto& s : SeriesRepository(c_).all())
            if (s.simulated) return s;
        ADD_FAILURE() << "no simulated series";
        return {};
    }
};
std::unique_ptr<dbtest::TempFile> ClosedLoop::file_;

struct Sine {
    double frequencyHz = 0, amplitude = 0;
};
// Frequency from the upward crossings of the mean (linear interpolation between samples), then
// the amplitude of y ≈ a + b sin ωt + c cos ωt by linear least squares at that frequency.
Sine fitSine(const std::vector<double>& y, double fs) {
    const size_t n = y.size();
    double mean = 0;
    for (double v : y) mean += v / n;
    std::vector<double> up;
    for (size_t i = 1; i < n; ++i)
        if (y[i - 1] < mean && y[i] >= mean)
            up.push_back((i - 1 + (mean - y[i - 1]) / (y[i] - y[i - 1])) / fs);
    Sine s;
    if (up.size() < 3) return s;
    s.frequencyHz = (up.size() - 1) / (up.back() - up.front());
    Eigen::MatrixXd A(n, 3);
    Eigen::VectorXd b(n);
    for (size_t i = 0; i < n; ++i) {
        const double w = 2 * units::kPi * s.frequencyHz * i / fs;
        A(i, 0) = 1, A(i, 1) = std::sin(w), A(i, 2) = std::cos(w), b(i) = y[i];
    }
    const Eigen::Vector3d x = A.colPivHouseholderQr().solve(b);
    s.amplitude = std::hypot(x(1), x(2));
    return s;
}
std::vector<double> slice(const std::vector<double>& v, size_t a, size_t b) {
    return {v.begin() + a, v.begin() + b};
}

// The series' own model options (the demo's: {"cubic_stiffening": true, "modes": 2}).
aeroelastic::AeroelasticConfig configOf(const lab::TestSeries& s) {
    const Json o = Json::parse(s.modelOptionsJson);
    aeroelastic::AeroelasticConfig c;
    c.modes = static_cast<int>(o.at("modes").asNumber());
    c.cubicStiffening = o.at("cubic_stiffening").asBool();
    return c;
}

}  // namespace

// The fit of K22^C to the campaign's two static tests recovers the rig's "true" K22^C within
// 2.5 standard errors, with an SE of at most 6% (the couple test twists the tip to 15 deg,
// where K22^C raises the torsional stiffness by about half), and is stored with the specimen.
TEST_F(ClosedLoop, FittedK22cRecoversTheRigsAndIsStoredWithTheSpecimen) {
    const RigSetup rig = rigSetup(c_, kDemoCampaignSpecimen);
    const auto rec = SpecimenRepository(c_).cubicTorsionRecord(kDemoCampaignSpecimen);
    ASSERT_TRUE(rec);
    EXPECT_LT(std::abs(rec->value - rig.cubicTorsion), 2.5 * rec->standardError)
        << rec->value << " +- " << rec->standardError << " against " << rig.cubicTorsion;
    EXPECT_LT(rec->standardError, 0.06 * rig.cubicTorsion);
    EXPECT_EQ(rec->staticTests.size(), 2u);
    EXPECT_EQ(rec->modes, 5);
    EXPECT_EQ(SpecimenRepository(c_).find(kDemoCampaignSpecimen)->cubicTorsionStiffness,
              rec->value);
    const auto s = series();
    EXPECT_EQ(Json::parse(s.modelOptionsJson),
              Json::parse(R"({"cubic_stiffening":true,"modes":2})"));
}

// The rig's records and the predictions use the same Gauss rule (the model's default, which the
// GUI and the report use): with 6 points the rig's onset at 2 deg moved by 0.37 m/s. The couple
// test reaches the twists where K22^C matters: steps of a multiple of 5 g, at most 20 each way,
// the largest twist between 12 deg and the 20 deg aimed at (the stiffening lowers it).
TEST_F(ClosedLoop, RigMatchesThePredictionsGaussRuleAndItsCoupleTestTwistsFar) {
    EXPECT_EQ(demoCampaignSeries().gaussPoints, aeroelastic::AeroelasticConfig{}.gaussPoints);
    int couples = 0;
    for (const auto& t : StaticTestRepository(c_).forSpecimen(kDemoCampaignSpecimen)) {
        if (t.loadKind != lab::StaticLoadKind::Couple) continue;
        ++couples;
        double step = 0, maxTwist = 0;
        for (const auto& p : t.points) {
            if (p.weights && *p.weights > 0 && (step == 0 || *p.weights < step)) step = *p.weights;
            maxTwist = std::max(maxTwist, std::abs(p.twist.value_or(0)));
        }
        const double fives = step / 0.005;
        EXPECT_NEAR(fives, std::round(fives), 1e-9);
        EXPECT_LE(t.points.size(), 41u);
        EXPECT_GT(radToDeg(maxTwist), 12.0);
        EXPECT_LT(radToDeg(maxTwist), kRigCoupleTwistDeg);
    }
    EXPECT_EQ(couples, 1);
}

// Settled records: over each oscillating run's record the first and second halves give the same
// frequency (0.3%) and amplitude (1.5%: the halves are 75 samples, the output noise 2e-4 V on a
// torsion amplitude of 0.045 V at 35 m/s), and the whole record the reduction's figures.
TEST_F(ClosedLoop, RigRecordsAreSettledAndTheirFiguresIndependentlyRecovered) {
    const auto cal = calibrationInForce(c_, kDemoCampaignSpecimen);
    ASSERT_TRUE(cal);
    int oscillating = 0;
    for (const auto& r : RunRepository(c_).forSeries(series().id)) {
        if (!r.flutterObserved) continue;
        ++oscillating;
        const auto h = loadRunHistory(c_, r.id);
        const auto& y = h.channels[1].samples;  // torsion bridge [V]
        const size_t n = y.size();
        const Sine a = fitSine(slice(y, 0, n / 2), h.sampleRateHz),
                   b = fitSine(slice(y, n / 2, n), h.sampleRateHz), w = fitSine(y, h.sampleRateHz);
        SCOPED_TRACE("run at " + std::to_string(r.velocity) + " m/s");
        EXPECT_NEAR(a.frequencyHz, b.frequencyHz, 0.003 * w.frequencyHz);
        EXPECT_NEAR(a.amplitude, b.amplitude, 0.015 * w.amplitude);
        ASSERT_TRUE(r.frequency && r.tipTwistAmplitude);
        EXPECT_NEAR(*r.frequency, w.frequencyHz, 0.003 * w.frequencyHz);
        // twist [rad] = slope x output + intercept: the amplitude scales with |slope|.
        EXPECT_NEAR(*r.tipTwistAmplitude, std::abs(cal->torsion.slope) * w.amplitude,
                    0.01 * *r.tipTwistAmplitude);
    }
    EXPECT_EQ(oscillating, 2);  // 35 and 36 m/s
}

// The predictions with the series' model options (cubic stiffening with the fitted K22^C)
// against the rig: the onset lies between the rig's last steady and first oscillating run, the
// frequency at the rig's first oscillating speed within 5% and at the rig's amplitudes within
// 3%, the speed of the predicted cycle of the rig's amplitude within 2%. The rig's own K22^C
// (a perfect calibration) meets the 15% amplitude and 5% frequency at the rig's speeds of the
// brief; the fitted one cannot meet the amplitude there: 1.9 SE above the truth it moves the
// onset by 0.21 m/s, and at 35 m/s (0.24 m/s above the rig's onset) the amplitude grows like
// √(U − U_onset). The amplitude at 36 m/s (a stalled cycle, mean twist 2 deg below the steady
// one) is beyond the single-harmonic balance even with the rig's K22^C (-28%): see the report.
TEST_F(ClosedLoop, PredictionsWithTheFittedK22cMeetTheRigsRuns) {
    const auto s = series();
    const auto rec = SpecimenRepository(c_).cubicTorsionRecord(kDemoCampaignSpecimen);
    ASSERT_TRUE(rec);
    const RigComparison k = compareWithRig(c_, s.id, configOf(s));
    EXPECT_NEAR(radToDeg(k.rootAngleRad), 2.0, 1e-12);
    // The rig's bracket, from the runs themselves.
    double steady = 0, first = 0;
    for (const auto& r : RunRepository(c_).forSeries(s.id))
        if (r.status == lab::RunStatus::Complete && !r.flutterObserved && first == 0)
            steady = r.velocity;
        else if (r.flutterObserved && first == 0)
            first = r.velocity;
    EXPECT_EQ(k.lastSteadyVelocity, steady);
    EXPECT_EQ(k.firstOscillatingVelocity, first);
    EXPECT_EQ(first - steady, 1.0);

    const RigPrediction& p = k.predicted;
    EXPECT_EQ(p.cubicTorsion, rec->value);  // the stored fit, through --cubic / cubic_stiffening
    ASSERT_TRUE(p.onset);
    EXPECT_TRUE(p.onset->hopf);
    EXPECT_GT(p.onset->velocity, steady);
    EXPECT_LT(p.onset->velocity, first);
    ASSERT_EQ(p.runs.size(), 2u);
    for (const auto* m : {&k.predicted, &k.rigModel}) {
        SCOPED_TRACE(m == &k.predicted ? "fitted K22^C" : "rig's K22^C");
        for (const auto& r : m->runs) {
            SCOPED_TRACE("run at " + std::to_string(r.velocity) + " m/s");
            ASSERT_TRUE(r.frequencyAtRigAmplitudeHz && r.velocityAtRigAmplitude);
            EXPECT_NEAR(*r.frequencyAtRigAmplitudeHz, r.rigFrequencyHz, 0.03 * r.rigFrequencyHz);
            EXPECT_NEAR(*r.velocityAtRigAmplitude, r.velocity, 0.02 * r.velocity);
        }
        ASSERT_TRUE(m->runs[0].frequencyHz);
        EXPECT_NEAR(*m->runs[0].frequencyHz, m->runs[0].rigFrequencyHz,
                    0.05 * m->runs[0].rigFrequencyHz);
    }
    // A perfect calibration: both speeds' frequency within 5%, the 35 m/s amplitude within 15%.
    const RigPrediction& t = k.rigModel;
    EXPECT_NEAR(t.cubicTorsion, rigSetup(c_, kDemoCampaignSpecimen).cubicTorsion, 1e-9);
    ASSERT_TRUE(t.onset);
    EXPECT_GT(t.onset->velocity, steady);
    EXPECT_LT(t.onset->velocity, first);
    for (const auto& r : t.runs) {
        ASSERT_TRUE(r.frequencyHz && r.twistAmplitudeRad);
        EXPECT_NEAR(*r.frequencyHz, r.rigFrequencyHz, 0.05 * r.rigFrequencyHz);
    }
    EXPECT_NEAR(*t.runs[0].twistAmplitudeRad, t.runs[0].rigTwistAmplitudeRad,
                0.15 * t.runs[0].rigTwistAmplitudeRad);
}

// The fitted K22^C's uncertainty carried into the 35 m/s amplitude: the predictions with
// K22^C = fit ± 2 SE bracket the rig's amplitude (the lower one is at least as large).
TEST_F(ClosedLoop, TheRigsAmplitudeLiesWithinTheFitsTwoSigmaPredictions) {
    const auto s = series();
    const auto rec = *SpecimenRepository(c_).cubicTorsionRecord(kDemoCampaignSpecimen);
    auto amplitudeAt35 = [&](double k22c) {
        auto cfg = configOf(s);
        cfg.cubicTorsion = k22c;
        const auto r = compareWithRig(c_, s.id, cfg).predicted.runs.at(0);
        EXPECT_EQ(r.velocity, 35.0);
        return std::make_pair(r.twistAmplitudeRad.value_or(0), r.rigTwistAmplitudeRad);
    };
    const auto lo = amplitudeAt35(rec.value - 2 * rec.standardError);
    const auto hi = amplitudeAt35(rec.value + 2 * rec.standardError);
    EXPECT_GE(lo.first, lo.second) << radToDeg(lo.first) << " deg";
    EXPECT_LE(hi.first, hi.second) << radToDeg(hi.first) << " deg";
}

// Cubic stiffening end to end on W-0290 with its fitted K22^C: the stability boundary (the first
// instability and every branch started at an onset) and every LCO line from the Hopf onsets
// converge at 0, 1, 2, 5, 10 deg.
TEST_F(ClosedLoop, BoundaryOnsetsAndLinesConvergeWithTheFittedK22c) {
    const auto spec = *SpecimenRepository(c_).find(kDemoCampaignSpecimen);
    aeroelastic::AeroelasticConfig cfg;
    cfg.cubicStiffening = true;  // the stored K22^C
    const aeroelastic::AeroelasticModel m(spec, MaterialRepository(c_).library(), cfg);
    const std::vector<double> angles{0, degToRad(1.0), degToRad(2.0), degToRad(5.0),
                                     degToRad(10.0)};
    const auto b = aeroelastic::stabilityBoundary(m, angles);
    EXPECT_TRUE(b.status.converged) << b.status.reason;
    for (const auto& p : b.points) {
        SCOPED_TRACE(std::to_string(radToDeg(p.rootAngle)) + " deg");
        ASSERT_TRUE(p.first());
        for (const auto& br : p.branches)
            if (br.kind != aeroelastic::InstabilityKind::Divergence)
                EXPECT_TRUE(br.status.converged) << br.origin << ": " << br.status.reason;
        for (const auto& l : aeroelastic::lcoLinesFromOnsets(m, p.rootAngle)) {
            EXPECT_TRUE(l.status.converged) << l.status.reason;
            for (const auto& pt : l.points) EXPECT_TRUE(pt.status.converged);
        }
    }
}
