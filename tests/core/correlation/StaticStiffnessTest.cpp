#include "core/correlation/StaticStiffness.h"
#include "core/calibration/StiffnessCorrelation.h"
#include "core/common/Units.h"
#include "core/laminate/Material.h"
#include "core/structure/Specimen.h"
#include "core/structure/StructuralModel.h"

#include <gtest/gtest.h>

using namespace flutter;

namespace {
structure::StructuralModel plate(const std::string& code = "P-0290") {
    return structure::buildStructuralModel(structure::bundledSpecimen(code),
                                           laminate::MaterialLibrary::bundled());
}
lab::StaticTest syntheticTest(double kb, double kt, double position, double chord) {
    lab::StaticTest t;
    t.label = "synthetic";
    t.loadChordPosition = position;
    const double arm = chord * (0.5 - position);
    for (int i = 0; i < 6; ++i) {
        lab::StaticTestPoint p;
        p.sequence = i + 1;
        if (i % 2)
            p.load = 0.4 * i;
        else
            p.weights = 0.4 * i / 9.80665;   // hung masses, converted with g
        p.deflection = 0.4 * i / kb - 2e-4;  // pointer zero offset
        p.twist = 0.4 * i * arm / kt + 1e-3;
        t.points.push_back(p);
    }
    return t;
}
}  // namespace

TEST(StaticStiffness, MeasuredSlopesRecoverTheStiffnessDespiteAZeroOffset) {
    const auto m = plate();
    const auto r = correlation::correlateStaticTest(m, syntheticTest(42.0, 0.3, 0.25, m.chord));
    ASSERT_TRUE(r.bending.measured && r.torsion.measured);
    EXPECT_NEAR(*r.bending.measured, 42.0, 1e-9 * 42.0);
    EXPECT_NEAR(*r.torsion.measured, 0.3, 1e-9 * 0.3);
    EXPECT_EQ(r.loadDeflection.size(), 6u);
}

TEST(StaticStiffness, PredictedBendingStiffnessIsTheCantileverBeamsForAnUncoupledPlate) {
    // [0_2/90]s: D16 = D26 = 0, load at mid-chord: pure bending. Euler–Bernoulli cantilever
    // tip stiffness 3 EI / l³ with EI = D11 c. The Ritz solution with the cantilever beam
    // functions (two bending modes among the five) is stiffer by less than 1 % (the missing
    // higher bending modes carry < 0.5 % of the tip compliance); the chordwise mode may relax
    // the anticlastic constraint, softening it at most to D11 − D12²/D22 (plate bending).
    const auto m = plate();
    const auto r = correlation::correlateStaticTest(m, syntheticTest(40.0, 0.3, 0.5, m.chord));
    ASSERT_TRUE(r.bending.predicted);
    const double beam = 3 * m.laminate.D(0, 0) * m.chord / std::pow(m.length, 3);
    const auto& D = m.laminate.D;
    EXPECT_GE(*r.bending.predicted,
              beam * (1 - D(0, 1) * D(0, 1) / (D(0, 0) * D(1, 1))) * (1 - 1e-6));
    EXPECT_LT(*r.bending.predicted, beam * 1.01);
    EXPECT_FALSE(r.torsion.predicted);  // no moment arm
    EXPECT_FALSE(r.torsion.measured);
    EXPECT_EQ(r.torsion.missingReason, "load at mid-chord: no tip moment");
}

TEST(StaticStiffness, PredictedLinesPassThroughTheModelsSolution) {
    const auto m = plate();
    const auto r = correlation::correlateStaticTest(m, syntheticTest(40.0, 0.3, 0.25, m.chord));
    ASSERT_EQ(r.predictedLoadDeflection.size(), 2u);
    const auto& [f, d] = r.predictedLoadDeflection.back();
    EXPECT_NEAR(f / d, *r.bending.predicted, 1e-9 * *r.bending.predicted);
    const auto& [mm, th] = r.predictedMomentTwist.back();
    EXPECT_NEAR(mm / th, *r.torsion.predicted, 1e-9 * *r.torsion.predicted);
}

TEST(StaticStiffness, TooFewPointsGiveNoMeasurementWithTheReason) {
    const auto m = plate();
    auto t = syntheticTest(40.0, 0.3, 0.25, m.chord);
    t.points.resize(2);
    const auto r = correlation::correlateStaticTest(m, t);
    EXPECT_FALSE(r.bending.measured);
    EXPECT_EQ(r.bending.missingReason, "fewer than 3 measured points");
    EXPECT_TRUE(r.bending.predicted);
}

