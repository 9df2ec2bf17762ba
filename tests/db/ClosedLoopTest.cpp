// The closed loop on the simulated rig (docs/calibration.md §9, "Closed loop"): the demo
// campaign's K22^C fitted to its static tests recovers the rig's, the rig's records are settled,
// and the predictions with the fitted K22^C (the series' model options) meet the rig's runs.
// The rig's figures are recomputed here from the stored bridge records by a fit of this file's
// own (mean crossings for the frequency, linear least squares for the amplitude), not by the
// reduction under test.
#include "TestDb.h"
#include "core/calibration/AeroelasticResponse.h"
#include "core/calibration/StiffnessCorrelation.h"
#include "core/common/Units.h"
#include "core/io/Json.h"
#include "core/lab/LabStaticTest.h"
#include "core/laminate/Material.h"
#include "db/Acquisition.h"
#include "db/Database.h"
#include "db/DemoDatabase.h"
#include "db/MaterialRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <memory>
#include <optional>
#include <string>
#include <vector>

using namespace flutter;
using namespace flutter::db;
using units::degToRad;
using units::radToDeg;

namespace {

// One demo database for the whole file (built in about 6 s of CPU).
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

// The series' own model options (the demo's: cubic stiffening, 2 modes, 3 harmonics by AFT).
aeroelastic::AeroelasticConfig configOf(const lab::TestSeries& s) {
    const Json o = Json::parse(s.modelOptionsJson);
    aeroelastic::AeroelasticConfig c;
    c.modes = static_cast<int>(o.at("modes").asNumber());
    c.cubicStiffening = o.at("cubic_stiffening").asBool();
    return c;
}
aeroelastic::HbSettings hbOf(const lab::TestSeries& s) {
    const Json o = Json::parse(s.modelOptionsJson);
    aeroelastic::HbSettings h;
    h.harmonics = static_cast<int>(o.at("harmonics").asNumber());
    h.method = aeroelastic::hbMethodFromName(o.at("hb").asString());
    return h;
}

// The specimen's linear Ritz model with `modes` modes (the fit's and the prediction's basis).
structure::StructuralModel linearModel(Connection& c, const std::string& code, int modes) {
    structure::StructuralOptions so;
    so.modes = modes;
    auto m = structure::buildStructuralModel(*SpecimenRepository(c).find(code),
                                             MaterialRepository(c).library(), so);
    m.cubicTorsion = 0;
    return m;
}

// The demo specimen's static tests (as stored) with their twists replaced by the rig's noise-free
// truth: the 5-mode Ritz static model with the rig's K22^C at each point's loads.
std::vector<calibration::StaticReading> noiseFreeRigPoints(Connection& c, const std::string& code) {
    const RigSetup rig = rigSetup(c, code);
    auto pts =
        calibration::toStaticReadings(StaticTestRepository(c).forSpecimen(code), rig.model.chord)
            .points;
    for (auto& p : pts) {
        const auto s = calibration::predictStaticPoint(rig.model, rig.cubicTorsion, p);
        p.tipDeflectionM = s.tipDeflection;
        p.tipTwistRad = s.tipTwist;
    }
    return pts;
}

}  // namespace

// The fit's model is the rig's static model: on the rig's noise-free points the 5-mode fit
// returns the rig's K22^C (10^-6: the Newton and Levenberg–Marquardt tolerances), so loads,
// twist kinematics (exact atan of the edge pointers) and Gauss rule agree between the rig's
// static tests and the fit; a bias of the campaign's fit can only come from the ruler noise.
TEST_F(ClosedLoop, NoiseFreeRigPointsGiveTheRigsK22cInItsOwnFiveModeBasis) {
    const RigSetup rig = rigSetup(c_, kDemoCampaignSpecimen);
    ASSERT_EQ(rig.model.size(), 5);
    const auto f =
        calibration::correlateStiffness(rig.model, noiseFreeRigPoints(c_, kDemoCampaignSpecimen));
    ASSERT_TRUE(f.status.converged) << f.status.reason;
    EXPECT_NEAR(f.cubicTorsion, rig.cubicTorsion, 1e-6 * rig.cubicTorsion);
}

