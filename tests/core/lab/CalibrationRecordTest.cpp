// A calibration fit as the lab's stored calibration versions and back (the classical inverse
// with its delta-method standard errors).
#include "core/lab/CalibrationRecord.h"

#include "LabTestSupport.h"
#include "core/calibration/SimulatedRig.h"
#include "core/calibration/StaticCalibration.h"
#include "core/lab/LabStaticTest.h"
#include "core/laminate/Material.h"
#include "core/structure/Specimen.h"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

using namespace flutter;
using namespace flutter::calibration;
using flutter::labtest::expectRefused;

namespace {
structure::StructuralModel model() {
    structure::StructuralOptions o;
    o.modes = 5;
    return structure::buildStructuralModel(structure::bundledSpecimen("W-0290"),
                                           laminate::MaterialLibrary::bundled(), o);
}
StaticReadings pooled(const structure::StructuralModel& m, unsigned seed) {
    const SimulatedInstrument ins = defaultInstrument(m.length, m.laminate.thickness);
    StaticRigOptions o;
    o.seed = seed;
    o.stepsEachWay = 10;
    return toStaticReadings({simulateForceTest(m, ins, o), simulateMomentTest(m, ins, o)}, m.chord);
}
// Readings on exact lines: bending output 0.3 + 40 w, torsion output −0.05 + 2.5 θ.
StaticReadings exactLines() {
    StaticReadings t;
    t.specimenCode = "X";
    for (int k = -3; k <= 5; ++k) {
        const double w = 0.002 * k, th = 0.01 * k * k - 0.02;
        t.points.push_back({0, 0, w, th, 0.3 + 40 * w, -0.05 + 2.5 * th});
    }
    return t;
}
// The slope and intercept standard errors of the records over N seeded noisy fits, against
// the scatter of the stored slope and intercept themselves.
struct Scatter {
    double slopeSd, interceptSd, slopeSe, interceptSe;
};
Scatter monteCarlo(int N) {
    std::mt19937_64 rng(42);
    std::normal_distribution<double> n01(0, 1);
    const std::vector<double> x{-3, -2, -1, 0, 1, 2, 3, 4, 5, 6};
    double s1 = 0, s2 = 0, i1 = 0, i2 = 0, seS = 0, seI = 0;
    for (int k = 0; k < N; ++k) {
        StaticReadings t;
        t.specimenCode = "X";
        for (double xi : x)
            t.points.push_back(
                {0, 0, xi, xi, 0.5 + 2 * xi + 0.2 * n01(rng), 1 + xi + 0.1 * n01(rng)});
        const auto rec = toCalibrationRecords(fitStaticCalibration(t), t);
        s1 += rec.bending.slope, s2 += rec.bending.slope * rec.bending.slope;
        i1 += rec.bending.intercept, i2 += rec.bending.intercept * rec.bending.intercept;
        seS += rec.bending.slopeStdError / N, seI += rec.bending.interceptStdError / N;
    }
    return {std::sqrt(s2 / N - (s1 / N) * (s1 / N)), std::sqrt(i2 / N - (i1 / N) * (i1 / N)), seS,
            seI};
}
}  // namespace

TEST(CalibrationRecord, CalibrationRecordsRoundTripAndInvert) {
    const auto m = model();
    const auto test = pooled(m, 6);
    const auto fit = fitStaticCalibration(test);
    const auto rec = toCalibrationRecords(fit, test);
    EXPECT_NO_THROW(rec.bending.validate());
    EXPECT_NEAR(rec.bending.slope * fit.bending.line.slope, 1.0, 1e-14);
    EXPECT_NEAR(rec.torsion.intercept, -fit.torsion.line.intercept / fit.torsion.line.slope, 1e-15);
    const auto back = fitFromRecords(rec.bending, rec.torsion);
    EXPECT_DOUBLE_EQ(back.bending.line.slope, fit.bending.line.slope);
    EXPECT_DOUBLE_EQ(back.torsion.line.intercept, fit.torsion.line.intercept);
    EXPECT_EQ(back.torsion.flaggedPoints, fit.torsion.flaggedPoints);
}

