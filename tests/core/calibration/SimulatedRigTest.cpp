// The simulated rig against the instrument it inverts, and the path simulated static test ->
// calibration -> run record -> reduction -> run fields.
#include "core/calibration/SimulatedRig.h"
#include "core/calibration/RunConversion.h"
#include "core/calibration/StaticCalibration.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/lab/LabStaticTest.h"
#include "core/laminate/Material.h"
#include "core/signal/Reduction.h"
#include "core/structure/FreeVibration.h"
#include "core/structure/Specimen.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;
using namespace flutter::calibration;

namespace {
structure::StructuralModel model() {
    structure::StructuralOptions o;
    o.modes = 5;
    return structure::buildStructuralModel(structure::bundledSpecimen("W-0290"),
                                           laminate::MaterialLibrary::bundled(), o);
}
SimulatedInstrument instrument(const structure::StructuralModel& m) {
    return defaultInstrument(m.length, m.laminate.thickness);
}
StaticReadings pooled(const structure::StructuralModel& m, const SimulatedInstrument& ins,
                      unsigned seed) {
    StaticRigOptions o;
    o.seed = seed;
    o.stepsEachWay = 10;
    return toStaticReadings({simulateForceTest(m, ins, o), simulateMomentTest(m, ins, o)}, m.chord);
}
}  // namespace

TEST(SimulatedRig, StaticTestLoadsAreFiveGramStepsAndMarkedSimulated) {
    const auto m = model();
    StaticRigOptions o;
    o.stepsEachWay = 4;
    const auto f = simulateForceTest(m, instrument(m), o);
    const auto c = simulateMomentTest(m, instrument(m), o);
    ASSERT_EQ(f.points.size(), 9u);
    EXPECT_NE(f.label.find("SIMULATED"), std::string::npos);  // for people
    EXPECT_TRUE(f.simulated);                                 // for programs
    EXPECT_TRUE(c.simulated);
    EXPECT_EQ(staticLoadKind(f), StaticLoadKind::Force);
    EXPECT_EQ(staticLoadKind(c), StaticLoadKind::Couple);
    for (size_t i = 0; i < f.points.size(); ++i) {
        const int k = i <= 4 ? int(i) : -int(i - 4);
        EXPECT_NEAR(*f.points[i].weights, 0.005 * std::abs(k), 1e-15);
        EXPECT_NEAR(*f.points[i].load, units::gramsForceToN(5.0 * k), 1e-12);
    }
    // The couple test in SI: M = m g c, no net force.
    const auto s = toStaticReadings(c, m.chord);
    EXPECT_EQ(s.points[2].tipForceN, 0);
    EXPECT_NEAR(s.points[2].tipMomentNm, units::gramsForceToN(10) * m.chord, 1e-12);
}

TEST(SimulatedRig, CalibrationRecoversTheInstrumentSensitivity) {
    // Half and full bridges are exactly linear (docs/calibration.md table): output slope per
    // metre = G V_ex GF/2 * strain per metre; per radian = G V_ex GF * strain per radian.
    const auto m = model();
    const auto ins = instrument(m);
    const auto fit = fitStaticCalibration(pooled(m, ins, 5));
    const double bTrue = ins.bendingBridge.amplifierGain * ins.bendingBridge.excitationV *
                         ins.bendingBridge.gaugeFactor / 2 * ins.bendingStrainPerM;
    const double tTrue = ins.torsionBridge.amplifierGain * ins.torsionBridge.excitationV *
                         ins.torsionBridge.gaugeFactor * ins.torsionStrainPerRad;
    // The pointer noise is in x (errors in variables): the slope is attenuated by
    // Sxx/(Sxx + n sd^2), well under 1% here; 4 SE plus that bias.
    EXPECT_NEAR(fit.bending.line.slope, bTrue, 4 * fit.bending.line.slopeSE + 0.01 * bTrue);
    EXPECT_NEAR(fit.torsion.line.slope, tTrue, 4 * fit.torsion.line.slopeSE + 0.01 * tTrue);
    EXPECT_NEAR(fit.bending.line.intercept, ins.bendingZeroV, 4 * fit.bending.line.interceptSE);
    // Residual SE: the twist comes from two pointers with 0.3 mm noise each (theta noise
    // sqrt(2) sd / c), plus the output noise: s = sqrt(b^2 2 sd^2 / c^2 + sd_out^2), within 30%
    // (n = 42: the SD of s is ~11%).
    const double sd = StaticRigOptions{}.pointerNoiseM;
    const double sT = std::sqrt(tTrue * tTrue * 2 * sd * sd / (m.chord * m.chord) +
                                ins.outputNoiseV * ins.outputNoiseV);
    EXPECT_NEAR(fit.torsion.line.residualSE / sT, 1.0, 0.3);
}