TEST(StaticStiffness, CoupleTestGivesTorsionOnlyAndEqualsTheSuperposedEdgeLoads) {
    // A couple test: ±F at the edges, M = F c, no tip force. By linearity its twist is the
    // difference of a 1 N force test at the leading edge (a = 0: F and M = +c/2) and one at the
    // trailing edge (a = 1: F and M = −c/2), whose forces cancel: k_t = c / (θ_LE − θ_TE).
    const auto m = plate("P+1520");  // bending–torsion coupled: the force terms do not vanish
    const double kt = 0.3;
    lab::StaticTest t;
    t.label = "couple";
    t.loadKind = lab::StaticLoadKind::Couple;
    t.loadChordPosition = 0.5;
    for (int i = 0; i < 6; ++i) {
        lab::StaticTestPoint p;
        p.sequence = i + 1;
        p.load = 0.2 * (i - 2);
        p.deflection = 1e-4 * i;  // not used: a couple test has no force
        p.twist = *p.load * m.chord / kt + 2e-3;
        t.points.push_back(p);
    }
    const auto r = correlation::correlateStaticTest(m, t);
    EXPECT_FALSE(r.bending.measured);
    EXPECT_FALSE(r.bending.predicted);
    EXPECT_EQ(r.bending.missingReason, "couple test: no tip force");
    EXPECT_TRUE(r.loadDeflection.empty());
    ASSERT_TRUE(r.torsion.measured && r.torsion.predicted);
    EXPECT_NEAR(*r.torsion.measured, kt, 1e-9 * kt);
    ASSERT_EQ(r.momentTwist.size(), 6u);
    EXPECT_NEAR(r.momentTwist.back().first, 0.6 * m.chord, 1e-12);

    const double le = syntheticTest(40, kt, 0.0, m.chord).loadChordPosition;
    const double te = syntheticTest(40, kt, 1.0, m.chord).loadChordPosition;
    const auto rLe = correlation::correlateStaticTest(m, syntheticTest(40, kt, le, m.chord));
    const auto rTe = correlation::correlateStaticTest(m, syntheticTest(40, kt, te, m.chord));
    ASSERT_EQ(rLe.predictedMomentTwist.size(), 2u);
    ASSERT_EQ(rTe.predictedMomentTwist.size(), 2u);
    // Twist per newton of each edge load, from the predicted lines (M, θ) at the largest load F.
    const double fLe = rLe.predictedMomentTwist.back().first / (0.5 * m.chord);
    const double thetaLe = rLe.predictedMomentTwist.back().second / fLe;
    const double fTe = rTe.predictedMomentTwist.back().first / (-0.5 * m.chord);
    const double thetaTe = rTe.predictedMomentTwist.back().second / fTe;
    EXPECT_NEAR(*r.torsion.predicted, m.chord / (thetaLe - thetaTe), 1e-9 * *r.torsion.predicted);
}

namespace {
// A couple test on W-0290 to about 9 degrees of tip twist in 2 modes (0 to 150 g, 15 g steps).
lab::StaticTest coupleTest() {
    lab::StaticTest t;
    t.specimenCode = "W-0290";
    t.label = "moment 1";
    t.loadKind = lab::StaticLoadKind::Couple;
    for (int i = 0; i <= 10; ++i) {
        lab::StaticTestPoint p;
        p.sequence = i;
        p.weights = 0.015 * i;
        p.twist = 0.0;  // measured values do not enter the prediction
        t.points.push_back(p);
    }
    return t;
}
}  // namespace

// Without K22^C the stiffening model's secant is the linear prediction (limit case); with it,
// each twist is the static point calibration's own solve predicts (a second implementation,
// calibration::predictStaticPoint) and the secant stiffens the wing.
TEST(StaticStiffness, CubicTorsionSecantAgainstTheLinearLimitAndTheCalibrationsSolve) {
    const auto& lib = laminate::MaterialLibrary::bundled();
    const auto& w = structure::bundledSpecimen("W-0290");
    structure::StructuralOptions so;
    so.modes = 2;
    const auto linear = structure::buildStructuralModel(w, lib, so);
    const lab::StaticTest t = coupleTest();
    auto zero = linear;
    zero.cubicTorsion = 0;
    const auto none = correlation::cubicTorsionStiffness(zero, t);
    const auto lin = correlation::correlateStaticTest(linear, t);
    ASSERT_TRUE(none.predicted && lin.torsion.predicted) << none.missingReason;
    EXPECT_NEAR(*none.predicted, *lin.torsion.predicted, 1e-9 * *lin.torsion.predicted);

    auto stiff = linear;
    stiff.cubicTorsion = 1.4639e5;  // the demo rig's 2-mode K22^C
    const auto c = correlation::cubicTorsionStiffness(stiff, t);
    ASSERT_TRUE(c.predicted) << c.missingReason;
    ASSERT_EQ(c.momentTwist.size(), t.points.size());
    for (size_t i = 0; i < t.points.size(); ++i) {
        calibration::StaticReading r;
        r.tipMomentNm = *t.points[i].weights * units::kStandardGravity * w.chord;
        const auto s = calibration::predictStaticPoint(linear, stiff.cubicTorsion, r);
        ASSERT_TRUE(s.status.converged);
        EXPECT_NEAR(c.momentTwist[i].first, r.tipMomentNm, 1e-15);
        EXPECT_NEAR(c.momentTwist[i].second, s.tipTwist, 1e-12) << i;
    }
    EXPECT_GT(units::radToDeg(c.momentTwist.back().second), 8.0);  // reaches the stiffening
    EXPECT_GT(*c.predicted, 1.1 * *lin.torsion.predicted);
}
