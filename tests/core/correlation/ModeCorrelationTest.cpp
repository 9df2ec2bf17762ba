#include "core/correlation/ModeCorrelation.h"
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/laminate/Material.h"
#include "core/structure/Specimen.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace flutter;

namespace {
structure::StructuralModel plate() {
    return structure::buildStructuralModel(structure::bundledSpecimen("P-0290"),
                                           laminate::MaterialLibrary::bundled());
}
lab::VibrationTest test(std::vector<std::pair<std::string, double>> modes) {
    lab::VibrationTest t;
    for (auto& [l, f] : modes) t.modes.push_back({l, f, std::nullopt, {}});
    return t;
}
}  // namespace

TEST(ModeCorrelation, FirstBendingIsTheCantileverBeamFrequency) {
    // Uncoupled [0_2/90]s plate: the 1B mode is the Euler–Bernoulli cantilever's first mode,
    // f = (1.8751²/2π) √(D11 c / (m' l⁴)), m' = mass per length = m_A c (the plate alone).
    const auto m = plate();
    const auto modes = correlation::predictedModes(m);
    ASSERT_GE(modes.size(), 2u);
    EXPECT_EQ(modes[0].label, "1B");
    const double eps = 1.8751040687;
    const double f =
        eps * eps / (2 * units::kPi) *
        std::sqrt(m.laminate.D(0, 0) / (m.laminate.massPerArea * std::pow(m.length, 4)));
    // The chordwise mode can only soften it, by at most the anticlastic factor in stiffness.
    const auto& D = m.laminate.D;
    const double soft = D(0, 1) * D(0, 1) / (D(0, 0) * D(1, 1));
    EXPECT_LE(modes[0].frequencyHz, f * (1 + 1e-6));
    EXPECT_GE(modes[0].frequencyHz, f * std::sqrt(1 - soft) * (1 - 1e-6));
    EXPECT_EQ(modes[1].label, "1T");
}

TEST(ModeCorrelation, PairsByLabelThenByFrequencyOrder) {
    const auto m = plate();
    const auto pred = correlation::predictedModes(m);
    // Labels out of order, one unlabelled mode: 1T and 1B by label, "mode 3" to the lowest left.
    const auto rows =
        correlation::correlateModes(m, test({{"1T", 40}, {"mode 3", 70}, {"1B", 11}}));
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0].predictedMode, "1st torsion");
    EXPECT_EQ(rows[2].predictedMode, "1st bending");
    EXPECT_DOUBLE_EQ(*rows[2].predictedHz, pred[0].frequencyHz);
    EXPECT_EQ(rows[1].predictedMode, pred[2].name);
    EXPECT_DOUBLE_EQ(*rows[1].measuredHz, 70);
    EXPECT_FALSE(rows[0].mac);
    EXPECT_EQ(rows[0].missingReason, "no measured mode shape");
}

TEST(ModeCorrelation, MacOfAGivenShape) {
    const auto m = plate();
    const auto pred = correlation::predictedModes(m);
    std::map<std::string, Eigen::VectorXd> shapes{{"1B", -2.0 * pred[0].shape},
                                                  {"1T", pred[0].shape}};
    const auto rows = correlation::correlateModes(m, test({{"1B", 11}, {"1T", 40}}), shapes);
    EXPECT_NEAR(*rows[0].mac, 1.0, 1e-12);  // scale and sign do not matter
    // Uncoupled plate (D16 = D26 = 0, no bending–torsion mass coupling): the 1B shape has no
    // torsion coordinate, so against the 1T mode its MAC vanishes.
    EXPECT_LT(*rows[1].mac, 1e-12);
}

TEST(ModeCorrelation, MoreMeasuredModesThanPredictedLeavesTheRestUnpaired) {
    const auto m = plate();
    std::vector<std::pair<std::string, double>> many;
    for (int i = 0; i < 7; ++i) many.push_back({"m" + std::to_string(i), 10.0 * (i + 1)});
    const auto rows = correlation::correlateModes(m, test(many));
    EXPECT_TRUE(rows[4].predictedHz);
    EXPECT_FALSE(rows[5].predictedHz);
    EXPECT_EQ(rows[6].missingReason, "no predicted mode left to pair with");
}