TEST(SimulatedRig, VibrationFrequenciesScatterAboutTheModel) {
    const auto m = model();
    VibrationRigOptions o;
    o.relativeScatter = 0.01;
    const auto t = simulateVibrationTest(m, o);
    const auto v = structure::freeVibration(m);
    ASSERT_EQ(t.modes.size(), size_t(v.frequenciesHz.size()));
    for (size_t k = 0; k < t.modes.size(); ++k)
        EXPECT_NEAR(t.modes[k].frequency / v.frequenciesHz(k), 1.0, 0.05);
    EXPECT_TRUE(t.simulated);
    o.relativeScatter = 0;
    EXPECT_DOUBLE_EQ(simulateVibrationTest(m, o).modes[0].frequency, v.frequenciesHz(0));
}

TEST(SimulatedRig, ModeShapesAreA3By5GridOfThePredictedModeWithTheStatedNoise) {
    const auto m = model();
    const auto v = structure::freeVibration(m);
    VibrationRigOptions o;
    o.shapeNoise = 0;
    const auto clean = simulateVibrationTest(m, o);
    for (size_t k = 0; k < clean.modes.size(); ++k) {
        const auto& pts = clean.modes[k].shapePoints;
        ASSERT_EQ(pts.size(), size_t(kShapeChordwise * kShapeSpanwise));
        double peak = 0;
        for (const auto& p : pts) {
            // Stations: x = l/5 ... l, y = 0 (LE), c/2, c (TE); amplitude = w / max |w|, the
            // model's deflection evaluated directly at the point (not through the grid sampler).
            EXPECT_GT(p.x, 0.19 * m.length);
            EXPECT_LE(p.x, m.length * (1 + 1e-12));
            EXPECT_GE(p.y, -1e-15);
            EXPECT_LE(p.y, m.chord * (1 + 1e-12));
            peak =
                std::max(peak, std::abs(m.deflection(v.shapes.col(k), p.x, 0.5 * m.chord - p.y)));
        }
        for (const auto& p : pts)
            EXPECT_NEAR(p.amplitude, m.deflection(v.shapes.col(k), p.x, 0.5 * m.chord - p.y) / peak,
                        1e-9);
    }
    // The first mode of the plate is first bending: one sign everywhere, growing to the tip.
    const auto& b = clean.modes[0].shapePoints;
    for (size_t i = 1; i < b.size(); ++i) EXPECT_GT(b[i].amplitude * b[0].amplitude, 0);
    EXPECT_GT(std::abs(b[kShapeSpanwise - 1].amplitude), std::abs(b[0].amplitude));
    // Noise: the residuals against the clean shape have the stated SD (chi-square bounds at
    // this many points: 15 x modes residuals, SD of the SD estimate ~ 1/sqrt(2n)).
    o.shapeNoise = 0.02;
    const auto noisy = simulateVibrationTest(m, o);
    double ss = 0;
    int n = 0;
    for (size_t k = 0; k < noisy.modes.size(); ++k)
        for (size_t i = 0; i < noisy.modes[k].shapePoints.size(); ++i, ++n)
            ss += std::pow(noisy.modes[k].shapePoints[i].amplitude -
                               clean.modes[k].shapePoints[i].amplitude,
                           2);
    const double sd = std::sqrt(ss / n);
    EXPECT_NEAR(sd / 0.02, 1.0, 4.0 / std::sqrt(2.0 * n));
    o.shapeNoise = -1;
    EXPECT_THROW(simulateVibrationTest(m, o), InputError);
}

