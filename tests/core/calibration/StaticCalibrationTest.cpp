#include "core/calibration/StaticCalibration.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/numerics/StudentT.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace flutter;
using namespace flutter::calibration;

namespace {
// A static test: bending loads (w varied, theta ~ 0) then torsion moments (theta varied),
// outputs y = offset + S x (+ noise).
StaticReadings makeTest(const Eigen::Matrix2d& S, const Eigen::Vector2d& off, double sigma,
                        unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0, sigma);
    StaticReadings t;
    t.specimenCode = "W-0290";
    for (int i = 0; i < 8; ++i) {
        StaticReading p;
        p.tipDeflectionM = 0.004 * i;
        p.tipTwistRad = 0.0005 * (i % 3);  // small twist under bending loads
        t.points.push_back(p);
    }
    for (int i = 1; i <= 8; ++i) {
        StaticReading p;
        p.tipDeflectionM = 0.001 * (i % 2);
        p.tipTwistRad = 0.01 * i;
        t.points.push_back(p);
    }
    for (auto& p : t.points) {
        Eigen::Vector2d y = off + S * Eigen::Vector2d(p.tipDeflectionM, p.tipTwistRad);
        p.bendingOutput = y(0) + noise(rng);
        p.torsionOutput = y(1) + noise(rng);
    }
    return t;
}
}  // namespace

TEST(StaticCalibration, ExactDataRecoverLinesAndMatrix) {
    Eigen::Matrix2d S;
    S << 50.0, 2.0, -1.5, 12.0;  // V/m, V/rad
    const Eigen::Vector2d off(0.02, -0.01);
    StaticReadings t = makeTest(S, off, 0.0, 1);
    S(0, 1) = 0;  // the uncoupled lines must then be exact too
    S(1, 0) = 0;
    StaticReadings u = makeTest(S, off, 0.0, 1);
    CalibrationFit f = fitStaticCalibration(u);
    EXPECT_NEAR(f.bending.line.slope, 50.0, 1e-10);
    EXPECT_NEAR(f.torsion.line.slope, 12.0, 1e-10);
    EXPECT_NEAR(f.bending.line.intercept, 0.02, 1e-12);
    EXPECT_FALSE(f.coupled.has_value());

    StaticCalibrationOptions opt;
    opt.crossCoupled = true;
    CalibrationFit g = fitStaticCalibration(t, opt);
    ASSERT_TRUE(g.coupled.has_value());
    Eigen::Matrix2d S0;
    S0 << 50.0, 2.0, -1.5, 12.0;
    EXPECT_LT((g.coupled->sensitivity - S0).norm(), 1e-9);
    EXPECT_LT((g.coupled->offset - off).norm(), 1e-12);
    // A reading converts back to the deflection and twist that produced it.
    const Eigen::Vector2d x(0.013, 0.042);
    const Eigen::Vector2d y = off + S0 * x;
    ConvertedReading r = convertReading(g, y(0), y(1));
    EXPECT_TRUE(r.coupled);
    EXPECT_NEAR(r.tipDeflectionM.estimate, x(0), 1e-12);
    EXPECT_NEAR(r.tipTwistRad.estimate, x(1), 1e-12);
    ConvertedReading z = convertZeroedReading(g, (S0 * x)(0), (S0 * x)(1));
    EXPECT_NEAR(z.tipTwistRad.estimate, x(1), 1e-12);
}

// With coupling, the coupled matrix removes the bias the separate lines leave.
TEST(StaticCalibration, CoupledMatrixRemovesCrossTalkBias) {
    Eigen::Matrix2d S;
    S << 50.0, 5.0, 0.0, 12.0;
    StaticCalibrationOptions opt;
    opt.crossCoupled = true;
    CalibrationFit f = fitStaticCalibration(makeTest(S, Eigen::Vector2d::Zero(), 1e-4, 3), opt);
    const Eigen::Vector2d x(0.0, 0.05);  // pure twist
    const Eigen::Vector2d y = S * x;
    EXPECT_NEAR(convertReading(f, y(0), y(1)).tipDeflectionM.estimate, 0.0, 1e-5);
    EXPECT_GT(std::fabs(convertReading(f, y(0), y(1), 0.95, 1, false).tipDeflectionM.estimate),
              1e-3);
}