// K22^C multiplies the cube of the first torsion coordinate; with 5 modes the second torsion
// mode carries part of the tip twist, so the 2-mode model needs another K22^C for the same
// static moment-twist curve (about half on W-0290). The value stored with the specimen must be
// the one of the prediction's basis (k22c_modes = the series' modes), and the rig's 2-mode time
// marching must use the K22^C of that basis that reproduces its own noise-free static tests.
TEST_F(ClosedLoop, StoredAndRigK22cBelongToThePredictionsModeBasis) {
    const auto s = series();
    const auto cfg = configOf(s);
    const auto rec = SpecimenRepository(c_).cubicTorsionRecord(kDemoCampaignSpecimen);
    ASSERT_TRUE(rec);
    EXPECT_EQ(rec->modes, cfg.modes);
    const auto twoMode =
        calibration::correlateStiffness(linearModel(c_, kDemoCampaignSpecimen, cfg.modes),
                                        noiseFreeRigPoints(c_, kDemoCampaignSpecimen));
    ASSERT_TRUE(twoMode.status.converged);
    const double k5 = rigSetup(c_, kDemoCampaignSpecimen).cubicTorsion;
    EXPECT_LT(twoMode.cubicTorsion, 0.6 * k5);  // the basis matters: not the 5-mode number
    EXPECT_GT(twoMode.cubicTorsion, 0.4 * k5);
    EXPECT_NEAR(rigCubicTorsion(c_, kDemoCampaignSpecimen, cfg.modes), twoMode.cubicTorsion,
                1e-6 * twoMode.cubicTorsion);
    EXPECT_NEAR(rigCubicTorsion(c_, kDemoCampaignSpecimen, 5), k5, 1e-12 * k5);
    const RigComparison k = compareWithRig(c_, s.id, cfg);
    EXPECT_NEAR(k.rigModel.cubicTorsion, twoMode.cubicTorsion, 1e-6 * twoMode.cubicTorsion);
}

// The fit's scatter is the ruler noise's: over 20 seeds of the campaign's static tests (the
// demo's loads) the 2-mode fits' z = (fit − rig's 2-mode K22^C)/SE have a mean within 3/√20
// of 0 (no bias) and an RMS within 3 standard deviations (1/√40) of 1 (the SE is right).
TEST(ClosedLoopFit, ScatterOverSeedsIsWhatItsStandardErrorSays) {
    dbtest::TempFile file("closed-loop-seeds");
    Database db(file.path);
    Connection& c = db.connection();
    for (const auto& m : laminate::MaterialLibrary::bundled().plies)
        MaterialRepository(c).insert(m);
    for (const auto& m : laminate::MaterialLibrary::bundled().isotropic)
        MaterialRepository(c).insert(m);
    for (const auto& sp : structure::bundledSpecimens()) SpecimenRepository(c).insert(sp);
    const std::string code = kDemoCampaignSpecimen;
    const int modes = 2;
    const auto lin = linearModel(c, code, modes);
    const double truth = rigCubicTorsion(c, code, modes);
    const int n = 20;
    double sum = 0, sum2 = 0;
    for (int seed = 1; seed <= n; ++seed) {
        const auto t = simulateStaticTests(c, code, seed, seed);
        const auto pts = calibration::toStaticReadings(
            std::vector<lab::StaticTest>{t.force, t.moment}, lin.chord);
        const auto f = calibration::correlateStiffness(lin, pts.points);
        ASSERT_TRUE(f.status.converged) << "seed " << seed;
        const double z = (f.cubicTorsion - truth) / f.cubicTorsionSE;
        sum += z;
        sum2 += z * z;
    }
    EXPECT_LT(std::abs(sum / n), 3 / std::sqrt(double(n)));
    EXPECT_NEAR(std::sqrt(sum2 / n), 1.0, 3 / std::sqrt(2.0 * n));
}