namespace {
// A 3 (chord) × 5 (span) grid of points, as the simulated rig measures (y from the leading edge).
std::vector<lab::ModeShapePoint> grid(const structure::StructuralModel& m, const Eigen::VectorXd& q,
                                      double scale = 1) {
    std::vector<lab::ModeShapePoint> pts;
    for (int i = 1; i <= 5; ++i)
        for (int j = 0; j < 3; ++j) {
            const double x = m.length * i / 5.0, y = m.chord * j / 2.0;
            pts.push_back({x, y, scale * m.deflection(q, x, m.chord / 2 - y)});
        }
    return pts;
}
}  // namespace

TEST(ModeCorrelation, MacOfAPredictedModeAgainstItselfAtThePointsIsOne) {
    const auto m = plate();
    const auto pred = correlation::predictedModes(m);
    for (const auto& p : pred)
        EXPECT_NEAR(correlation::shapeMac(m, p.shape, grid(m, p.shape, -3.5)), 1.0, 1e-12)
            << p.name;
    // The sampling is w(x, c/2 − y): at the leading edge (y = 0) the model's +c/2.
    const Eigen::VectorXd w = correlation::sampleAtPoints(m, pred[1].shape, {{m.length, 0, 0}});
    EXPECT_DOUBLE_EQ(w(0), m.deflection(pred[1].shape, m.length, m.chord / 2));
}

TEST(ModeCorrelation, OrthogonalModesAtSymmetricPointsGiveMacNearZero) {
    // Uncoupled plate: 1B is symmetric about mid-chord, 1T antisymmetric; on chord points
    // symmetric about mid-chord Σ w_B w_T = 0.
    const auto m = plate();
    const auto pred = correlation::predictedModes(m);
    EXPECT_LT(correlation::shapeMac(m, pred[1].shape, grid(m, pred[0].shape)), 1e-12);
    EXPECT_THROW(correlation::shapeMac(m, pred[0].shape, {}), InputError);
    EXPECT_THROW(correlation::shapeMac(m, pred[0].shape, {{0.1, 0.01, 0}}), InputError);
}

TEST(ModeCorrelation, ShapesArePairedByTheBestMacWhateverTheirLabels) {
    const auto m = plate();
    const auto pred = correlation::predictedModes(m);
    lab::VibrationTest t;
    // Mislabelled on purpose: the shape decides.
    t.modes.push_back({"1B", 40, std::nullopt, {}, grid(m, pred[1].shape)});
    t.modes.push_back({"1T", 11, std::nullopt, {}, grid(m, pred[0].shape)});
    t.modes.push_back({"x", 70, std::nullopt, {}, {}});
    const auto rows = correlation::correlateModes(m, t);
    EXPECT_EQ(rows[0].predictedMode, pred[1].name);
    EXPECT_EQ(rows[1].predictedMode, pred[0].name);
    EXPECT_TRUE(rows[0].pairedByMac && rows[1].pairedByMac && !rows[2].pairedByMac);
    EXPECT_NEAR(*rows[0].mac, 1.0, 1e-12);
    EXPECT_FALSE(rows[2].mac);
    EXPECT_EQ(rows[2].missingReason, "no measured mode shape");
}

TEST(ModeCorrelation, AnUnusableMeasuredShapeLosesOnlyItsOwnMac) {
    // One mode's shape points all zero (a bad record): that mode has no MAC and says why; the
    // other modes are still paired by their shapes and keep theirs.
    const auto m = plate();
    const auto pred = correlation::predictedModes(m);
    lab::VibrationTest t;
    auto zero = grid(m, pred[1].shape);
    for (auto& p : zero) p.amplitude = 0;
    t.modes.push_back({"first", 11, std::nullopt, {}, grid(m, pred[0].shape)});
    t.modes.push_back({"second", 40, std::nullopt, {}, zero});
    std::vector<correlation::ModeComparison> rows;
    ASSERT_NO_THROW(rows = correlation::correlateModes(m, t));
    ASSERT_EQ(rows.size(), 2u);
    ASSERT_TRUE(rows[0].mac);
    EXPECT_NEAR(*rows[0].mac, 1.0, 1e-12);
    EXPECT_FALSE(rows[1].mac);
    EXPECT_EQ(rows[1].missingReason, "measured mode shape unusable: all shape amplitudes zero");
    EXPECT_FALSE(rows[1].pairedByMac);
}