TEST(CalibrationRecord, StoredInterceptStandardErrorMatchesMonteCarloScatter) {
    // The delta-method SE of -a/b against the scatter of -a/b over 3000 seeded fits.
    const Scatter s = monteCarlo(3000);
    EXPECT_NEAR(s.interceptSe / s.interceptSd, 1.0, 0.08);  // 3000 draws: ~1.3% SD of the SD;
                                                            // delta method bias ~1%
}

// The same draws for the slope 1/b: se(1/b) = se(b)/b² (first order in se(b)/b = 1.5%: its
// bias is of the order of that squared).
TEST(CalibrationRecord, StoredSlopeStandardErrorMatchesMonteCarloScatter) {
    const Scatter s = monteCarlo(3000);
    EXPECT_NEAR(s.slopeSe / s.slopeSd, 1.0, 0.08);
}

// On exact lines the stored record is the exact inverse: every stored (output, physical) point
// maps through y = slope x + intercept back to its physical value, R² = 1 and the residual
// standard error vanishes; the record carries the test's specimen, channel and points.
TEST(CalibrationRecord, ExactLinesInvertExactly) {
    const StaticReadings t = exactLines();
    const auto rec = toCalibrationRecords(fitStaticCalibration(t), t);
    EXPECT_EQ(rec.bending.channel, lab::GaugeChannel::Bending);
    EXPECT_EQ(rec.torsion.channel, lab::GaugeChannel::Torsion);
    EXPECT_EQ(rec.bending.specimenCode, "X");
    EXPECT_NEAR(rec.bending.slope, 1 / 40.0, 1e-15);
    EXPECT_NEAR(rec.bending.intercept, -0.3 / 40, 1e-15);
    EXPECT_NEAR(rec.torsion.slope, 1 / 2.5, 1e-14);
    EXPECT_NEAR(rec.torsion.intercept, 0.05 / 2.5, 1e-14);
    EXPECT_NEAR(rec.bending.rSquared, 1.0, 1e-14);
    EXPECT_LE(rec.bending.rSquared, 1.0);
    EXPECT_NEAR(rec.torsion.residualStdError, 0.0, 1e-14);
    ASSERT_EQ(rec.torsion.points.size(), t.points.size());
    EXPECT_EQ(rec.torsion.n, int(t.points.size()));
    for (size_t i = 0; i < t.points.size(); ++i) {
        const auto& [output, physical] = rec.torsion.points[i];
        EXPECT_EQ(output, t.points[i].torsionOutput);
        EXPECT_EQ(physical, t.points[i].tipTwistRad);
        EXPECT_NEAR(rec.torsion.slope * output + rec.torsion.intercept, physical, 1e-15);
    }
    EXPECT_NO_THROW(rec.torsion.validate());
}

TEST(CalibrationRecord, MismatchedOrShortRecordsAreRefused) {
    StaticReadings t = exactLines();
    const CalibrationFit fit = fitStaticCalibration(t);
    t.points.pop_back();
    expectRefused([&] { toCalibrationRecords(fit, t); }, "static test points", "the 9 points");
    t = exactLines();
    const auto rec = toCalibrationRecords(fit, t);
    expectRefused([&] { fitFromRecords(rec.torsion, rec.bending); }, "calibration channels",
                  "bending then torsion");
    lab::Calibration few = rec.bending;
    few.id = 17;
    few.points.resize(2);
    expectRefused([&] { fitFromRecords(few, rec.torsion); }, "calibration 17 points", "at least 3");
    CalibrationFit flat = fit;
    flat.torsion.line.slope = 0;  // an output that does not respond cannot be inverted
    expectRefused([&] { toCalibrationRecords(flat, t); }, "torsion_output slope", "zero");
}