// The fit of K22^C to the campaign's static tests (a force test and kDemoCoupleTests couple
// tests), in the series' 2-mode basis, recovers the rig's "true" K22^C of that basis within 2.5
// standard errors (the demo's ruler noise draws −0.8 SE), with an SE of at most 0.85% (n couple
// tests, each twisting the tip to about 13 deg, leave about 3.9%/√n: 0.8% with 24), and is
// stored with the specimen and its modes.
TEST_F(ClosedLoop, FittedK22cRecoversTheRigsAndIsStoredWithTheSpecimen) {
    const double truth = rigCubicTorsion(c_, kDemoCampaignSpecimen, 2);
    const auto rec = SpecimenRepository(c_).cubicTorsionRecord(kDemoCampaignSpecimen);
    ASSERT_TRUE(rec);
    EXPECT_LT(std::abs(rec->value - truth), 2.5 * rec->standardError)
        << rec->value << " +- " << rec->standardError << " against " << truth;
    EXPECT_LT(rec->standardError, 0.0085 * truth);
    EXPECT_EQ(rec->staticTests.size(), 1u + kDemoCoupleTests);
    EXPECT_EQ(rec->modes, 2);
    EXPECT_EQ(SpecimenRepository(c_).find(kDemoCampaignSpecimen)->cubicTorsionStiffness,
              rec->value);
    const auto s = series();
    EXPECT_EQ(Json::parse(s.modelOptionsJson),
              Json::parse(R"({"cubic_stiffening":true,"harmonics":3,"hb":"aft","modes":2})"));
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
    EXPECT_EQ(couples, kDemoCoupleTests);
}

// Settled records: over each oscillating run's record the first and second halves give the same
// frequency (0.3%) and amplitude (1.5%: the halves are 75 samples, the output noise 2e-4 V on a
// torsion amplitude of 0.16 V at 35.5 m/s), and the whole record the reduction's figures.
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
    EXPECT_EQ(oscillating, 2);  // 35.5 and 36 m/s
}

// The predictions with the series' model options (cubic stiffening with the fitted K22^C, 3
// harmonics by AFT) against the rig: the onset lies between the rig's last steady and first
// oscillating run; at both oscillating speeds the frequency within 5% (−0.3%, −0.9%) and at the
// rig's amplitudes within 3%, the speed of the predicted cycle of the rig's amplitude within 2%;
// the tip-twist amplitude at both speeds within 15% (+4.5%, +7.1%: the amplitude is
// ill-conditioned in K22^C, about −6% per +1% at 35.5 m/s and −7.5% at 36, and the fit is 0.7%
// low, −0.8 SE; docs/calibration.md §9). The rig's own K22^C of the 2-mode basis (a perfect
// calibration) gives both amplitudes within 2% and both frequencies within 0.5%: the balance is
// right, the calibration's noise is what is left. (With the thesis' one harmonic the 36 m/s
// cycle is 17% short even with the rig's K22^C.)
TEST_F(ClosedLoop, PredictionsWithTheFittedK22cMeetTheRigsRuns) {
    const auto s = series();
    const auto rec = SpecimenRepository(c_).cubicTorsionRecord(kDemoCampaignSpecimen);
    ASSERT_TRUE(rec);
    const RigComparison k = compareWithRig(c_, s.id, configOf(s), {}, hbOf(s));
    EXPECT_NEAR(radToDeg(k.rootAngleRad), 2.0, 1e-12);
    // The rig's bracket, from the runs themselves.
    double steady = 0, first = 0;
    for (const auto& r : RunRepository(c_).forSeries(s.id)) {
        if (r.status == lab::RunStatus::Complete && !r.flutterObserved && first == 0)
            steady = r.velocity;
        else if (r.flutterObserved && first == 0)
            first = r.velocity;
    }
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
            ASSERT_TRUE(r.frequencyHz && r.twistAmplitudeRad);
            EXPECT_NEAR(*r.frequencyHz, r.rigFrequencyHz, 0.05 * r.rigFrequencyHz);
        }
    }
    for (const auto& r : p.runs) {
        SCOPED_TRACE("fitted K22^C, run at " + std::to_string(r.velocity) + " m/s");
        EXPECT_NEAR(*r.twistAmplitudeRad, r.rigTwistAmplitudeRad, 0.15 * r.rigTwistAmplitudeRad);
    }
    // A perfect calibration: both amplitudes within 2%, both frequencies within 0.5%.
    const RigPrediction& t = k.rigModel;
    EXPECT_EQ(t.cubicTorsion, rigCubicTorsion(c_, kDemoCampaignSpecimen, 2));
    ASSERT_TRUE(t.onset);
    EXPECT_GT(t.onset->velocity, steady);
    EXPECT_LT(t.onset->velocity, first);
    for (const auto& r : t.runs) {
        SCOPED_TRACE("rig's K22^C, run at " + std::to_string(r.velocity) + " m/s");
        EXPECT_NEAR(*r.frequencyHz, r.rigFrequencyHz, 0.005 * r.rigFrequencyHz);
        EXPECT_NEAR(*r.twistAmplitudeRad, r.rigTwistAmplitudeRad, 0.02 * r.rigTwistAmplitudeRad);
    }
}