// Second method for the coupled interval: when the design's twist column is orthogonal to the
// constant and deflection columns and S is diagonal, the coupled linearised interval equals the
// single-line delta-method interval t' s/|b| sqrt(1/m + 1/n + (x0 - x_bar)^2/Sxx) with n - 3 dof.
TEST(StaticCalibration, CoupledIntervalReducesToLineIntervalForOrthogonalDesign) {
    StaticReadings t;
    const double w[] = {0, 1, 2, 3, 0, 1, 2, 3}, th[] = {-1, 1, -1, 1, 1, -1, 1, -1};
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0, 0.01);
    for (int i = 0; i < 8; ++i) {
        StaticReading p;
        p.tipDeflectionM = 0.01 * w[i];
        p.tipTwistRad = 0.02 * th[i];
        p.bendingOutput = 40 * p.tipDeflectionM + noise(rng);
        p.torsionOutput = 10 * p.tipTwistRad + noise(rng);
        t.points.push_back(p);
    }
    StaticCalibrationOptions opt;
    opt.crossCoupled = true;
    CalibrationFit f = fitStaticCalibration(t, opt);
    const CoupledCalibration& c = *f.coupled;
    ConvertedReading r = convertReading(f, 0.8, 0.1, 0.95, 2);
    const double x0 = r.tipDeflectionM.estimate, th0 = r.tipTwistRad.estimate;
    const double tq = stats::studentTQuantile(0.975, 5);
    const double mw = 0.015, sww = 4 * 0.0001 * (2.25 + 0.25 + 0.25 + 2.25) / 2, stt = 8 * 0.0004;
    const double lever = 1.0 / 8 + (x0 - mw) * (x0 - mw) / sww + th0 * th0 / stt;
    // S is not exactly diagonal (noise), so compare with the first-order expression to 1%.
    const double hw =
        tq * c.residualSE(0) / std::fabs(c.sensitivity(0, 0)) * std::sqrt(0.5 + lever);
    EXPECT_NEAR(r.tipDeflectionM.upper - x0, hw, 0.01 * hw);
    EXPECT_NEAR(c.designInverse(1, 1), 1.0 / sww, 1e-9 / sww);
}

TEST(StaticCalibration, OscillationPhasorsConvertBack) {
    Eigen::Matrix2d S;
    S << 50.0, 4.0, -2.0, 12.0;
    StaticCalibrationOptions opt;
    opt.crossCoupled = true;
    CalibrationFit f = fitStaticCalibration(makeTest(S, Eigen::Vector2d::Zero(), 0.0, 1), opt);
    // tip motion: w = 5 mm at phase 0, theta = 0.02 rad leading by 60 degrees
    using C = std::complex<double>;
    const C w = std::polar(0.005, 0.0), th = std::polar(0.02, units::kPi / 3);
    const C yb = S(0, 0) * w + S(0, 1) * th, yt = S(1, 0) * w + S(1, 1) * th;
    PhysicalOscillation o =
        convertOscillation(f, std::abs(yb), std::arg(yb), std::abs(yt), std::arg(yt));
    EXPECT_NEAR(o.tipDeflectionAmplitudeM, 0.005, 1e-12);
    EXPECT_NEAR(o.tipDeflectionPhaseRad, 0.0, 1e-9);
    EXPECT_NEAR(o.tipTwistAmplitudeRad, 0.02, 1e-12);
    EXPECT_NEAR(o.tipTwistPhaseRad, units::kPi / 3, 1e-9);
    // Uncoupled with a negative slope: the phase turns by 180 degrees.
    CalibrationFit g = f;
    g.torsion.line.slope = -10.0;
    PhysicalOscillation u = convertOscillation(g, 1.0, 0.0, 1.0, 0.0, false);
    EXPECT_NEAR(u.tipTwistAmplitudeRad, 0.1, 1e-15);
    EXPECT_NEAR(std::fabs(u.tipTwistPhaseRad), units::kPi, 1e-12);
}

TEST(StaticCalibration, FlagsPointsAndRejectsDegenerateCoupledDesign) {
    Eigen::Matrix2d S;
    S << 50.0, 0.0, 0.0, 12.0;
    StaticReadings t = makeTest(S, Eigen::Vector2d::Zero(), 1e-3, 9);
    t.points[3].bendingOutput += 0.05;
    CalibrationFit f = fitStaticCalibration(t);
    ASSERT_EQ(f.bending.flaggedPoints.size(), 1u);
    EXPECT_EQ(f.bending.flaggedPoints[0], 3);
    EXPECT_EQ(f.bending.studentizedResiduals.size(), t.points.size());
    // twist never varied -> the coupled design is rank-deficient
    for (auto& p : t.points) p.tipTwistRad = 0;
    StaticCalibrationOptions opt;
    opt.crossCoupled = true;
    try {
        fitStaticCalibration(t, opt);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("tip_twist"), std::string::npos) << e.what();
    }
    t.points.resize(2);
    EXPECT_THROW(fitStaticCalibration(t), InputError);
}
