// K22^C fit from static tests: recovery of a known K22^C from points made by the model with
// seeded noise, zero for a linear specimen, and the stiffness comparison against a closed form.
#include "core/calibration/StiffnessCorrelation.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/laminate/Material.h"
#include "core/structure/Specimen.h"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

using namespace flutter;
using namespace flutter::calibration;

namespace {

structure::StructuralModel wingModel() {
    structure::StructuralOptions o;
    o.modes = 5;
    return structure::buildStructuralModel(structure::bundledSpecimen("W-0290"),
                                           laminate::MaterialLibrary::bundled(), o);
}

// K22^C that doubles the torsional stiffness at 10 deg of tip twist.
double stiffeningFor10Deg(const structure::StructuralModel& m) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(m.size());
    e(m.torsionIndex) = 1;
    const double qt = units::degToRad(10) / structure::tipTwist(m, e);
    return m.K(m.torsionIndex, m.torsionIndex) / (qt * qt);
}

// Moment test points to ~12 deg (couple) plus force points, from the model with K, plus noise.
std::vector<StaticReading> modelPoints(const structure::StructuralModel& m, double K,
                                       double twistNoise, double deflNoise, unsigned seed,
                                       double scaleDeflection = 1, double scaleTwist = 1) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> n01(0, 1);
    // Linear moment per degree, for a load range reaching ~12 deg linear twist.
    const auto unit = predictStaticPoint(m, 0, {0, 1.0, 0, 0, 0, 0});
    const double mMax = units::degToRad(12) / unit.tipTwist;
    const auto unitF = predictStaticPoint(m, 0, {1.0, 0, 0, 0, 0, 0});
    const double fMax = 0.1 * m.length / unitF.tipDeflection;
    std::vector<StaticReading> pts;
    for (int k = -8; k <= 8; ++k) {
        for (bool couple : {true, false}) {
            StaticReading p;
            p.tipMomentNm = couple ? mMax * k / 8 : 0;
            p.tipForceN = couple ? 0 : fMax * k / 8;
            const auto s = predictStaticPoint(m, K, p);
            p.tipDeflectionM = scaleDeflection * s.tipDeflection + deflNoise * n01(rng);
            p.tipTwistRad = scaleTwist * s.tipTwist + twistNoise * n01(rng);
            pts.push_back(p);
        }
    }
    return pts;
}

}  // namespace

TEST(StiffnessCorrelation, RecoversAKnownCubicStiffeningFromNoisyModelPoints) {
    const auto m = wingModel();
    const double K = stiffeningFor10Deg(m);
    // Exact data: the fit must return K to the solver's precision.
    const auto exact = correlateStiffness(m, modelPoints(m, K, 0, 0, 1));
    ASSERT_TRUE(exact.status.converged) << exact.status.reason;
    EXPECT_NEAR(exact.cubicTorsion / K, 1.0, 1e-6);
    // Seeded noise of 0.1 deg in twist: within 3 standard errors, and the SE is meaningful
    // (smaller than 10% of K, larger than 0).
    for (unsigned seed : {11u, 12u, 13u}) {
        const auto r = correlateStiffness(m, modelPoints(m, K, units::degToRad(0.1), 2e-4, seed));
        ASSERT_TRUE(r.status.converged) << r.status.reason;
        EXPECT_GT(r.cubicTorsionSE, 0);
        EXPECT_LT(r.cubicTorsionSE, 0.1 * K);
        EXPECT_LT(std::abs(r.cubicTorsion - K), 3 * r.cubicTorsionSE) << "seed " << seed;
        EXPECT_LT(r.rmsTwistFittedRad, r.rmsTwistLinearRad);
        // RMS residual ~ the noise SD (n = 34, 1 parameter).
        EXPECT_NEAR(r.rmsTwistFittedRad / units::degToRad(0.1), 1.0, 0.35);
    }
}

TEST(StiffnessCorrelation, LinearSpecimenGivesZeroCubicStiffening) {
    const auto m = wingModel();
    const auto r = correlateStiffness(m, modelPoints(m, 0, units::degToRad(0.1), 2e-4, 21));
    ASSERT_TRUE(r.status.converged) << r.status.reason;
    EXPECT_LT(std::abs(r.cubicTorsion), 3 * r.cubicTorsionSE);
    EXPECT_LT(r.cubicTorsionSE, 0.1 * stiffeningFor10Deg(m));
}

TEST(StiffnessCorrelation, StiffnessDifferencesMatchAScaledSpecimen) {
    // Measured deflections 10% larger and twists 20% smaller than the linear model's: the
    // measured stiffnesses are 1/1.1 and 1/0.8 of the predicted, -9.0909% and +25%.
    const auto m = wingModel();
    const auto r = correlateStiffness(m, modelPoints(m, 0, 0, 0, 1, 1.1, 0.8));
    ASSERT_TRUE(r.bending && r.torsion);
    EXPECT_NEAR(r.bending->percentDifferenceLinear, 100 * (1 / 1.1 - 1), 1e-6);
    EXPECT_NEAR(r.torsion->percentDifferenceLinear, 25.0, 1e-6);
    // 17 loads of each kind, plus the other kind's zero-load point (pure force and pure moment).
    EXPECT_EQ(r.bending->n, 18);
    EXPECT_EQ(r.torsion->n, 18);
    // Closed form of the linear slopes: the predicted stiffness is the load over the response of
    // one unit-load solve (a linear model is exactly linear).
    const auto f1 = predictStaticPoint(m, 0, {1.0, 0, 0, 0, 0, 0});
    EXPECT_NEAR(r.bending->predictedLinear * f1.tipDeflection, 1.0, 1e-9);
}

TEST(StiffnessCorrelation, RejectsPointsWithoutTwist) {
    const auto m = wingModel();
    EXPECT_THROW(correlateStiffness(m, {}), InputError);
    std::vector<StaticReading> zeros(4);
    EXPECT_THROW(correlateStiffness(m, zeros), InputError);
}