// The closed loop run backwards at 35.5 m/s: the K22^C at which the predicted amplitude (the
// series' 3 harmonics by AFT) equals the rig's (bisection over the fit ± 4 SE; the amplitude
// falls as K22^C rises) is the rig's 2-mode K22^C within 0.5%: the line is right, and the
// amplitude's sensitivity to K22^C (−6% per +1%) is what the fit's noise costs.
TEST_F(ClosedLoop, TheRigsAmplitudeImpliesTheRigsK22c) {
    const auto s = series();
    const auto rec = *SpecimenRepository(c_).cubicTorsionRecord(kDemoCampaignSpecimen);
    auto excessAt355 = [&](double k22c) {
        auto cfg = configOf(s);
        cfg.cubicTorsion = k22c;
        const auto r = compareWithRig(c_, s.id, cfg, {}, hbOf(s)).predicted.runs.at(0);
        EXPECT_EQ(r.velocity, 35.5);
        return r.twistAmplitudeRad.value_or(0) - r.rigTwistAmplitudeRad;
    };
    double lo = rec.value - 4 * rec.standardError, hi = rec.value + 4 * rec.standardError;
    ASSERT_GT(excessAt355(lo), 0);
    ASSERT_LT(excessAt355(hi), 0);
    for (int i = 0; i < 10; ++i) {
        const double mid = 0.5 * (lo + hi);
        (excessAt355(mid) > 0 ? lo : hi) = mid;
    }
    const double truth = rigCubicTorsion(c_, kDemoCampaignSpecimen, 2);
    EXPECT_NEAR(0.5 * (lo + hi), truth, 0.005 * truth) << 0.5 * (lo + hi);
}