TEST(SimulatedRig, RunThroughCalibrationAndReductionRecoversTheTipMotion) {
    // Known tip motion -> rig bridges + noise -> reduction (zeros subtracted) -> calibration.
    const auto m = model();
    const auto ins = instrument(m);
    const auto fit = fitStaticCalibration(pooled(m, ins, 7));
    const double w0 = 0.012, th0 = units::degToRad(3), aw = 0.004, ath = units::degToRad(2),
                 f = 23.7;
    RunRigOptions ro;
    ro.velocity = 30;
    ro.rootAngle = units::degToRad(2);
    ro.durationS = 2.0;
    ro.sampleRateHz = 500;
    const auto sim =
        simulateRun(sinusoidalResponse(w0, th0, aw, ath, f, units::degToRad(-40)), ins, ro);
    EXPECT_TRUE(sim.run.simulated);
    EXPECT_TRUE(sim.history.simulated);
    EXPECT_NE(sim.run.notes.find("synthetic sinusoid"), std::string::npos);
    signal::ReductionOptions red;
    red.amplitudeThreshold = 20 * ins.outputNoiseV;
    red.referenceChannel = "torsion";
    red.windOffZeros = runWindOffZeros(sim.run);
    auto run = sim.run;
    applyReduction(run, signal::reduceTimeHistory(sim.history, red), fit);
    EXPECT_TRUE(run.flutterObserved);
    ASSERT_TRUE(run.frequency);
    EXPECT_NEAR(*run.frequency, f, 1e-3 * f);
    // Amplitudes within 1% plus the calibration slope's own uncertainty (2 SE, relative).
    const double relB = 2 * fit.bending.line.slopeSE / fit.bending.line.slope;
    const double relT = 2 * fit.torsion.line.slopeSE / fit.torsion.line.slope;
    EXPECT_NEAR(*run.tipDeflectionAmplitude / aw, 1.0, 0.01 + relB);
    EXPECT_NEAR(*run.tipTwistAmplitude / ath, 1.0, 0.01 + relT);
    // Means: the zero subtraction removes the bridge offset (noise of the zeros 5e-5 V).
    EXPECT_NEAR(*run.tipDeflectionMean / w0, 1.0, 0.02 + relB);
    EXPECT_NEAR(*run.tipTwistMean / th0, 1.0, 0.02 + relT);
}

TEST(SimulatedRig, SteadyRunIsClassifiedSteady) {
    const auto m = model();
    const auto ins = instrument(m);
    const auto fit = fitStaticCalibration(pooled(m, ins, 8));
    RunRigOptions ro;
    ro.velocity = 15;
    const auto sim = simulateRun(sinusoidalResponse(0.01, 0.02, 0, 0, 10, 0), ins, ro);
    signal::ReductionOptions red;
    red.amplitudeThreshold = 20 * ins.outputNoiseV;
    red.windOffZeros = runWindOffZeros(sim.run);
    auto run = sim.run;
    applyReduction(run, signal::reduceTimeHistory(sim.history, red), fit);
    EXPECT_FALSE(run.flutterObserved);
    EXPECT_FALSE(run.frequency.has_value());
}

TEST(SimulatedRig, RejectsBadSettings) {
    const auto m = model();
    auto ins = instrument(m);
    StaticRigOptions o;
    o.stepMassKg = 0;
    EXPECT_THROW(simulateForceTest(m, ins, o), InputError);
    ins.bendingStrainPerM = -1;
    EXPECT_THROW(simulateForceTest(m, ins, {}), InputError);
    RunRigOptions ro;
    EXPECT_THROW(simulateRun(sinusoidalResponse(0, 0, 0, 0, 1, 0), instrument(m), ro),
                 InputError);  // velocity 0
}