// Second method for the prediction with the fitted K22^C: the time marching of that same model
// (the rig's response model, started and settled as the rig's runs) at the rig's oscillating
// speeds gives the harmonic-balance line's (3 harmonics, AFT) frequency within 0.5% and its
// first-harmonic tip-twist amplitude within 2% (the same least-squares sine fit as the
// reduction's). So what the amplitude misses at 36 m/s is the calibration's (the K22^C fit's
// noise), not the balance's.
TEST_F(ClosedLoop, TimeMarchingWithTheFittedK22cConfirmsItsHarmonicBalanceLine) {
    const auto s = series();
    const auto cfg = configOf(s);
    const RigComparison k = compareWithRig(c_, s.id, cfg, {}, hbOf(s));
    auto full = cfg;
    full.cubicTorsion = k.predicted.cubicTorsion;
    full.gaussPoints = demoCampaignSeries().gaussPoints;
    const auto model = std::make_shared<aeroelastic::AeroelasticModel>(
        *SpecimenRepository(c_).find(kDemoCampaignSpecimen), MaterialRepository(c_).library(),
        full);
    calibration::AeroelasticResponseOptions ao;
    ao.settleS = demoCampaignSeries().settleS;
    ao.march.stepsPerSecond = demoCampaignSeries().stepsPerSecond;
    const auto response = calibration::aeroelasticResponse(model, ao);
    ASSERT_EQ(k.predicted.runs.size(), 2u);
    for (const auto& r : k.predicted.runs) {
        SCOPED_TRACE("run at " + std::to_string(r.velocity) + " m/s");
        ASSERT_TRUE(r.frequencyHz && r.twistAmplitudeRad);
        const double fs = 2000;
        const auto m = response(r.velocity, k.rootAngleRad, 0.6, fs);
        ASSERT_TRUE(m.converged) << m.message;
        const Sine w = fitSine(m.tipTwistRad, fs);
        EXPECT_NEAR(w.frequencyHz, *r.frequencyHz, 0.005 * *r.frequencyHz);
        EXPECT_NEAR(w.amplitude, *r.twistAmplitudeRad, 0.02 * *r.twistAmplitudeRad);
    }
}

// Cubic stiffening end to end on W-0290 with its fitted K22^C: the stability boundary (the first
// instability and every branch started at an onset) and every LCO line from the Hopf onsets
// converge at 0, 1, 2, 5, 10 deg. The boundary the GUI plots for the demo series (root angles 1
// and 2 deg, the series' harmonic balance) is never empty: the first instability at both angles,
// and the branch continued from the U-g point reaches both too (it once stopped at 0 deg when
// asked for 1 deg), each at or above the first instability (0.5%).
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
        for (const auto& br : p.branches) {
            if (br.kind != aeroelastic::InstabilityKind::Divergence) {
                EXPECT_TRUE(br.status.converged) << br.origin << ": " << br.status.reason;
            }
        }
        for (const auto& l : aeroelastic::lcoLinesFromOnsets(m, p.rootAngle)) {
            EXPECT_TRUE(l.status.converged) << l.status.reason;
            for (const auto& pt : l.points) EXPECT_TRUE(pt.status.converged);
        }
    }
    aeroelastic::StabilityBoundaryOptions gui;
    gui.continued.hb = hbOf(series());
    const auto g = aeroelastic::stabilityBoundary(m, {degToRad(1.0), degToRad(2.0)}, gui);
    EXPECT_TRUE(g.status.converged) << g.status.reason;
    EXPECT_TRUE(g.continued.status.converged) << g.continued.status.reason;
    ASSERT_EQ(g.points.size(), 2u);
    ASSERT_EQ(g.continued.points.size(), 2u);
    for (size_t i = 0; i < 2; ++i) {
        SCOPED_TRACE(std::to_string(radToDeg(g.points[i].rootAngle)) + " deg");
        ASSERT_TRUE(g.points[i].first());
        EXPECT_FALSE(g.points[i].branches.empty());
        EXPECT_GE(g.continued.points[i].velocity, (1 - 0.005) * g.points[i].first()->velocity);
    }
}

// The branch continued from the zero-root-angle U-g point reaches 10° (every degree from 0°)
// with the rig's own K22^C (1.4639e5 N/m³ in 2 modes, inside the window 1.4630e5–1.4642e5 where
// the onset restart's direct Newton start used to stop at the stall break's kink: "stopped at
// root angle 0 deg") and with the fitted one, by the thesis' one harmonic and by the series' 3
// harmonics (AFT). Second method: each point from 1° on lies at or above that angle's first
// instability (0.5%: the onsets' 0.01 m/s bracket and the 0.05° cycle's amplitude), and at 0° it
// is the U-g flutter point (K22^C acts on the twist cubed: nil on a 0.05° cycle, 0.1%).
TEST_F(ClosedLoop, ContinuedBoundaryReachesTenDegreesWithTheRigsAndTheFittedK22c) {
    const auto spec = *SpecimenRepository(c_).find(kDemoCampaignSpecimen);
    std::vector<double> angles;
    for (int d = 0; d <= 10; ++d) angles.push_back(degToRad(d));
    struct Case {
        std::string name;
        std::optional<double> k22c;  // empty: the stored (fitted) value
        aeroelastic::HbSettings hb;
    };
    const double rig = rigCubicTorsion(c_, kDemoCampaignSpecimen, 2);
    EXPECT_NEAR(rig, 1.4639e5, 0.0001e5);  // the window this test is about
    const std::vector<Case> cases{{"rig's K22^C, 1 harmonic", rig, {}},
                                  {"rig's K22^C, series' HB", rig, hbOf(series())},
                                  {"fitted K22^C, series' HB", std::nullopt, hbOf(series())}};
    for (const auto& cs : cases) {
        SCOPED_TRACE(cs.name);
        aeroelastic::AeroelasticConfig cfg;
        cfg.cubicStiffening = true;
        cfg.cubicTorsion = cs.k22c;
        const aeroelastic::AeroelasticModel m(spec, MaterialRepository(c_).library(), cfg);
        aeroelastic::StabilityBoundaryOptions o;
        o.continued.hb = cs.hb;
        const auto b = aeroelastic::stabilityBoundary(m, angles, o);
        const auto& c = b.continued;
        EXPECT_TRUE(c.status.converged) << c.status.reason;
        ASSERT_EQ(c.points.size(), angles.size()) << c.status.reason;
        ASSERT_EQ(b.points.size(), angles.size());
        ASSERT_FALSE(c.ug.flutter.empty());
        EXPECT_NEAR(c.points[0].velocity, c.ug.flutter.front().velocity,
                    0.001 * c.ug.flutter.front().velocity);
        for (size_t i = 1; i < angles.size(); ++i) {
            SCOPED_TRACE(std::to_string(i) + " deg");
            EXPECT_NEAR(c.points[i].rootAngle, angles[i], 1e-12);
            ASSERT_TRUE(b.points[i].first());
            EXPECT_GE(c.points[i].velocity, (1 - 0.005) * b.points[i].first()->velocity);
        }
    }
}

// The fix holds for other draws of the ruler noise, not only the demo's: five more campaigns'
// static tests (the demo's plan, seeds 2..6: disjoint noise) each give a 2-mode K22^C within 3 of
// its standard errors of the rig's and an SE of at most 0.9%, and with each the predicted cycle at
// the rig's oscillating speeds meets the rig's amplitude within 15% and frequency within 5%, with
// the onset between the rig's last steady and first oscillating run. (Over these seeds the fits
// lie within 1.2% of the rig's, the amplitudes at 36 m/s within 9.4%. With four couple tests, an
// SE of 2%, one draw in five missed 15% by far: K22^C −1.8%, amplitude at 36 m/s +22%.)
TEST_F(ClosedLoop, FittedK22cMeetsTheRigForOtherSeedsOfTheRulerNoise) {
    const auto s = series();
    const std::string code = kDemoCampaignSpecimen;
    const double truth = rigCubicTorsion(c_, code, 2);
    for (unsigned seed = 2; seed <= 6; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        dbtest::TempFile file("closed-loop-seed-" + std::to_string(seed));
        Database db(file.path);
        Connection& c = db.connection();
        for (const auto& m : laminate::MaterialLibrary::bundled().plies)
            MaterialRepository(c).insert(m);
        for (const auto& m : laminate::MaterialLibrary::bundled().isotropic)
            MaterialRepository(c).insert(m);
        for (const auto& sp : structure::bundledSpecimens()) SpecimenRepository(c).insert(sp);
        const auto st = simulateCampaignStatics(c, code, kDemoCoupleTests, seed);
        const auto lin = linearModel(c, code, 2);
        const auto f = calibration::correlateStiffness(
            lin, calibration::toStaticReadings(StaticTestRepository(c).forSpecimen(code), lin.chord)
                     .points);
        ASSERT_TRUE(f.status.converged) << f.status.reason;
        EXPECT_EQ(st.testIds.size(), 1u + kDemoCoupleTests);
        EXPECT_LT(std::abs(f.cubicTorsion - truth), 3 * f.cubicTorsionSE) << f.cubicTorsion;
        EXPECT_LT(f.cubicTorsionSE, 0.009 * truth);
        auto cfg = configOf(s);
        cfg.cubicTorsion = f.cubicTorsion;
        const RigComparison k = compareWithRig(c_, s.id, cfg, {}, hbOf(s));
        ASSERT_TRUE(k.predicted.onset);
        EXPECT_GT(k.predicted.onset->velocity, k.lastSteadyVelocity);
        EXPECT_LT(k.predicted.onset->velocity, k.firstOscillatingVelocity);
        ASSERT_EQ(k.predicted.runs.size(), 2u);
        for (const auto& r : k.predicted.runs) {
            SCOPED_TRACE("run at " + std::to_string(r.velocity) + " m/s");
            ASSERT_TRUE(r.frequencyHz && r.twistAmplitudeRad);
            EXPECT_NEAR(*r.frequencyHz, r.rigFrequencyHz, 0.05 * r.rigFrequencyHz);
            EXPECT_NEAR(*r.twistAmplitudeRad, r.rigTwistAmplitudeRad,
                        0.15 * r.rigTwistAmplitudeRad);
        }
    }
}

// The rig's records no longer drift: the rig's own time marching (its 2-mode K22^C, started as
// its runs) settled twice as long (8 s instead of 4) gives each oscillating run's frequency
// within 0.3% and tip-twist amplitude within 1.5% of the stored record's (the bounds of the
// halves' comparison above), so neither figure is still moving after the rig's settling.
TEST_F(ClosedLoop, RigRecordsDoNotDriftWhenSettledTwiceAsLong) {
    const auto s = series();
    auto cfg = configOf(s);
    cfg.cubicTorsion = rigCubicTorsion(c_, kDemoCampaignSpecimen, cfg.modes);
    cfg.gaussPoints = demoCampaignSeries().gaussPoints;
    const auto model = std::make_shared<aeroelastic::AeroelasticModel>(
        *SpecimenRepository(c_).find(kDemoCampaignSpecimen), MaterialRepository(c_).library(), cfg);
    calibration::AeroelasticResponseOptions ao;
    ao.settleS = 2 * demoCampaignSeries().settleS;
    ao.march.stepsPerSecond = demoCampaignSeries().stepsPerSecond;
    const auto response = calibration::aeroelasticResponse(model, ao);
    int oscillating = 0;
    for (const auto& r : RunRepository(c_).forSeries(s.id)) {
        if (!r.flutterObserved) continue;
        ++oscillating;
        SCOPED_TRACE("run at " + std::to_string(r.velocity) + " m/s");
        ASSERT_TRUE(r.frequency && r.tipTwistAmplitude);
        const double fs = 2000;
        const auto m = response(r.velocity, r.rootAngle, demoCampaignSeries().durationS, fs);
        ASSERT_TRUE(m.converged) << m.message;
        const Sine w = fitSine(m.tipTwistRad, fs);
        EXPECT_NEAR(w.frequencyHz, *r.frequency, 0.003 * *r.frequency);
        EXPECT_NEAR(w.amplitude, *r.tipTwistAmplitude, 0.015 * *r.tipTwistAmplitude);
    }
    EXPECT_EQ(oscillating, 2);
}
